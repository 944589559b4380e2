#pragma once
// The compiled culture: what the compiler produces, what `culture build` writes to a .cbin file
// and what the runtime loads. It holds the base culture (A, R, K) with costs and verifiers, the
// alteroceptive expansion in canonical order, the verifier bytecode, the sample agents and the
// population. Plain data: the compiler fills it, the runtime reads it; no behaviour lives here
// beyond name lookups.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::model {

// Bumped whenever the .cbin layout or the opcode encoding changes.
// 2: agent budgets; 3: Feature::default_value; 4: XXH64 checksum at the end.
inline constexpr std::uint32_t kFormatVersion = 5;

using FeatureId = std::uint32_t;  // index into Culture::features
using ArgumentId = std::uint32_t; // index into Culture::arguments (base culture)
using NodeId = std::uint32_t;     // index into Culture::nodes (expanded culture, canonical order)
using ChunkId = std::uint32_t;    // index into Culture::chunks
using Value = std::int32_t;       // a feature value: enum rank, 0/1 for bool, or the integer

// 1-based line and column in the source file; 0 means "no position".
struct SourceLocation {
    std::uint32_t line = 0;
    std::uint32_t column = 0;
};

enum class FeatureKind : std::uint8_t { Enum, Int, Bool };

struct Feature {
    std::string name;
    FeatureKind kind = FeatureKind::Int;
    // Enum: value names in ascending order of importance (value = index). Bool: {"false","true"}.
    std::vector<std::string> values;
    Value min = 0;         // smallest value of the domain (0 for enums and bools)
    Value max = 0;         // largest value of the domain (values.size() - 1 for enums, 1 for bools)
    std::int32_t cost = 0; // privacy cost of disclosing this feature (per-feature accounting)
    // The value an agent that does not give this feature takes (JSON files, inline specs, the
    // REPL, population draws without a distribution). nullopt: every agent must give it.
    std::optional<Value> default_value;
    SourceLocation location;
    // How explanations name it: a noun phrase ("number of passengers") and the unit of its
    // values, singular and plural ("passenger", "passengers"). Empty when the author gave none.
    std::string label, unit, unit_plural;
    // A bool's disclosure as the author phrased it: "I have an emergency flag" (true), "I have
    // no emergency flag" (false). Empty when not given (explain then derives one).
    std::string phrase_true, phrase_false;
};

// A verifier: a straight-line bytecode program in Culture::code[offset, offset + size).
struct Chunk {
    std::string label; // e.g. "Older.fact", "Older.hypothesis", "population.require#1"
    std::uint32_t offset = 0;
    std::uint32_t size = 0;
    std::uint32_t max_stack = 0; // deepest stack the chunk reaches (the VM preallocates)
    SourceLocation location;     // the verifier expression
};

// Maps a code offset to the source position of the expression that emitted it.
struct LineEntry {
    std::uint32_t code_offset = 0;
    SourceLocation location;
};

enum class Form : std::uint8_t { Hypothesis, Fact };
enum class Role : std::uint8_t { Pro, Opp };

inline constexpr Role adversary(Role r) {
    return r == Role::Pro ? Role::Opp : Role::Pro;
}

struct Argument {
    std::string name;
    std::string sentence; // human sentence for explanations, e.g. "I am older than you."
    // What raising the hypothesis says ("I may be older than you."); empty: derived from
    // `sentence` by explain::as_hypothesis.
    std::string hypothesis_sentence;
    bool motion = false;
    std::int32_t hypothesis_cost = 0; // tau of Name.H.* under per-argument accounting
    std::int32_t fact_cost = 0;       // tau of Name.F.* (unused for motions)
    ChunkId hypothesis = 0;           // may the speaker raise the hypothesis? reads self only
    ChunkId fact = 0;                 // does the verified fact hold? reads self and other
    // Features of the speaker disclosed by uttering each form, ascending, no duplicates.
    //   fact_discloses       = every feature the fact verifier reads, through self or other;
    //   hypothesis_discloses = fact_discloses + the features the hypothesis verifier reads.
    // Why both positions: the adversary evaluates the same fact verifier with the roles swapped,
    // so it needs whatever the verifier reads of `other`. A fact X.F.w only ever attacks X.H.w'
    // or X.F.w' (expansion rules 2-3), both of which disclosed these features, so a fact move is
    // always evaluated with everything it reads known: the knowledge-based dialogue and the
    // full-information fast path agree.
    std::vector<FeatureId> hypothesis_discloses;
    std::vector<FeatureId> fact_discloses;
    SourceLocation location;
};

