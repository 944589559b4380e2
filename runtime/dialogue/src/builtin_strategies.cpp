// The paper's four strategies and ours (cornering). See strategy.h for what each prefers.

#include "culture/dialogue/builtin_strategies.h"

namespace culture::dialogue {

namespace {

class RandomStrategy final : public Strategy {
  public:
    std::string_view name() const override { return "random"; }
    NodeId choose(const MoveContext&, std::span<const NodeId> affordable,
                  DialogueRng& rng) const override {
        return affordable[static_cast<std::size_t>(rng.below(affordable.size()))];
    }
};

// Lowest cost for the mover now. Under per-argument accounting that is a fixed ranking by tau;
// under per-feature accounting the cost depends on what the mover already disclosed.
class MinCostStrategy final : public Strategy {
  public:
    explicit MinCostStrategy(const DialogueTables& tables)
        : ranked_("min_cost", tables, [&](NodeId n) { return tables.node_cost(n); }),
          static_(tables.accounting() == model::Accounting::PerArgument) {}
    std::string_view name() const override { return "min_cost"; }
    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  DialogueRng& rng) const override {
        if (static_) {
            return ranked_.choose(context, affordable, rng);
        }
        NodeId best = affordable.front();
        std::int32_t best_cost = context.cost(context.mover, best);
        for (NodeId n : affordable) {
            std::int32_t c = context.cost(context.mover, n);
            if (c < best_cost) {
                best = n;
                best_cost = c;
            }
        }
        return best;
    }
    std::span<const std::uint32_t> ranking() const override {
        return static_ ? ranked_.ranking() : std::span<const std::uint32_t>{};
    }
    const RankedAttackers* ranked_attackers() const override {
        return static_ ? ranked_.ranked_attackers() : nullptr;
    }

  private:
    RankingStrategy ranked_;
    bool static_;
};

// Ours. The adversary's possible answers to a move m are structural: its nodes that attack m,
// were not uttered and are not attacked by anything uttered (m included). Their verifiers are
// not consulted, since the mover cannot know the adversary's description. Classes, best first:
//   0  no possible answer at all: the adversary is convinced (a fair win);
//   1  every possible answer costs more than the adversary has left: it must concede;
//   2  anything else.
// Within a class the defensive ranking decides (fewest attackers, then lowest id).
class CorneringStrategy final : public Strategy {
  public:
    explicit CorneringStrategy(const DialogueTables& tables)
        : defensive_("defensive", tables,
                     [&](NodeId n) { return std::int64_t{tables.attacks_received(n)}; }),
          scratch_words_(tables.words()) {}
    std::string_view name() const override { return "cornering"; }
    bool budget_blind() const override { return false; }

    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  DialogueRng&) const override {
        const DialogueTables& t = *context.tables;
        const Role adversary = model::adversary(context.mover);
        const auto rank = defensive_.ranking();
        NodeId best = affordable.front();
        int best_class = 3;
        for (NodeId m : affordable) {
            int cls = answer_class(context, t, adversary, m);
            if (cls < best_class || (cls == best_class && rank[m] < rank[best])) {
                best = m;
                best_class = cls;
            }
        }
        return best;
    }

  private:
    int answer_class(const MoveContext& context, const DialogueTables& t, Role adversary,
                     NodeId m) const {
        const Word* attackers = t.attackers_of(m);
        const Word* own = t.role_nodes(adversary);
        const Word* hit_by_m = t.targets_of(m);
        bool any_answer = false;
        bool affordable_answer = false;
        for (std::uint32_t w = 0; w < scratch_words_; ++w) {
            Word answers = attackers[w] & own[w] & ~context.uttered[w] & ~context.attacked[w] &
                           ~hit_by_m[w] & ~t.self_attacking()[w];
            vm::for_each_bit(&answers, 1, [&](std::uint32_t bit) {
                any_answer = true;
                if (context.cost(adversary, w * 64 + bit) <= context.remaining(adversary)) {
                    affordable_answer = true;
                }
            });
        }
        return !any_answer ? 0 : !affordable_answer ? 1 : 2;
    }

    RankingStrategy defensive_;
    std::uint32_t scratch_words_;
};

} // namespace

std::vector<BuiltinStrategy> builtin_strategies() {
    return {
        {"random", "uniformly random among the affordable moves (seeded)",
         [](const DialogueTables&) { return std::make_unique<RandomStrategy>(); }},
        {"min_cost", "the lowest privacy cost",
         [](const DialogueTables& t) { return std::make_unique<MinCostStrategy>(t); }},
        {"offensive", "the most attacks made in the expanded culture",
         [](const DialogueTables& t) {
             return std::make_unique<RankingStrategy>(
                 "offensive", t, [&](NodeId n) { return -std::int64_t{t.attacks_made(n)}; });
         }},
        {"defensive", "the fewest attackers in the expanded culture",
         [](const DialogueTables& t) {
             return std::make_unique<RankingStrategy>(
                 "defensive", t, [&](NodeId n) { return std::int64_t{t.attacks_received(n)}; });
         }},
        {"cornering",
         "a move the adversary cannot answer (at all, then within its remaining budget), "
         "else defensive",
         [](const DialogueTables& t) { return std::make_unique<CorneringStrategy>(t); }},
    };
}

} // namespace culture::dialogue
