// W008 and W009: the arguments seen through the agents the population draws. W004/W005 ask
// whether a verifier can hold for any values of the features' domains; these ask it of the
// agents that exist: the ones the population draws and its `require` constraints accept. An
// argument none of them can raise is dead weight in every study and dialogue; one that every
// agent can raise and verify against every other never depends on who argues.
#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/vm/machine.h"
#include "draw_cases.h"
#include "population_check.h"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>

namespace culture::compiler {

namespace {

using diagnostics::Code;

// The bytecode all arguments together may run, in instructions (cases x the verifier's and the
// constraints' code): a culture of thousands of arguments or of huge verifiers gets its first
// arguments checked and no pause in the editor (2^24 is about 0.1 s). An example culture's
// arguments take a few thousand cases each.
constexpr std::uint64_t kMaxWork = std::uint64_t{1} << 24;

// How often a verifier holds among the accepted cases: only agents that meet the `require`
// constraints count, as the drawer rejects the others.
struct Share {
    double accepted = 0.0;
    double held = 0.0;
    bool exact = true;
    std::uint64_t cases = 0;
    bool never() const { return accepted > 0.0 && held <= 0.0; }
    bool always() const { return accepted > 0.0 && held >= accepted * (1.0 - 1e-12); }
};

// One side's accepted agents, told apart only by the features the verifier reads of that side:
// each distinct combination of those values with its probability. A verifier of `category`
// under ten constraints over eight features has 5 values to try, not the 5,670 agents.
struct Side {
    std::vector<model::FeatureId> read;
    std::map<std::vector<model::Value>, double> weight; // values of `read` -> probability
    bool exact = true;
};

class ArgumentMeasure {
  public:
    ArgumentMeasure(const ir::Culture& checked, const model::Culture& culture)
        : checked_(checked), culture_(culture), stack_(vm::max_stack(culture)) {
        for (ir::ExprId e : checked.population.constraints) {
            std::vector<bool>& reads =
                constraint_reads_.emplace_back(culture.features.size(), false);
            mark_reads(checked, e, reads, reads);
        }
        for (model::FeatureId f = 0; f < culture.features.size(); ++f) {
            base_.push_back(agents::feature_distribution(culture, f).low);
        }
    }

    // nullopt when the work budget is spent.
    std::optional<Share> measure(ir::ExprId expr, model::ChunkId chunk, bool pair) {
        const std::size_t nf = culture_.features.size();
        std::vector<bool> self(nf, false), other(nf, false);
        mark_reads(checked_, expr, self, pair ? other : self);
        const std::optional<Side> s = side(self);
        const std::optional<Side> o = pair ? side(other) : std::optional<Side>(Side{});
        if (!s || !o) {
            return std::nullopt;
        }
        if (s->weight.empty() || (pair && o->weight.empty())) {
            return Share{}; // nobody accepted: neither never nor always
        }
        const std::uint64_t pairs = s->weight.size() * std::max<std::size_t>(o->weight.size(), 1);
        Share share;
        share.exact = s->exact && o->exact && pairs <= kExactCombinations;
        share.cases = share.exact ? pairs : kSampledDraws;
        if (!spend(share.cases * std::max<std::uint32_t>(culture_.chunks[chunk].size, 1))) {
            return std::nullopt;
        }
        std::vector<model::Value> sv = base_, ov = base_;
        auto evaluate = [&](const auto& a, const auto& b, double weight) {
            set(sv, s->read, a);
            set(ov, o->read, b);
            share.accepted += weight;
            if (vm::holds(culture_, chunk, sv, pair ? ov : sv, stack_)) {
                share.held += weight;
            }
        };
        const std::vector<model::Value> none;
        if (share.exact) {
            for (const auto& [a, wa] : s->weight) {
                if (!pair) {
                    evaluate(a, none, wa);
                    continue;
                }
                for (const auto& [b, wb] : o->weight) {
                    evaluate(a, b, wa * wb);
                }
            }
            return share;
        }
        // Too many pairs: draw them, each side from its accepted agents (fixed seed).
        base::Rng rng(2);
        const auto sa = cumulative(*s), ob = cumulative(*o);
        for (int n = 0; n < kSampledDraws; ++n) {
            evaluate(pick(sa, rng), pair ? pick(ob, rng) : none, 1.0 / kSampledDraws);
        }
        return share;
    }