// Privacy spending is counted in int32. A culture whose costs could add up past kMaxTotalCost
// is refused (by the checker, with a location, and by the loader), so no sum overflows and no
// finite budget is confused with kUnlimitedBudget (= INT32_MAX, the runtime's "no limit").
inline constexpr std::int64_t kMaxTotalCost = 2'147'483'647;
// The largest finite budget; INT32_MAX itself means "unlimited".
inline constexpr std::int32_t kMaxBudget = 2'147'483'646;
// What an argument's forms can cost in one dialogue, at most: under per-argument accounting
// each side may utter its hypothesis and (not for motions) its fact. Under per-feature
// accounting the bound is the sum of the feature costs instead.
inline std::int64_t spendable_cost(std::int32_t hypothesis_cost, std::int32_t fact_cost,
                                   bool motion) {
    return 2 * std::int64_t{hypothesis_cost} + (motion ? 0 : 2 * std::int64_t{fact_cost});
}

// An attack between two base arguments (ArgumentId) or two expanded nodes (NodeId).
struct Attack {
    std::uint32_t attacker = 0;
    std::uint32_t target = 0;
    friend bool operator==(const Attack&, const Attack&) = default;
};

// One argument of the alteroceptive expansion. Canonical order: for each base argument in
// declaration order, a motion gives [H.pro, H.opp], any other [H.pro, H.opp, F.pro, F.opp].
struct Node {
    ArgumentId argument = 0;
    Form form = Form::Hypothesis;
    Role role = Role::Pro;
};

// A named sample agent declared in the culture file: one value per feature.
struct Agent {
    std::string name;
    std::vector<Value> values;
    SourceLocation location;
    std::string display_name;           // "City bus"; empty: explanations derive it from name
    std::optional<std::int32_t> budget; // the agent's own privacy budget, when declared
};

// How a random agent's feature is drawn.
struct Distribution {
    enum class Kind : std::uint8_t { Uniform, Weighted, Fixed };
    Kind kind = Kind::Uniform;
    Value low = 0, high = 0;     // Uniform: inclusive bounds. Fixed: low is the value.
    std::vector<double> weights; // Weighted: one weight per value of the domain (min..max)
};

// How random agents of this culture are drawn: per-feature distributions, then rejection of
// draws that violate a constraint (each a chunk evaluated with self = the candidate).
struct Population {
    bool declared = false;
    std::vector<Distribution> features; // one per feature
    std::vector<ChunkId> constraints;
};

enum class Accounting : std::uint8_t {
    PerArgument, // each uttered argument costs its tau (the paper's Privacy-Aware Dialogue)
    PerFeature,  // an utterance costs the features it newly discloses (the paper's T(x))
};

struct Culture {
    std::string name;
    std::string description;
    std::string source_path;
    Accounting accounting = Accounting::PerArgument;
    std::optional<std::int32_t> default_budget;

    std::vector<Feature> features;
    std::vector<Argument> arguments; // base culture A, declaration order
    std::vector<Attack> attacks;     // base culture R over ArgumentId, sorted, unique

    std::vector<Node> nodes;          // expansion A_x, canonical order
    std::vector<Attack> node_attacks; // expansion R_x over NodeId, sorted, unique

    std::vector<std::uint8_t> code;
    std::vector<Chunk> chunks;
    std::vector<LineEntry> lines; // sorted by code_offset

    std::vector<Agent> agents;
    Population population;

    // "Older.H.pro", "Seat.H.opp", ...
    std::string node_name(NodeId id) const;
    // The privacy cost of a node under per-argument accounting.
    std::int32_t node_cost(NodeId id) const;
    // What uttering a node costs under the culture's accounting, charged to a speaker that has
    // disclosed none of its features yet: tau per argument; per feature, the sum of the costs
    // of the features it discloses (features disclosed before are free, so later it may cost
    // less). What dumps and the REPL show.
    std::int32_t charged_cost(NodeId id) const;
    // The sum of the costs of some features (per-feature accounting).
    std::int32_t features_cost(const std::vector<FeatureId>& disclosed) const;
    // The verifier chunk of a node.
    ChunkId node_chunk(NodeId id) const;
    // The speaker features disclosed by uttering a node.
    const std::vector<FeatureId>& node_discloses(NodeId id) const;
    std::optional<NodeId> find_node(std::string_view wanted) const;
    std::optional<ArgumentId> find_argument(std::string_view wanted) const;
    std::optional<FeatureId> find_feature(std::string_view wanted) const;
    std::optional<std::size_t> find_agent(std::string_view wanted) const;
    // The privacy budget an agent plays with when no option overrides it: its own `budget`,
    // else the culture's; nullopt means unlimited.
    std::optional<std::int32_t> budget_of(const Agent& agent) const {
        return agent.budget ? agent.budget : default_budget;
    }
    // The first node of a base argument in canonical order (its H.pro).
    NodeId first_node(ArgumentId id) const;
};

// Short names used in dumps and node names: "H"/"F", "pro"/"opp".
std::string_view form_letter(Form f);
std::string_view role_name(Role r);

} // namespace culture::model
