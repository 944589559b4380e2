#pragma once
// The culture AST: what one .culture file says, before names are resolved. Built from the parse
// tree by the Transformer (the only code that sees ANTLR); read by compiler/sema. Every node keeps
// its source range. Declarations are grouped by kind; arguments keep declaration order, which is
// meaningful (canonical expansion order, `attacks below`, ranges A..B).

#include "culture/diagnostics/source.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace culture::syntax {

using diagnostics::FileId;
using diagnostics::SourceRange;

struct Ident {
    std::string text;
    SourceRange range;
};

// ---------------------------------------------------------------- expressions

enum class ExprKind : std::uint8_t {
    Int,          // int_value
    Bool,         // bool_value
    Name,         // name: an enum value or a helper/template parameter
    SelfFeature,  // self.name
    OtherFeature, // other.name
    Call,         // name(operands...)
    Unary,        // unary_op operands[0]
    Binary,       // operands[0] binary_op operands[1]
    Compare,      // operands[0] compare_op operands[1]
    InSet,        // operands[0] in { operands[1..] }
    InRange,      // operands[0] in operands[1] .. operands[2]
    If,           // if operands[0] then operands[1] else operands[2]
};

enum class UnaryOp : std::uint8_t { Neg, Not };
enum class BinaryOp : std::uint8_t { Add, Sub, Mul, Div, Mod, And, Or, Implies };
enum class CompareOp : std::uint8_t { Eq, Ne, Lt, Le, Gt, Ge };

struct Expr {
    ExprKind kind = ExprKind::Int;
    SourceRange range;
    std::int64_t int_value = 0;
    bool bool_value = false;
    Ident name; // Name, SelfFeature/OtherFeature (the feature), Call (the callee)
    UnaryOp unary_op = UnaryOp::Neg;
    BinaryOp binary_op = BinaryOp::Add;
    CompareOp compare_op = CompareOp::Eq;
    std::uint32_t height = 1; // 1 + the tallest operand; bounded by the parser (kMaxExprHeight)
    std::vector<std::unique_ptr<Expr>> operands;
};
using ExprPtr = std::unique_ptr<Expr>;

// ---------------------------------------------------------------- types and values

struct TypeExpr {
    enum class Kind : std::uint8_t { Int, Bool, Enum, Named };
    Kind kind = Kind::Int;
    SourceRange range;
    std::int64_t low = 0, high = 0; // Int
    std::vector<Ident> values;      // Enum, ascending importance
    Ident name;                     // Named
};

// A constant in an agent, a default, a distribution: an int, true/false, or an enum value name.
struct Literal {
    enum class Kind : std::uint8_t { Int, Bool, Name };
    Kind kind = Kind::Int;
    SourceRange range;
    std::int64_t int_value = 0;
    bool bool_value = false;
    Ident name;
};

// ---------------------------------------------------------------- declarations

struct TypeDecl {
    Ident name;
    TypeExpr type;
    SourceRange range;
};

struct FeatureDecl {
    Ident name;
    TypeExpr type;
    std::optional<std::int64_t> cost;
    SourceRange cost_range;
    std::optional<Literal> default_value;
    // How explanations name the feature and its values: `label "number of passengers"`,
    // `unit "passenger", "passengers"` (singular, plural; one string serves both).
    std::string label, unit, unit_plural;
    // A bool's `phrase "I have an emergency flag", "I have no emergency flag"`: what disclosing
    // true, then false, says. Empty when not given; phrase_range is where it was.
    std::string phrase_true, phrase_false;
    SourceRange phrase_range;
    SourceRange range;
};

struct CostSpec {
    bool present = false;
    bool split = false; // `cost hypothesis N, fact M`
    std::int64_t hypothesis = 0;
    std::int64_t fact = 0;
    SourceRange range;
};

struct AttackTarget {
    enum class Kind : std::uint8_t { Name, Range, Below };
    Kind kind = Kind::Name;
    Ident first; // Name, Range
    Ident last;  // Range
    SourceRange range;
};

struct AttacksClause {
    std::vector<AttackTarget> targets;
    std::vector<Ident> except;
    SourceRange range;
};

