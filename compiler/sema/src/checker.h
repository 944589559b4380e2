#pragma once
// The state shared by the checking passes: the IR being built, the symbol tables (hash maps, so
// that a 10,000-argument culture checks in linear time) and the diagnostics sink. Each pass is
// a member function defined in its own file:
//   check_types.cpp      types, features, literal values
//   check_expr.cpp       expressions: typing, helper calls, three-valued-safe lowering to IR
//   check_arguments.cpp  motions, arguments, templates
//   check_attacks.cpp    attack clauses -> the attack relation
//   check_agents.cpp     agents and the population
//   check_declarations.cpp  every type, helper and template on its own, used or not

#include "culture/base/suggest.h"
#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/syntax/ast.h"

#include <algorithm>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace culture::sema {

using diagnostics::Code;
using diagnostics::SourceRange;
using ir::ExprId;
using ir::FeatureId;
using ir::Type;

// What a helper or template parameter stands for inside the body being checked.
struct Binding {
    std::string name;
    bool is_feature = false;
    FeatureId feature = 0;      // is_feature
    ExprId value = ir::kNoExpr; // !is_feature: the argument, already checked
    Type type;                  // !is_feature
};

// A declaration checked on its own binds each `feature` parameter to kAnyFeature: its value has
// any type (Type::error(), which no expression has otherwise) and matches every type, since the
// parameter may name a feature of any type. Only its uses say which.
inline constexpr FeatureId kAnyFeature = 0xffffffffU;
inline bool matches(Type a, Type b) {
    return a == b || a.kind == Type::Kind::Error || b.kind == Type::Kind::Error;
}

struct Env {
    std::vector<Binding> params;
    const Binding* find(const std::string& name) const {
        for (const Binding& b : params) {
            if (b.name == name) {
                return &b;
            }
        }
        return nullptr;
    }
};

// Where an expression is being checked: what it may read and how to describe it.
struct ExprContext {
    bool allow_other = true;
    Code other_code = Code::E032;          // reported when `other` is read but not allowed
    std::optional<SourceRange> other_read; // the first `other.x` read (through helpers too)
    std::string what;                      // "the hypothesis of `Older`"
    SourceRange where;                     // the verifier, for notes
    bool height_reported = false;
    std::size_t nodes = 0; // IR nodes made for this verifier (helpers expanded)
    bool too_big = false;  // the node budget ran out: stop checking, already reported
    std::vector<const syntax::DefDecl*> calls; // helpers being expanded, innermost last
};

struct EnumValue {
    ir::EnumId enum_id = 0;
    std::int32_t rank = 0;
};

class Checker {
  public:
    Checker(diagnostics::SourceManager& sources, diagnostics::Diagnostics& diags)
        : sources_(sources), diags_(diags) {}

    ir::Culture out;

    // Passes, in order.
    void declare_module_items(const syntax::Module& module); // types, defs, templates
    void check_header(const syntax::Module& main);
    void check_features(const syntax::Module& main);
    void check_arguments(const syntax::Module& main);
    void check_cost_totals(const syntax::Module& main); // check_arguments.cpp
    void check_attacks(const syntax::Module& main);
    void check_agents(const syntax::Module& main);
    void check_population(const syntax::Module& main);
    // After the agents and arguments (check_expectations.cpp); `strategies` are the names the
    // runtime knows (CheckOptions::strategies).
    void check_expectations(const syntax::Module& main, const std::vector<std::string>& strategies);
    // Last: the declarations of each file (imported modules, then the main file) on their own.
    // `notes` (where a module is imported) go with each error found in them.
    struct DeclarationFile {
        const syntax::Module* module;
        std::vector<std::pair<std::string, SourceRange>> notes;
    };
    void check_declarations(const std::vector<DeclarationFile>& files);
    // There, a call is not expanded: it has the type of the helper's body checked on its own
    // (once), so checking stays linear and an error in the helper is reported once, in it.
    ExprId call_alone(const syntax::DefDecl& def, SourceRange call, ExprContext& ctx);
    bool checking_alone(const syntax::DefDecl& def) const; // its body is being checked
    // Where `attacker` is said to attack `target` (check_attacks.cpp): the target's name, range
    // or `below` in the attacker's clauses; the attacker's name if none says so.
    SourceRange attack_site(const syntax::Module& main, ir::ArgumentId attacker,
                            ir::ArgumentId target) const;

