#include "population_check.h"

#include "culture/vm/machine.h"
#include "draw_cases.h"

#include <algorithm>
#include <fmt/format.h>
#include <optional>
#include <vector>

namespace culture::compiler {

namespace {

using diagnostics::Code;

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

// The rates through the constraints in order, or with `only` the rate of that one alone, over
// the cases of the features the constraints read.
Rates measure(const ir::Culture& checked, const model::Culture& culture,
              std::optional<std::size_t> only = std::nullopt) {
    const std::size_t nc = culture.population.constraints.size();
    std::vector<bool> read(culture.features.size(), false);
    for (ir::ExprId e : checked.population.constraints) {
        mark_reads(checked, e, read, read);
    }
    const DrawCases cases(culture, read);
    Rates rates{std::vector<double>(nc, 0.0), std::vector<double>(nc, 0.0), cases.exact()};
    Evaluator evaluator(culture);
    cases.visit([&](const std::vector<model::Value>& values, double weight) {
        evaluator.add(values, weight, rates, only);
    });
    return rates;
}

std::string rate_text(double p, bool exact) {
    if (p <= 0.0) {
        return exact ? "no drawn agent" : fmt::format("none of {} sampled agents", kSampledDraws);
    }
    return fmt::format("{}1 drawn agent in {:.0f}", exact ? "" : "about ", 1.0 / p);
}

// E058 and W007; false when one of them fired (drawing fails or nearly always does).
bool check_drawable(const ir::Culture& checked, const model::Culture& culture,
                    diagnostics::Diagnostics& diags, bool warnings) {
    const std::size_t nc = culture.population.constraints.size();
    if (nc == 0 || checked.population.constraint_ranges.size() != nc) {
        return true;
    }
    const Rates rates = measure(checked, culture);
    // The first constraint where the rate through it falls too low is the one to name.
    std::size_t k = 0;
    while (k + 1 < nc && rates.prefix[k] >= kNearlyImpossible) {
        ++k;
    }
    const double p = rates.prefix[k];
    if (p >= kNearlyImpossible) {
        return true;
    }
    const auto& where = checked.population.constraint_ranges;
    const bool impossible = rates.exact && p <= 0.0; // certain only when every case was seen
    if (!impossible && !warnings) {
        return false;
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
    return false;
}

// "accessible_needs = 50, cohort = 40": the values of the features `expr` reads.
std::string values_read(const ir::Culture& checked, const model::Culture& culture, ir::ExprId expr,
                        const std::vector<model::Value>& values) {
    std::vector<bool> read(culture.features.size(), false);
    mark_reads(checked, expr, read, read);
    std::string out;
    for (model::FeatureId f = 0; f < read.size(); ++f) {
        if (!read[f]) {
            continue;
        }
        const model::Feature& feature = culture.features[f];
        const model::Value v = values.at(f);
        const auto index = static_cast<std::size_t>(std::int64_t{v} - feature.min);
        out += fmt::format("{}{} = {}", out.empty() ? "" : ", ", feature.name,
                           feature.kind != model::FeatureKind::Int && index < feature.values.size()
                               ? feature.values[index]
                               : std::to_string(v));
    }
    return out;
}

// The source of a constraint, on one line and at most 80 characters.
std::string constraint_text(const diagnostics::SourceManager& sources, diagnostics::SourceRange r) {
    const std::string& text = sources.file(r.file).text();
    std::string out;
    for (std::size_t i = r.begin; i < r.end && i < text.size(); ++i) {
        const char c = text[i] == '\n' || text[i] == '\r' || text[i] == '\t' ? ' ' : text[i];
        if (c != ' ' || (!out.empty() && out.back() != ' ')) {
            out += c;
        }
    }
    return out.size() > 80 ? out.substr(0, 77) + "..." : out;
}

// E063: a sample agent the population could never draw, at the first `require` it breaks.
void check_sample_agents(const ir::Culture& checked, const model::Culture& culture,
                         const diagnostics::SourceManager& sources,
                         diagnostics::Diagnostics& diags) {
    const auto& constraints = culture.population.constraints;
    if (constraints.empty() || checked.population.constraints.size() != constraints.size() ||
        checked.agents.size() != culture.agents.size()) {
        return;
    }
    std::vector<std::int64_t> stack(vm::max_stack(culture));
    for (std::size_t a = 0; a < culture.agents.size(); ++a) {
        const std::vector<model::Value>& values = culture.agents[a].values;
        for (std::size_t k = 0; k < constraints.size(); ++k) {
            if (vm::holds(culture, constraints[k], values, values, stack)) {
                continue;
            }
            const ir::ExprId expr = checked.population.constraints[k];
            const diagnostics::SourceRange where = checked.population.constraint_ranges[k];
            diags.report(Code::E063, checked.agents[a].range,
                         fmt::format("sample agent `{}` breaks the population's `require {}` "
                                     "({}): the population draws no agent like it",
                                     checked.agents[a].name, constraint_text(sources, where),
                                     values_read(checked, culture, expr, values)));
            diags.note("the `require` it breaks", where);
            break;
        }
    }
}

} // namespace

void check_population(const ir::Culture& checked, const model::Culture& culture,
                      const diagnostics::SourceManager& sources, diagnostics::Diagnostics& diags,
                      const PopulationScope& scope) {
    const bool drawable = check_drawable(checked, culture, diags, scope.warnings);
    check_sample_agents(checked, culture, sources, diags);
    // Over a population that can hardly be drawn every argument would look unraisable; and
    // without a `population` block the author has not said which agents exist (drawing then
    // takes the defaults and uniform domains, which would make every defaulted flag "never").
    if (drawable && scope.warnings && scope.arguments && culture.population.declared) {
        check_population_arguments(checked, culture, diags);
    }
}

} // namespace culture::compiler