struct ArgumentDecl {
    Ident name;
    std::string sentence;
    SourceRange sentence_range;
    std::string hypothesis_sentence; // `hypothesis "..."` after the sentence; empty: derived
    bool motion = false;
    CostSpec cost;
    ExprPtr hypothesis;         // optional (default true)
    ExprPtr fact;               // required for arguments, absent for motions
    bool uses_template = false; // `= TEMPLATE(ARGS)`
    Ident template_name;
    std::vector<ExprPtr> template_args;
    SourceRange template_range;
    std::vector<AttacksClause> attacks;
    SourceRange range;
};

struct Param {
    enum class Kind : std::uint8_t { Feature, Int, Bool, Named };
    Ident name;
    Kind kind = Kind::Feature;
    Ident type_name; // Named: an enum type declared with `type`
    SourceRange range;
};

struct TemplateDecl {
    Ident name;
    std::vector<Param> params;
    ExprPtr hypothesis; // optional
    ExprPtr fact;       // required
    SourceRange range;
};

struct DefDecl {
    Ident name;
    std::vector<Param> params;
    ExprPtr body;
    SourceRange range;
};

struct AgentDecl {
    struct Assignment {
        Ident feature;
        Literal value;
    };
    Ident name;
    std::string display_name;           // `agent city_bus "City bus"`; empty: from the name
    std::optional<std::int64_t> budget; // `agent x budget 10 { ... }`
    SourceRange budget_range;
    std::vector<Assignment> values;
    SourceRange range;
};

struct Distribution {
    enum class Kind : std::uint8_t { Uniform, Weighted, Fixed };
    struct Weight {
        Literal value;
        double weight = 0;
        SourceRange weight_range;
    };
    Kind kind = Kind::Uniform;
    Literal low, high;           // Uniform: ints, or enum values (by rank)
    std::vector<Weight> weights; // Weighted
    Literal fixed;               // Fixed
    SourceRange range;
};

struct PopulationDecl {
    struct FeatureDistribution {
        Ident feature;
        Distribution distribution;
    };
    std::vector<FeatureDistribution> features;
    std::vector<ExprPtr> constraints; // `require EXPR`
    SourceRange range;
};

// `expect ["..."] PRO vs OPP [motion M] [under S [S_OPP] [budget B [B_OPP]]]: WINNER wins
// [by ARGUMENT] [, convinced | conceded]` (grammar/README.md, "Expectations").
struct ExpectAgent {
    bool inline_description = false; // `{ f = v, ... }`; else a sample agent's `name`
    Ident name;
    std::vector<AgentDecl::Assignment> values;
    SourceRange range;
};

struct ExpectDecl {
    std::string description; // optional, what the author means ("health outranks age")
    ExpectAgent pro, opp;
    std::optional<Ident> motion;
    bool dialogue = false;         // `under ...`: a dialogue, else omega (full information)
    std::vector<Ident> strategies; // 1 or 2 (proponent's, opponent's)
    std::vector<Literal> budgets;  // 0..2: an Int, or the Name `unlimited`
    SourceRange play_range;
    Ident winner; // `pro`, `opp`, or the name of one of the two sample agents
    std::optional<Ident> deciding;
    std::optional<Ident> end; // `convinced` / `conceded`
    SourceRange range;
};

struct ImportDecl {
    std::string module; // "std.compare"
    SourceRange range;
};

// One parsed file: a culture or a module.
struct Module {
    enum class Kind : std::uint8_t { Missing, Culture, Module };
    FileId file = 0;
    Kind kind = Kind::Missing;
    Ident name; // culture name, or the dotted module name
    std::string description;
    SourceRange header_range;
    std::vector<ImportDecl> imports;
    std::optional<Ident> accounting;
    std::optional<std::int64_t> budget;
    SourceRange budget_range;
    std::vector<TypeDecl> types;
    std::vector<FeatureDecl> features;
    std::vector<ArgumentDecl> arguments; // motions and arguments, declaration order
    std::vector<TemplateDecl> templates;
    std::vector<DefDecl> defs;
    std::vector<AgentDecl> agents;
    std::vector<PopulationDecl> populations;
    std::vector<ExpectDecl> expectations;
};

} // namespace culture::syntax
