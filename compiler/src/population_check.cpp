#include "population_check.h"

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/vm/machine.h"

#include <algorithm>
#include <fmt/format.h>
#include <numeric>
#include <optional>
#include <vector>

namespace culture::compiler {

namespace {

using diagnostics::Code;

// The self features an IR expression reads.
void mark_reads(const ir::Culture& c, ir::ExprId root, std::vector<bool>& read) {
    std::vector<ir::ExprId> work{root};
    while (!work.empty()) {
        const ir::ExprId id = work.back();
        work.pop_back();
        if (id == ir::kNoExpr) {
            continue;
        }
        const ir::Expr& e = c.exprs[id];
        if (e.op == ir::Op::LoadSelf || e.op == ir::Op::LoadOther) {
            read[e.feature] = true;
        }
        for (int i = 0; i < ir::arity(e.op); ++i) {
            work.push_back(e.operands[static_cast<std::size_t>(i)]);
        }
    }
}

// The values a distribution can draw, with their probabilities.
struct Support {
    model::FeatureId feature = 0;
    std::vector<std::int32_t> values;
    std::vector<double> probability;
};

// nullopt when the support is larger than kExactCombinations (then only sampling will do).
std::optional<Support> support_of(const model::Culture& culture, model::FeatureId f) {
    const model::Distribution d = agents::feature_distribution(culture, f);
    Support s;
    s.feature = f;
    switch (d.kind) {
    case model::Distribution::Kind::Fixed:
        s.values.push_back(d.low);
        s.probability.push_back(1.0);
        break;
    case model::Distribution::Kind::Uniform: {
        const std::int64_t n = std::int64_t{d.high} - d.low + 1;
        if (n <= 0 || static_cast<std::uint64_t>(n) > kExactCombinations) {
            return std::nullopt;
        }
        for (std::int64_t v = d.low; v <= d.high; ++v) {
            s.values.push_back(static_cast<std::int32_t>(v));
            s.probability.push_back(1.0 / static_cast<double>(n));
        }
        break;
    }
    case model::Distribution::Kind::Weighted: {
        const double total = std::accumulate(d.weights.begin(), d.weights.end(), 0.0);
        for (std::size_t i = 0; i < d.weights.size(); ++i) {
            if (d.weights[i] > 0.0 && total > 0.0) {
                s.values.push_back(culture.features[f].min + static_cast<std::int32_t>(i));
                s.probability.push_back(d.weights[i] / total);
            }
        }
        break;
    }
    }
    return s;
}

// How often draws pass: per constraint alone, and through the first k constraints in order.
struct Rates {
    std::vector<double> alone;  // P(constraint k holds)
    std::vector<double> prefix; // P(constraints 0..k all hold)
    bool exact = true;
};

class Evaluator {
  public:
    explicit Evaluator(const model::Culture& culture)
        : culture_(culture), stack_(vm::max_stack(culture)) {}

    const std::vector<model::ChunkId>& constraints() const {
        return culture_.population.constraints;
    }
    // Adds one candidate of probability `weight` to the rates: to prefix[k] while constraints
    // 0..k hold (stopping at the first that fails, as the drawer does), or, with `only`, to
    // alone[only] when that one holds.
    void add(const std::vector<model::Value>& values, double weight, Rates& rates,
             std::optional<std::size_t> only) {
        if (only) {
            if (vm::holds(culture_, constraints()[*only], values, values, stack_)) {
                rates.alone[*only] += weight;
            }
            return;
        }
        for (std::size_t k = 0; k < constraints().size(); ++k) {
            if (!vm::holds(culture_, constraints()[k], values, values, stack_)) {
                return;
            }
            rates.prefix[k] += weight;
        }
    }

