#pragma once
// The Transformer turns ANTLR's parse tree into our AST (Kuzu's pattern): one transformX method
// per grammar rule, walking the generated contexts through their explicit accessors. Contexts
// can be incomplete after a syntax error, so every accessor result is checked. Split by area:
// transform_decl.cpp (declarations), transform_expr.cpp (expressions), transform_values.cpp
// (literals, types, populations).

#include "CultureParser.h"
#include "culture/diagnostics/diagnostic.h"
#include "culture/syntax/ast.h"

namespace culture::syntax {

using P = culture_grammar::CultureParser;

class Transformer {
  public:
    Transformer(const diagnostics::SourceFile& file, FileId id, diagnostics::Diagnostics& diags)
        : file_(file), id_(id), diags_(diags) {}

    Module transformFile(P::File_Context& ctx);

  private:
    // Declarations.
    void transformDeclaration(P::DeclarationContext& ctx, Module& out, bool first);
    void transformHeader(antlr4::ParserRuleContext& ctx, Module& out, bool first);
    ImportDecl transformImport(P::ImportDeclContext& ctx);
    std::string transformDottedName(P::DottedNameContext* ctx);
    TypeDecl transformTypeDecl(P::TypeDeclContext& ctx);
    FeatureDecl transformFeature(P::FeatureDeclContext& ctx);
    void transformTextOption(P::TextOptionContext& ctx, FeatureDecl& out, SourceRange& label_range,
                             SourceRange& unit_range);
    ArgumentDecl transformMotion(P::MotionDeclContext& ctx);
    ArgumentDecl transformArgument(P::ArgumentDeclContext& ctx);
    CostSpec transformCostSpec(P::CostSpecContext* ctx);
    void transformBody(P::ArgumentBodyContext& ctx, ArgumentDecl& out);
    void transformTemplateUse(P::TemplateUseContext& ctx, ArgumentDecl& out);
    AttacksClause transformAttacks(P::AttacksClauseContext& ctx);
    AttackTarget transformAttackTarget(P::AttackTargetContext& ctx);
    TemplateDecl transformTemplate(P::TemplateDeclContext& ctx);
    DefDecl transformDef(P::DefDeclContext& ctx);
    std::vector<Param> transformParams(P::ParamsContext* ctx);
    AgentDecl transformAgent(P::AgentDeclContext& ctx);
    PopulationDecl transformPopulation(P::PopulationDeclContext& ctx);
    Distribution transformDistribution(P::DistributionContext& ctx);
    ExpectDecl transformExpect(P::ExpectDeclContext& ctx);
    ExpectAgent transformExpectAgent(P::ExpectAgentContext* ctx);

    // Types and constants.
    TypeExpr transformTypeExpr(P::TypeExprContext* ctx);
    Literal transformLiteral(P::LiteralContext* ctx);
    std::int64_t transformSignedInt(P::SignedIntContext* ctx);
    std::int64_t transformInt(antlr4::tree::TerminalNode* node, bool negative);
    double transformNumber(P::NumberContext* ctx);
    std::string transformString(antlr4::tree::TerminalNode* node);

    // Expressions: one method per labelled alternative of the `expr` rule.
    ExprPtr transformExpr(P::ExprContext* ctx);
    ExprPtr transformBinary(P::ExprContext* left, P::ExprContext* right, BinaryOp op,
                            SourceRange where);
    ExprPtr transformCompare(P::CompareExprContext& ctx);
    ExprPtr transformInSet(P::InSetExprContext& ctx);
    ExprPtr transformInRange(P::InRangeExprContext& ctx);
    ExprPtr transformIf(P::IfExprContext& ctx);
    ExprPtr transformNegate(P::NegateExprContext& ctx);
    ExprPtr transformAtom(P::ExprContext& ctx);
    std::vector<ExprPtr> transformCallArgs(P::CallArgsContext* ctx);

    // Helpers.
    SourceRange range(antlr4::ParserRuleContext* ctx) const;
    SourceRange range(antlr4::tree::TerminalNode* node) const;
    SourceRange range(antlr4::Token* token) const;
    Ident ident(antlr4::tree::TerminalNode* node) const;
    // A `name` or `typeName` (an identifier or a contextual keyword): one token, or a token the
    // parser's error recovery made up (then an empty name, as for a missing IDENT).
    Ident ident(antlr4::ParserRuleContext* name) const;
    std::string_view text(antlr4::tree::TerminalNode* node) const;
    // A token the parser's error recovery made up (`budget ten` gets a missing INT): the syntax
    // error is reported already, so nothing may be said about its value.
    static bool conjured(antlr4::tree::TerminalNode* node);
    // A placeholder for an expression that could not be built (already reported).
    ExprPtr error_expr(SourceRange where) const;
    ExprPtr make(ExprKind kind, SourceRange where, std::vector<ExprPtr> operands);

    const diagnostics::SourceFile& file_;
    FileId id_;
    diagnostics::Diagnostics& diags_;
    bool height_reported_ = false;
    std::uint32_t depth_ = 0; // transformExpr recursion, bounded by kMaxExprHeight
    bool module_ = false;     // the header said `module`
    bool header_seen_ = false;
};

} // namespace culture::syntax
