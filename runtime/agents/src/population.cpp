#include "culture/agents/population.h"

#include "culture/base/seeds.h"
#include "culture/vm/machine.h"

#include <fmt/format.h>
#include <numeric>

namespace culture::agents {

namespace {

constexpr int kMaxDraws = 10000;

// The per-culture part of drawing, built once for a whole population.
class Drawer {
  public:
    explicit Drawer(const model::Culture& culture)
        : culture_(culture), stack_(vm::max_stack(culture)) {
        for (model::FeatureId f = 0; f < culture.features.size(); ++f) {
            distributions_.push_back(feature_distribution(culture, f));
        }
    }

    Parsed<model::Agent> draw(std::string name, base::Rng& rng) {
        model::Agent agent;
        agent.name = std::move(name);
        agent.values.resize(culture_.features.size());
        model::ChunkId last_rejection = 0;
        for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
            for (model::FeatureId f = 0; f < culture_.features.size(); ++f) {
                agent.values[f] = draw_value(culture_.features[f], distributions_[f], rng);
            }
            bool accepted = true;
            for (model::ChunkId constraint : culture_.population.constraints) {
                // A constraint reads only self; `other` is the candidate too, never read.
                if (!vm::holds(culture_, constraint, agent.values, agent.values, stack_)) {
                    accepted = false;
                    last_rejection = constraint;
                    break;
                }
            }
            if (accepted) {
                return agent;
            }
        }
        const model::Chunk& rejected = culture_.chunks.at(last_rejection);
        return SpecError{fmt::format(
            "population: {} draws in a row broke the constraint {}{} (`culture check` says how "
            "often draws meet the constraints)",
            kMaxDraws, rejected.label,
            rejected.location.line > 0 ? fmt::format(" at line {}", rejected.location.line)
                                       : std::string())};
    }

  private:
    const model::Culture& culture_;
    std::vector<model::Distribution> distributions_;
    std::vector<std::int64_t> stack_;
};

} // namespace

model::Value draw_value(const model::Feature& feature, const model::Distribution& dist,
                        base::Rng& rng) {
    switch (dist.kind) {
    case model::Distribution::Kind::Fixed:
        return dist.low;
    case model::Distribution::Kind::Uniform:
        return static_cast<model::Value>(rng.between(dist.low, dist.high));
    case model::Distribution::Kind::Weighted: {
        const double total = std::accumulate(dist.weights.begin(), dist.weights.end(), 0.0);
        if (total <= 0.0) {
            return feature.min;
        }
        double pick = rng.unit() * total;
        for (std::size_t i = 0; i < dist.weights.size(); ++i) {
            pick -= dist.weights[i];
            if (pick < 0.0 && dist.weights[i] > 0.0) {
                return feature.min + static_cast<model::Value>(i);
            }
        }
        // Rounding left `pick` just above zero: the last value with weight.
        for (std::size_t i = dist.weights.size(); i-- > 0;) {
            if (dist.weights[i] > 0.0) {
                return feature.min + static_cast<model::Value>(i);
            }
        }
        return feature.min;
    }
    }
    return feature.min;
}

std::uint64_t agent_seed(std::uint64_t run_seed, std::uint64_t trial, std::uint64_t agent) {
    return base::stream_seed(base::trial_seed(run_seed, trial), base::TrialStream::Agent, agent);
}

model::Distribution feature_distribution(const model::Culture& culture, model::FeatureId f) {
    const model::Population& population = culture.population;
    if (population.declared && population.features.size() == culture.features.size()) {
        return population.features[f];
    }
    const model::Feature& feature = culture.features.at(f);
    if (feature.default_value) {
        return {
            model::Distribution::Kind::Fixed, *feature.default_value, *feature.default_value, {}};
    }
    return {model::Distribution::Kind::Uniform, feature.min, feature.max, {}};
}

Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name, base::Rng& rng) {
    return Drawer(culture).draw(std::move(name), rng);
}

Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name,
                                std::uint64_t run_seed, std::uint64_t trial, std::uint64_t agent) {
    base::Rng rng(agent_seed(run_seed, trial, agent));
    return draw_agent(culture, std::move(name), rng);
}

Parsed<std::vector<model::Agent>> draw_population(const model::Culture& culture, std::size_t count,
                                                  std::uint64_t run_seed, std::uint64_t trial) {
    Drawer drawer(culture);
    std::vector<model::Agent> agents;
    agents.reserve(count);
    for (std::size_t k = 0; k < count; ++k) {
        base::Rng rng(agent_seed(run_seed, trial, k));
        Parsed<model::Agent> agent = drawer.draw("agent" + std::to_string(k), rng);
        if (auto* error = std::get_if<SpecError>(&agent)) {
            return *error;
        }
        agents.push_back(std::get<model::Agent>(std::move(agent)));
    }
    return agents;
}

} // namespace culture::agents
