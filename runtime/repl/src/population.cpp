#include "culture/repl/population.h"

#include "culture/vm/machine.h"

#include <fmt/format.h>
#include <numeric>

namespace culture::repl {

namespace {

constexpr int kMaxDraws = 10000;

model::Value draw_value(const model::Feature& feature, const model::Distribution* dist,
                        base::Rng& rng) {
    if (dist == nullptr) {
        return static_cast<model::Value>(rng.between(feature.min, feature.max));
    }
    switch (dist->kind) {
    case model::Distribution::Kind::Fixed:
        return dist->low;
    case model::Distribution::Kind::Uniform:
        return static_cast<model::Value>(rng.between(dist->low, dist->high));
    case model::Distribution::Kind::Weighted: {
        const double total = std::accumulate(dist->weights.begin(), dist->weights.end(), 0.0);
        if (total <= 0.0) {
            return feature.min;
        }
        double pick = rng.unit() * total;
        for (std::size_t i = 0; i < dist->weights.size(); ++i) {
            pick -= dist->weights[i];
            if (pick < 0.0 && dist->weights[i] > 0.0) {
                return feature.min + static_cast<model::Value>(i);
            }
        }
        // Rounding left `pick` just above zero: the last value with weight.
        for (std::size_t i = dist->weights.size(); i-- > 0;) {
            if (dist->weights[i] > 0.0) {
                return feature.min + static_cast<model::Value>(i);
            }
        }
        return feature.min;
    }
    }
    return feature.min;
}

} // namespace

Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name, base::Rng& rng) {
    const model::Population& population = culture.population;
    const bool has_distributions =
        population.declared && population.features.size() == culture.features.size();
    std::vector<std::int64_t> stack(vm::max_stack(culture));
    model::Agent agent;
    agent.name = std::move(name);
    agent.values.resize(culture.features.size());
    model::ChunkId last_rejection = 0;
    for (int attempt = 0; attempt < kMaxDraws; ++attempt) {
        for (model::FeatureId f = 0; f < culture.features.size(); ++f) {
            const model::Distribution* dist = has_distributions ? &population.features[f] : nullptr;
            agent.values[f] = draw_value(culture.features[f], dist, rng);
        }
        bool accepted = true;
        for (model::ChunkId constraint : population.constraints) {
            // A constraint reads only self; `other` is the candidate too, never read.
            if (!vm::holds(culture, constraint, agent.values, agent.values, stack)) {
                accepted = false;
                last_rejection = constraint;
                break;
            }
        }
        if (accepted) {
            return agent;
        }
    }
    return SpecError{fmt::format("population: {} draws in a row broke the constraint {}", kMaxDraws,
                                 culture.chunks.at(last_rejection).label)};
}

} // namespace culture::repl