    bool has_errors() const { return diags_.has_errors(); }

    // Expressions (check_expr.cpp). kNoExpr means an error was reported.
    ExprId check_expr(const syntax::Expr& e, const Env& env, ExprContext& ctx,
                      std::optional<Type> hint = std::nullopt);
    // A verifier: checked, then required to be bool.
    ExprId check_verifier(const syntax::Expr& e, const Env& env, ExprContext& ctx);
    // Binds call arguments to parameters (helpers and templates share this).
    bool bind_params(const std::vector<syntax::Param>& params,
                     const std::vector<syntax::ExprPtr>& args, SourceRange call,
                     SourceRange callee_decl, const std::string& callee, const Env& outer,
                     ExprContext& ctx, Env& bound);

    // The type a value parameter declares (E021 when unknown). The `feature` kind has none.
    std::optional<Type> param_type(const syntax::Param& p);
    // A template must have a `fact:` verifier (E039 otherwise).
    bool template_has_fact(const syntax::TemplateDecl& t);

    // An agent's values from its assignments, defaults filled in (check_agents.cpp); `who`
    // ("agent `belle`") names it in messages, `where` takes E042.
    using AgentAssignment = syntax::AgentDecl::Assignment;
    std::vector<std::int32_t> agent_values(const std::vector<AgentAssignment>& given,
                                           const std::string& who, SourceRange where);

    // Types and values (check_types.cpp).
    std::optional<Type> resolve_type(const syntax::TypeExpr& t, const std::string& owner);
    std::optional<std::int32_t> literal_value(const syntax::Literal& l, FeatureId feature,
                                              std::string_view what);
    // "int", "bool", "enum `severity`": an enum's name is often its feature's, so the word
    // says that the type is meant ("compares int with severity" read as the feature).
    std::string type_name(Type t) const {
        return t.kind == Type::Kind::Enum ? "enum `" + ir::type_name(out, t) + "`"
                                          : ir::type_name(out, t);
    }
    // The bounds of `FEATURE ~ uniform LO..HI` (check_agents.cpp); nullopt when reported.
    std::optional<std::pair<std::int64_t, std::int64_t>>
    uniform_bounds(const syntax::Distribution& d, FeatureId f);

    // Reports once per (code, place): a template or helper used by many arguments would
    // otherwise repeat the same error for every use.
    diagnostics::Diagnostic* report(Code code, SourceRange range, std::string message);
    void note(std::string message, SourceRange range);

    ExprId add(ir::Expr e, ExprContext& ctx);

    std::unordered_map<std::string, const syntax::TypeDecl*> types;
    std::unordered_map<const syntax::TypeDecl*, std::optional<Type>> resolved_types;
    std::unordered_map<std::string, const syntax::DefDecl*> defs;
    std::unordered_map<std::string, const syntax::TemplateDecl*> templates;
    std::unordered_map<std::string, FeatureId> features;
    std::unordered_map<std::string, ir::ArgumentId> arguments;
    std::unordered_map<std::string, std::vector<EnumValue>> enum_values;
    std::vector<SourceRange> argument_names; // the name of each argument, for notes
    std::vector<bool> default_written;       // per feature: the author wrote a `default`
    std::vector<bool> agent_has_error;       // per sample agent: its own description has one

    // The keys of a symbol table, for "did you mean" (culture/base/suggest.h).
    template <typename Map> static std::vector<std::string> names_of(const Map& map) {
        std::vector<std::string> out;
        out.reserve(map.size());
        for (const auto& entry : map) {
            out.push_back(entry.first);
        }
        std::sort(out.begin(), out.end()); // deterministic ties
        return out;
    }
    // "; did you mean `x`?" over the names of a table (empty when nothing is close).
    template <typename Map> static std::string suggest(std::string_view wanted, const Map& map) {
        return base::did_you_mean(wanted, names_of(map));
    }
    // A hint for a helper or template that a standard module declares but the culture does
    // not import: "; `higher` is in std.compare: add `import std.compare`".
    std::string stdlib_hint(const std::string& name) const;
    std::vector<std::string> import_path; // where modules are looked up, for stdlib_hint