  private:
    using Cumulative = std::vector<std::pair<double, const std::vector<model::Value>*>>;

    static void set(std::vector<model::Value>& values, const std::vector<model::FeatureId>& read,
                    const std::vector<model::Value>& key) {
        for (std::size_t i = 0; i < key.size(); ++i) {
            values[read[i]] = key[i];
        }
    }
    static Cumulative cumulative(const Side& side) {
        Cumulative out;
        double total = 0.0;
        for (const auto& [key, w] : side.weight) {
            total += w;
            out.emplace_back(total, &key);
        }
        return out;
    }
    static const std::vector<model::Value>& pick(const Cumulative& c, base::Rng& rng) {
        const double u = rng.unit() * c.back().first;
        auto it = std::lower_bound(c.begin(), c.end(), u,
                                   [](const auto& e, double x) { return e.first < x; });
        return *(it == c.end() ? c.back() : *it).second;
    }

    bool spend(std::uint64_t work) {
        if (spent_ + work > kMaxWork) {
            spent_ = kMaxWork;
            return false;
        }
        spent_ += work;
        return true;
    }

    // The accepted agents projected on `verifier_reads`; nullopt when the budget is spent. An
    // empty map means no drawn agent is accepted (E058's business, not these warnings').
    std::optional<Side> side(const std::vector<bool>& verifier_reads) {
        std::vector<bool> reads = verifier_reads;
        const std::vector<model::ChunkId> constraints = close_over_constraints(reads);
        const Accepted* accepted = accepted_agents(reads, constraints);
        if (accepted == nullptr) {
            return std::nullopt;
        }
        Side out;
        out.exact = accepted->exact;
        std::vector<std::size_t> column; // where each feature read is in accepted->features
        for (std::size_t i = 0; i < accepted->features.size(); ++i) {
            if (verifier_reads[accepted->features[i]]) {
                out.read.push_back(accepted->features[i]);
                column.push_back(i);
            }
        }
        std::vector<model::Value> key(out.read.size());
        for (const auto& [values, weight] : accepted->agents) {
            for (std::size_t i = 0; i < column.size(); ++i) {
                key[i] = values[column[i]];
            }
            out.weight[key] += weight;
        }
        return out;
    }

    // The agents the constraints accept, over the features `reads` (a closure of
    // close_over_constraints): enumerated once per closure, as verifiers of one group of
    // related features (boat.culture's category, rank and tasking) share it.
    struct Accepted {
        std::vector<model::FeatureId> features;
        std::vector<std::pair<std::vector<model::Value>, double>> agents;
        bool exact = true;
    };
    const Accepted* accepted_agents(const std::vector<bool>& reads,
                                    const std::vector<model::ChunkId>& constraints) {
        if (auto it = accepted_.find(reads); it != accepted_.end()) {
            return &it->second;
        }
        const DrawCases cases(culture_, reads);
        std::uint64_t code = 1;
        for (model::ChunkId c : constraints) {
            code += culture_.chunks[c].size;
        }
        if (!spend(cases.count() * code)) {
            return nullptr;
        }
        Accepted out;
        out.exact = cases.exact();
        for (model::FeatureId f = 0; f < reads.size(); ++f) {
            if (reads[f]) {
                out.features.push_back(f);
            }
        }
        cases.visit([&](const std::vector<model::Value>& values, double weight) {
            for (model::ChunkId c : constraints) {
                if (!vm::holds(culture_, c, values, values, stack_)) {
                    return;
                }
            }
            std::vector<model::Value>& row =
                out.agents.emplace_back(std::vector<model::Value>(out.features.size()), weight)
                    .first;
            for (std::size_t i = 0; i < out.features.size(); ++i) {
                row[i] = values[out.features[i]];
            }
        });
        return &accepted_.emplace(reads, std::move(out)).first->second;
    }

