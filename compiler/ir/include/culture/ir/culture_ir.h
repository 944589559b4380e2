#pragma once
// The culture IR: a checked culture (A, R, K) with costs, typed verifiers and resolved names.
// Produced by compiler/sema from the AST, consumed by compiler/codegen. Verifier expressions
// live in one flat pool (Culture::exprs) and refer to each other by index; helper and template
// calls are already expanded in place, enum values are ranks, features are ids.

#include "culture/diagnostics/source.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace culture::ir {

using diagnostics::SourceRange;
using ExprId = std::uint32_t;
using FeatureId = std::uint32_t;
using ArgumentId = std::uint32_t;
using EnumId = std::uint32_t;

inline constexpr ExprId kNoExpr = 0xffffffffU;

// The type of a value: int, bool, or one particular enum.
struct Type {
    enum class Kind : std::uint8_t { Int, Bool, Enum, Error };
    Kind kind = Kind::Error;
    EnumId enum_id = 0; // Enum only
    friend bool operator==(const Type&, const Type&) = default;
    static Type integer() { return {Kind::Int, 0}; }
    static Type boolean() { return {Kind::Bool, 0}; }
    static Type enumeration(EnumId id) { return {Kind::Enum, id}; }
    static Type error() { return {Kind::Error, 0}; }
};

// The operations of a verifier; they map one to one onto the bytecode (opcodes.def).
enum class Op : std::uint8_t {
    Const,     // value
    LoadSelf,  // feature
    LoadOther, // feature
    Neg,
    Not,
    Abs,
    Add,
    Sub,
    Mul,
    Div,
    Mod,
    Min,
    Max,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
    Select, // operands: condition, then, else
};

int arity(Op op);

struct Expr {
    Op op = Op::Const;
    Type type;
    std::int32_t value = 0; // Const
    FeatureId feature = 0;  // LoadSelf, LoadOther
    std::array<ExprId, 3> operands{kNoExpr, kNoExpr, kNoExpr};
    std::uint32_t height = 1; // 1 + the tallest operand
    // Operations once shared operands are written out (1 + the operands' sizes): a helper's
    // value parameter is one node however often the body reads it, but codegen emits the tree.
    std::uint32_t size = 1;
    SourceRange range; // the source expression (possibly inside a helper or template)
};

struct EnumType {
    std::string name; // the `type` name, or the feature's name for an inline enum
    std::vector<std::string> values;
    SourceRange range;
};

struct Feature {
    std::string name;
    Type type;
    std::int32_t min = 0, max = 0; // domain bounds (ranks for enums, 0..1 for bools)
    std::int32_t cost = 0;
    std::optional<std::int32_t> default_value;
    std::string label, unit, unit_plural;  // for explanations; empty when not given
    std::string phrase_true, phrase_false; // a bool's `phrase`; empty when not given
    SourceRange range;
};

struct Argument {
    std::string name;
    std::string sentence;
    std::string hypothesis_sentence; // empty: explanations derive it from `sentence`
    bool motion = false;
    std::int32_t hypothesis_cost = 0;
    std::int32_t fact_cost = 0;
    ExprId hypothesis = kNoExpr; // kNoExpr: always true
    ExprId fact = kNoExpr;       // kNoExpr for motions
    SourceRange hypothesis_range, fact_range;
    SourceRange range;
};

struct Attack {
    ArgumentId attacker = 0;
    ArgumentId target = 0;
    friend bool operator==(const Attack&, const Attack&) = default;
};

struct Agent {
    std::string name;
    std::string display_name;           // empty: explanations derive it from `name`
    std::optional<std::int32_t> budget; // the agent's own privacy budget
    std::vector<std::int32_t> values;   // one per feature
    SourceRange range;
};

struct Distribution {
    enum class Kind : std::uint8_t { Uniform, Weighted, Fixed };
    Kind kind = Kind::Uniform;
    std::int32_t low = 0, high = 0; // Uniform bounds; Fixed: low
    std::vector<double> weights;    // Weighted: one per value min..max
};

struct Population {
    bool declared = false;
    std::vector<Distribution> features; // one per feature
    std::vector<ExprId> constraints;
    std::vector<SourceRange> constraint_ranges;
};

// An expectation, checked (grammar/README.md, "Expectations"). The agents are resolved to
// values; a budget left out is nullopt (then `culture play`'s rule: the agent's, the culture's,
// unlimited).
struct ExpectAgent {
    std::string name;                   // the sample agent's, or "" for one described inline
    std::string display_name;           // the sample agent's display name, if any
    std::optional<std::int32_t> budget; // the sample agent's own budget
    std::vector<std::int32_t> values;   // one per feature
};

struct Expectation {
    std::string description;
    std::string text; // the declaration as written, for reports
    ExpectAgent pro, opp;
    std::optional<ArgumentId> motion; // nullopt: the first motion
    bool dialogue = false;
    std::array<std::string, 2> strategies;              // pro, opp (dialogue only)
    std::array<std::optional<std::int32_t>, 2> budgets; // pro, opp; INT32_MAX = unlimited
    bool pro_wins = true;
    std::optional<ArgumentId> deciding;
    std::optional<bool> conceded; // the loser's end: conceded (true) or convinced (false)
    SourceRange range;
};

enum class Accounting : std::uint8_t { PerArgument, PerFeature };

struct Culture {
    std::string name;
    std::string description;
    std::string source_path;
    Accounting accounting = Accounting::PerArgument;
    std::optional<std::int32_t> budget;
    std::vector<EnumType> enums;
    std::vector<Feature> features;
    std::vector<Argument> arguments; // declaration order
    std::vector<Attack> attacks;     // sorted, unique
    std::vector<Agent> agents;
    Population population;
    std::vector<Expectation> expectations;
    std::vector<Expr> exprs; // the expression pool
};

// "int", "bool" or the enum's name, for messages and dumps.
std::string type_name(const Culture& culture, Type type);
// A value of a type as written in source: an enum value name, true/false, or the integer.
std::string value_name(const Culture& culture, Type type, std::int32_t value);

// `culture dump --ir`.
std::string dump(const Culture& culture);
// One expression as an S-expression with feature and enum value names.
std::string dump_expr(const Culture& culture, ExprId id);

} // namespace culture::ir