    // The helper calls and template uses being expanded, outermost (the author's line) first:
    // report() places errors inside them at the use site.
    struct Expansion {
        SourceRange site;
        std::string what; // "template `exclusive`", "helper `higher`"
    };
    std::vector<Expansion> expansions;

  private:
    diagnostics::Diagnostic* report_once(Code code, SourceRange range, std::uint64_t key,
                                         std::string message);
    static std::uint64_t place_key(Code code, SourceRange range) {
        return (std::uint64_t{static_cast<std::uint16_t>(code)} << 48) ^
               (std::uint64_t{range.file} << 32) ^ range.begin;
    }
    diagnostics::SourceManager& sources_;
    diagnostics::Diagnostics& diags_;
    std::unordered_set<std::uint64_t> reported_;
    std::unordered_set<std::uint64_t> placed_; // (code, place) of every error, also of uses'
    const DeclarationFile* alone_ = nullptr;   // check_declarations: the file being checked
    struct AloneDef {
        const DeclarationFile* file = nullptr;
        bool checking = false, done = false;
        std::optional<Type> type;              // done: the body's type; nullopt after an error
        std::optional<SourceRange> other_read; // done: its first read of `other`, if any
    };
    std::optional<Type> def_alone(const syntax::DefDecl& def);
    std::unordered_map<const syntax::DefDecl*, AloneDef> alone_defs_;
    std::size_t alone_depth_ = 0; // helpers being checked on their own for a call, nested
    bool last_suppressed_ = false;
    // Helper expansions that failed, by helper and binding (expansion_key): a failure makes no
    // IR nodes, so the node budget would not stop `def d6(n: int) = d5(n) + d5(n)` over a
    // failing d5 from re-expanding it 2^k times (a 1.4 KB source ran for minutes). The same
    // call again fails the same way, and its errors are already reported.
    std::unordered_set<std::string> failed_expansions_;
    static std::string expansion_key(const syntax::DefDecl& def, const Env& bound,
                                     const ExprContext& ctx, std::optional<Type> hint);
};

// IR trees taller than this (after helpers are expanded) are rejected, which bounds the
// recursion of every later pass.
inline constexpr std::uint32_t kMaxIrHeight = 4000;
inline constexpr std::size_t kMaxHelperDepth = 64;
// Helpers are expanded in place, so `def h(v: int) = g(v) + g(v)` doubles per level; a verifier
// that grows beyond this many IR nodes is rejected instead of exhausting memory.
inline constexpr std::size_t kMaxVerifierNodes = std::size_t{1} << 18;
// The whole culture's work is bounded too, not only each verifier's (issue #9): every verifier
// is written out as bytecode (about 11 bytes per operation with its line table in a .cbin) and
// evaluated per agent, or per pair of agents in a study; `attacks below` on n arguments states
// n(n-1)/2 attacks, and each costs 40 bytes in a .cbin (itself and its 4 expanded attacks). The
// limits keep the worst accepted culture's .cbin under the 64 MiB a .cbin may be
// (io::kMaxInputBytes) and its check, build and play under about a second and 200 MB; a
// population's constraints are evaluated for up to 65,536 candidates by check and up to 10,000
// times per drawn agent, so they get a budget of their own. E060 / E059 at the verifier or the
// clause that crosses the limit (README "Limits").
inline constexpr std::size_t kMaxCultureOperations = std::size_t{1} << 21;
inline constexpr std::size_t kMaxPopulationOperations = std::size_t{1} << 10;
inline constexpr std::size_t kMaxCultureAttacks = 1'000'000;
// Each sample agent holds a value for every feature (defaults filled in), so a source of N
// features with defaults and M empty agents `agent a {}` holds N x M values: 4,000 features and
// 10,000 agents (a 284 KB source) made 40 million, 327 MB to check and a 161 MB .cbin. E061 at
// the agent that crosses the limit (16 MB of values in a .cbin).
inline constexpr std::size_t kMaxAgentValues = 4'000'000;
// A feature of an enum type holds the type's value names (in the compiled culture and the
// .cbin, and as weights in a population), so `type E = enum {10,000 values}` and 1,000 features
// of type E (a 96 KB source) made 10 million names: 322 MB to check, an 89 MB .cbin. E062 at the
// feature that crosses the limit.
inline constexpr std::size_t kMaxFeatureValues = 1'000'000;

} // namespace culture::sema
