#include "culture/random/random_culture.h"

#include "culture/base/rng.h"
#include "culture/model/expand.h"
#include "culture/model/opcodes.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace culture::random {

namespace {

using model::Opcode;

// Base attacks between sampled argument indices (before dropping unconnected arguments).
struct AttackSampler {
    std::uint32_t n;
    std::vector<std::vector<std::uint32_t>> targets; // attacker -> targets, unsorted
    std::vector<std::uint32_t> connected;            // in order of first connection
    std::vector<char> is_connected;
    std::vector<char> reached;

    explicit AttackSampler(std::uint32_t size)
        : n(size), targets(size), is_connected(size, 0), reached(size, 0) {
        connect(0);
    }

    void connect(std::uint32_t x) {
        if (!is_connected[x]) {
            is_connected[x] = 1;
            connected.push_back(x);
        }
    }

    void add(std::uint32_t a, std::uint32_t b) {
        if (std::find(targets[a].begin(), targets[a].end(), b) == targets[a].end()) {
            targets[a].push_back(b);
        }
    }

    // One sample: an attacker of higher index onto an already connected target, then the
    // transitive step (the attacker also attacks everything the target reaches).
    void sample(base::Rng& rng) {
        std::uint32_t a = 0, b = 0;
        do {
            a = static_cast<std::uint32_t>(rng.between(1, n - 1));
            b = connected[rng.below(connected.size())];
        } while (b >= a);
        add(a, b);
        connect(a);
        std::fill(reached.begin(), reached.end(), 0);
        std::vector<std::uint32_t> stack(targets[b].begin(), targets[b].end());
        while (!stack.empty()) {
            const std::uint32_t c = stack.back();
            stack.pop_back();
            if (reached[c]) {
                continue;
            }
            reached[c] = 1;
            add(a, c); // c < b < a: attacks always point to lower indices
            stack.insert(stack.end(), targets[c].begin(), targets[c].end());
        }
    }
};

struct CodeWriter {
    model::Culture& c;

    model::ChunkId begin(std::string label, std::uint32_t max_stack) {
        c.chunks.push_back(
            {std::move(label), static_cast<std::uint32_t>(c.code.size()), 0, max_stack, {}});
        return static_cast<model::ChunkId>(c.chunks.size() - 1);
    }
    void op(Opcode o) { c.code.push_back(static_cast<std::uint8_t>(o)); }
    void u16(std::uint32_t v) {
        c.code.push_back(static_cast<std::uint8_t>(v & 0xFF));
        c.code.push_back(static_cast<std::uint8_t>((v >> 8) & 0xFF));
    }
    void i32(std::int32_t v) {
        const auto u = static_cast<std::uint32_t>(v);
        for (int k = 0; k < 4; ++k) {
            c.code.push_back(static_cast<std::uint8_t>((u >> (8 * k)) & 0xFF));
        }
    }
    void end(model::ChunkId id) {
        model::Chunk& chunk = c.chunks[id];
        chunk.size = static_cast<std::uint32_t>(c.code.size()) - chunk.offset;
    }

    // PUSH_CONST 1, RETURN
    model::ChunkId always(std::string label) {
        const auto id = begin(std::move(label), 1);
        op(Opcode::PUSH_CONST);
        i32(1);
        op(Opcode::RETURN);
        end(id);
        return id;
    }
    // LOAD_SELF f, LOAD_OTHER f, GT, RETURN
    model::ChunkId greater(std::string label, model::FeatureId f) {
        const auto id = begin(std::move(label), 2);
        op(Opcode::LOAD_SELF);
        u16(f);
        op(Opcode::LOAD_OTHER);
        u16(f);
        op(Opcode::GT);
        op(Opcode::RETURN);
        end(id);
        return id;
    }
};

// The paper's reading: a random spanning tree (each argument attacks one of lower index) makes
// one connected component; then distinct higher -> lower attacks are added uniformly among the
// pairs not yet taken, until `attacks` in all.
void sample_paper(AttackSampler& sampler, std::uint64_t attacks, base::Rng& rng) {
    const std::uint32_t n = sampler.n;
    std::vector<char> taken(std::size_t{n} * n, 0);
    for (std::uint32_t a = 1; a < n; ++a) {
        const auto b = static_cast<std::uint32_t>(rng.below(a));
        sampler.add(a, b);
        sampler.connect(a);
        taken[std::size_t{a} * n + b] = 1;
    }
    for (std::uint64_t count = n - 1; count < attacks; ++count) {
        std::uint32_t a = 0, b = 0;
        do {
            a = static_cast<std::uint32_t>(rng.between(1, n - 1));
            b = static_cast<std::uint32_t>(rng.below(a));
        } while (taken[std::size_t{a} * n + b]);
        taken[std::size_t{a} * n + b] = 1;
        sampler.add(a, b);
    }
}

} // namespace