    // The constraints that bear on features `reads`, which grows by what they read: features are
    // drawn independently, so constraints that share no feature with these, even through other
    // constraints, do not change how often a verifier of them holds among accepted agents.
    std::vector<model::ChunkId> close_over_constraints(std::vector<bool>& reads) const {
        std::vector<bool> taken(constraint_reads_.size(), false);
        std::vector<model::ChunkId> out;
        for (bool grew = true; grew;) {
            grew = false;
            for (std::size_t k = 0; k < constraint_reads_.size(); ++k) {
                bool shares = false;
                for (std::size_t f = 0; f < reads.size() && !taken[k] && !shares; ++f) {
                    shares = reads[f] && constraint_reads_[k][f];
                }
                if (!shares) {
                    continue;
                }
                taken[k] = grew = true;
                out.push_back(culture_.population.constraints[k]);
                for (std::size_t f = 0; f < reads.size(); ++f) {
                    reads[f] = reads[f] || constraint_reads_[k][f];
                }
            }
        }
        return out;
    }

    const ir::Culture& checked_;
    const model::Culture& culture_;
    std::vector<std::int64_t> stack_;
    std::vector<std::vector<bool>> constraint_reads_;
    std::vector<model::Value> base_;
    std::map<std::vector<bool>, Accepted> accepted_;
    std::uint64_t spent_ = 0;
};

// "exact: every combination of the values the population draws" / "sampled: 5000 draws".
std::string how(const Share& s, std::string_view what) {
    return s.exact
               ? fmt::format("exact, over every {} the population can draw", what)
               : fmt::format("an estimate from {} sampled {}s with a fixed seed", s.cases, what);
}

} // namespace

void check_population_arguments(const ir::Culture& checked, const model::Culture& culture,
                                diagnostics::Diagnostics& diags) {
    if (checked.arguments.size() != culture.arguments.size()) {
        return;
    }
    // W004/W005 already say so of these (for every value of the domains, not only drawn ones).
    std::set<std::uint32_t> never_anyway;
    for (const diagnostics::Diagnostic& d : diags.all()) {
        if (d.code == Code::W004 || d.code == Code::W005) {
            never_anyway.insert(d.range.begin);
        }
    }
    ArgumentMeasure measure(checked, culture);
    for (std::size_t i = 0; i < checked.arguments.size(); ++i) {
        const ir::Argument& a = checked.arguments[i];
        if (a.motion || a.fact == ir::kNoExpr || never_anyway.count(a.range.begin) > 0) {
            continue;
        }
        std::optional<Share> hypothesis;
        if (a.hypothesis != ir::kNoExpr) {
            hypothesis = measure.measure(a.hypothesis, culture.arguments[i].hypothesis, false);
            if (!hypothesis) {
                return;
            }
            if (hypothesis->never()) {
                diags.report(Code::W008, a.range,
                             fmt::format("no agent the population draws can raise `{}`: its "
                                         "hypothesis holds for none of them ({})",
                                         a.name, how(*hypothesis, "agent")));
                diags.note("the hypothesis is here", a.hypothesis_range);
                continue;
            }
        }
        const std::optional<Share> fact = measure.measure(a.fact, culture.arguments[i].fact, true);
        if (!fact) {
            return;
        }
        if (fact->never()) {
            diags.report(Code::W008, a.range,
                         fmt::format("no agent the population draws can verify `{}` against "
                                     "another: its fact holds for no pair of them ({}), so it "
                                     "is only ever raised as a hypothesis and never verified",
                                     a.name, how(*fact, "pair")));
            diags.note("the fact is here", a.fact_range);
        } else if (fact->always() && (!hypothesis || hypothesis->always())) {
            diags.report(Code::W009, a.range,
                         fmt::format("every agent the population draws can raise `{}` and "
                                     "verify it against every other ({}): it decides the same "
                                     "way whoever argues; if it should depend on the agents, "
                                     "give its fact a condition",
                                     a.name, how(*fact, "pair")));
            diags.note("the fact is here", a.fact_range);
        }
    }
}

} // namespace culture::compiler
