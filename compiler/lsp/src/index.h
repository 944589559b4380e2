#pragma once
// What the editor's features look things up in: every declaration of a document and of the
// modules it imports (symbols), and every name the document uses (references), each with its
// byte range. Built from the ASTs alone, so it is there even when the culture has errors.

#include "culture/syntax/ast.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace culture::lsp {

using diagnostics::SourceRange;

enum class SymbolKind : std::uint8_t {
    Culture, // the `culture NAME` or `module NAME` header
    Import,
    Type,
    Feature,
    EnumValue,
    Motion,
    Argument,
    Template,
    Def,
    Param,
    Agent,
    Population,
};

struct Symbol {
    SymbolKind kind = SymbolKind::Feature;
    std::string name;
    SourceRange name_range; // file = the unit (0: the document, then its modules)
    SourceRange range;      // the whole declaration
    // EnumValue: the enum's owner (feature or type name); Param: the template or def.
    std::string container;
    std::int32_t rank = 0;      // EnumValue: its rank in the enum
    const void* decl = nullptr; // the AST node (FeatureDecl, ArgumentDecl, ...) of the kind
};

enum class RefKind : std::uint8_t {
    Feature,  // self.x, other.x, an agent's or population's feature
    Argument, // attack targets and `except`
    Template, // `= TEMPLATE(...)`
    Helper,   // a call: a def or a builtin
    Type,     // a named type
    Name,     // a bare name: a parameter, a feature passed to a helper, or an enum value
    Value,    // an enum value in a literal of a known feature (agent, default, distribution)
    Module,   // an import
};

struct Reference {
    RefKind kind = RefKind::Name;
    std::string name;
    SourceRange range;
    std::string scope;   // the template or def whose parameters are in scope, if any
    std::string feature; // Value: the feature whose value it is
};

struct Index {
    std::vector<Symbol> symbols;       // document first, then modules, declaration order
    std::vector<Reference> references; // in the document only

    // Adds the declarations of one unit (and, for the document, its references).
    void add_unit(const syntax::Module& module, diagnostics::FileId unit);
    // The symbol declared, or the reference made, at a byte offset of the document.
    const Symbol* symbol_at(std::uint32_t offset) const;
    const Reference* reference_at(std::uint32_t offset) const;
    // What a reference names; nullptr for builtins, modules and unknown names.
    const Symbol* resolve(const Reference& ref) const;
    const Symbol* find(SymbolKind kind, const std::string& name) const;
    // The enum values of a feature (inline enum or named type), in rank order.
    std::vector<const Symbol*> values_of(const std::string& feature) const;

  private:
    void add_expr(const syntax::Expr& e, const std::string& scope);
    void add_literal(const syntax::Literal& l, const std::string& feature);
    void add_type(const syntax::TypeExpr& t, const std::string& owner, diagnostics::FileId unit,
                  const SourceRange& range);
    void add_params(const std::vector<syntax::Param>& params, const std::string& owner,
                    diagnostics::FileId unit, bool references);
    std::string enum_owner(const std::string& feature) const;
};

} // namespace culture::lsp