std::uint64_t paper_min_attacks(std::uint32_t arguments) {
    return arguments < 2 ? 0 : arguments - 1;
}

std::uint64_t paper_max_attacks(std::uint32_t arguments) {
    return std::uint64_t{arguments} * (arguments - (arguments > 0 ? 1 : 0)) / 2;
}

model::Culture random_culture(std::uint64_t seed, const RandomCultureOptions& options) {
    base::Rng rng(seed);
    const std::uint32_t n = std::max<std::uint32_t>(options.arguments, 2);
    const bool paper = options.convention == Convention::Paper;
    if (paper && (options.attack_samples < paper_min_attacks(n) ||
                  options.attack_samples > paper_max_attacks(n))) {
        throw std::invalid_argument("--attacks " + std::to_string(options.attack_samples) +
                                    " is outside " + std::to_string(paper_min_attacks(n)) + ".." +
                                    std::to_string(paper_max_attacks(n)) + " for " +
                                    std::to_string(n) + " arguments");
    }

    // Costs are drawn first, one per sampled argument (authors) or per argument form (paper).
    std::vector<std::int32_t> cost(n, 0), fact_cost(n, 0);
    for (std::uint32_t i = 1; i < n; ++i) {
        cost[i] = static_cast<std::int32_t>(rng.between(options.min_cost, options.max_cost));
        fact_cost[i] =
            paper ? static_cast<std::int32_t>(rng.between(options.min_cost, options.max_cost))
                  : cost[i];
    }
    AttackSampler sampler(n);
    if (paper) {
        sample_paper(sampler, options.attack_samples, rng);
    } else {
        for (std::uint32_t s = 0; s < options.attack_samples; ++s) {
            sampler.sample(rng);
        }
    }

    // Keep the connected arguments, in index order, renumbered densely.
    std::vector<std::uint32_t> new_id(n, ~std::uint32_t{0});
    std::vector<std::uint32_t> kept;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (sampler.is_connected[i]) {
            new_id[i] = static_cast<std::uint32_t>(kept.size());
            kept.push_back(i);
        }
    }

    model::Culture c;
    c.name = (paper ? "paper" : "random") + std::to_string(seed);
    c.description = "Random alteroceptive culture (seed " + std::to_string(seed) + ")";
    CodeWriter code{c};
    for (std::uint32_t k = 0; k < kept.size(); ++k) {
        model::Argument arg;
        if (k == 0) {
            arg.name = "motion";
            arg.motion = true;
            arg.hypothesis = code.always("motion.hypothesis");
            arg.fact = arg.hypothesis;
        } else {
            const auto f = static_cast<model::FeatureId>(c.features.size());
            model::Feature feature;
            feature.name = "f" + std::to_string(k);
            feature.kind = model::FeatureKind::Int;
            feature.min = 0;
            feature.max = options.feature_max;
            c.features.push_back(std::move(feature));
            arg.name = "a" + std::to_string(k);
            arg.hypothesis_cost = cost[kept[k]];
            arg.fact_cost = fact_cost[kept[k]];
            arg.hypothesis = code.always(arg.name + ".hypothesis");
            arg.fact = code.greater(arg.name + ".fact", f);
            arg.hypothesis_discloses = {f};
            arg.fact_discloses = {f};
        }
        c.arguments.push_back(std::move(arg));
    }
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b : sampler.targets[a]) {
            c.attacks.push_back({new_id[a], new_id[b]});
        }
    }
    std::sort(c.attacks.begin(), c.attacks.end(), [](const auto& x, const auto& y) {
        return x.attacker != y.attacker ? x.attacker < y.attacker : x.target < y.target;
    });
    c.population.declared = true;
    for (const model::Feature& f : c.features) {
        c.population.features.push_back({model::Distribution::Kind::Uniform, f.min, f.max, {}});
    }
    model::expand(c);
    return c;
}

} // namespace culture::random