  private:
    const model::Culture& culture_;
    std::vector<std::int64_t> stack_;
};

// The rates through the constraints in order, or with `only` the rate of that one alone, by
// the same enumeration or the same sampled draws.
Rates measure(const ir::Culture& checked, const model::Culture& culture,
              std::optional<std::size_t> only = std::nullopt) {
    const std::size_t nf = culture.features.size();
    const std::size_t nc = culture.population.constraints.size();
    std::vector<bool> read(nf, false);
    for (ir::ExprId e : checked.population.constraints) {
        mark_reads(checked, e, read);
    }
    Rates rates{std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), true};
    Evaluator evaluator(culture);
    std::vector<model::Value> values(nf, 0);
    std::vector<Support> supports;
    std::uint64_t combinations = 1;
    for (model::FeatureId f = 0; f < nf; ++f) {
        values[f] = agents::feature_distribution(culture, f).low; // a value it can draw
        if (!read[f] || combinations > kExactCombinations) {
            continue;
        }
        std::optional<Support> s = support_of(culture, f);
        if (!s) {
            combinations = kExactCombinations + 1;
            continue;
        }
        combinations *= std::max<std::uint64_t>(s->values.size(), 1);
        supports.push_back(std::move(*s));
    }
    if (combinations <= kExactCombinations) {
        // Every combination of the values read, odometer-wise, with its probability.
        std::vector<std::size_t> at(supports.size(), 0);
        if (std::any_of(supports.begin(), supports.end(),
                        [](const Support& s) { return s.values.empty(); })) {
            return rates; // a weighted feature with no weight: nothing can be drawn
        }
        for (std::uint64_t n = 0; n < combinations; ++n) {
            double weight = 1.0;
            for (std::size_t i = 0; i < supports.size(); ++i) {
                values[supports[i].feature] = supports[i].values[at[i]];
                weight *= supports[i].probability[at[i]];
            }
            evaluator.add(values, weight, rates, only);
            for (std::size_t i = 0; i < supports.size(); ++i) {
                if (++at[i] < supports[i].values.size()) {
                    break;
                }
                at[i] = 0;
            }
        }
        return rates;
    }
    rates.exact = false;
    std::vector<std::pair<model::FeatureId, model::Distribution>> drawn;
    for (model::FeatureId f = 0; f < nf; ++f) {
        if (read[f]) {
            drawn.emplace_back(f, agents::feature_distribution(culture, f));
        }
    }
    base::Rng rng(1); // a fixed seed: the same culture always gets the same estimate
    for (int n = 0; n < kSampledDraws; ++n) {
        for (const auto& [f, distribution] : drawn) {
            values[f] = agents::draw_value(culture.features[f], distribution, rng);
        }
        evaluator.add(values, 1.0 / kSampledDraws, rates, only);
    }
    return rates;
}

std::string rate_text(double p, bool exact) {
    if (p <= 0.0) {
        return exact ? "no drawn agent" : fmt::format("none of {} sampled agents", kSampledDraws);
    }
    return fmt::format("{}1 drawn agent in {:.0f}", exact ? "" : "about ", 1.0 / p);
}

} // namespace

void check_population(const ir::Culture& checked, const model::Culture& culture,
                      diagnostics::Diagnostics& diags, bool warnings) {
    const std::size_t nc = culture.population.constraints.size();
    if (nc == 0 || checked.population.constraint_ranges.size() != nc) {
        return;
    }
    const Rates rates = measure(checked, culture);
    // The first constraint where the rate through it falls too low is the one to name.
    std::size_t k = 0;
    while (k + 1 < nc && rates.prefix[k] >= kNearlyImpossible) {
        ++k;
    }
    const double p = rates.prefix[k];
    if (p >= kNearlyImpossible) {
        return;
    }
    const auto& where = checked.population.constraint_ranges;
    const bool impossible = rates.exact && p <= 0.0; // certain only when every case was seen
    if (!impossible && !warnings) {
        return;
    }
    const double alone_rate = k == 0 ? p : measure(checked, culture, k).alone[k];
    const std::string alone =
        alone_rate <= 0.0 || k == 0
            ? ""
            : fmt::format(" together with the constraint{} before it", k > 1 ? "s" : "");
    const std::string rate = rate_text(p, rates.exact);
    if (impossible) {
        diags.report(Code::E058, where[k],
                     fmt::format("{} meets this `require`{}: drawing an agent from the "
                                 "population would always fail (play, the REPL's draw, studies)",
                                 rate, alone));
    } else {
        diags.report(Code::W007, where[k],
                     fmt::format("{} meets this `require`{}{}: drawing an agent gives up after "
                                 "10000 rejected draws in a row",
                                 rate, alone, rates.exact ? "" : " (an estimate)"));
    }
    if (!alone.empty()) {
        for (std::size_t j = 0; j < k && j < 10; ++j) {
            diags.note("an earlier constraint", where[j]);
        }
    }
}

} // namespace culture::compiler
