// The paper's four strategies and ours (cornering, prudent, assured). See strategy.h for what each
// prefers.

#include "culture/dialogue/builtin_strategies.h"

#include "culture/vm/machine.h"

#include <bit>
#include <limits>

namespace culture::dialogue {

namespace {

// The structural answers the look-ahead strategies (cornering, prudent) reason about: calls
// f(n) for each node n of role `who` that attacks `target` and would still be open once the
// nodes `then_uttered` are uttered too (n is none of them, not uttered, not attacked by
// anything uttered or by them, not self-attacking), ascending; stops when f returns false.
// Dense tables AND the rows a word at a time (the paper's cultures, where this is the inner
// loop of every move choice); sparse ones walk the attacker list.
template <class F>
void for_each_open_attacker(const MoveContext& c, Role who, NodeId target,
                            std::span<const NodeId> then_uttered, F&& f) {
    const DialogueTables& t = *c.tables;
    const Word* own = t.role_nodes(who);
    const auto excluded = [&](NodeId n) {
        for (NodeId x : then_uttered) {
            if (n == x) {
                return true;
            }
        }
        return false;
    };
    if (!t.dense()) {
        for (NodeId n : t.attackers(target)) {
            if (!base::test_bit(own, n) || base::test_bit(c.uttered, n) ||
                base::test_bit(c.attacked, n) || base::test_bit(t.self_attacking(), n) ||
                excluded(n)) {
                continue;
            }
            bool hit = false;
            for (NodeId x : then_uttered) {
                hit = hit || t.attacks(x, n);
            }
            if (!hit && !f(n)) {
                return;
            }
        }
        return;
    }
    const Word* attackers = t.attackers_of(target);
    const Word* self = t.self_attacking();
    for (std::uint32_t w = 0; w < t.words(); ++w) {
        Word open = attackers[w] & own[w] & ~c.uttered[w] & ~c.attacked[w] & ~self[w];
        for (NodeId x : then_uttered) {
            open &= ~t.targets_of(x)[w];
        }
        while (open != 0) {
            const NodeId n = w * 64 + static_cast<std::uint32_t>(std::countr_zero(open));
            open &= open - 1;
            if (!excluded(n) && !f(n)) {
                return;
            }
        }
    }
}

class RandomStrategy final : public Strategy {
  public:
    std::string_view name() const override { return "random"; }
    bool uniform() const override { return true; }
    bool budget_blind() const override { return true; }
    NodeId choose(const MoveContext&, std::span<const NodeId> affordable,
                  base::Rng& rng) const override {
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
    // The cost depends on what the mover disclosed, never on budgets.
    bool budget_blind() const override { return true; }
    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng& rng) const override {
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
                     [&](NodeId n) { return std::int64_t{tables.attacks_received(n)}; }) {}
    std::string_view name() const override { return "cornering"; }
    bool budget_blind() const override { return false; }

    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng&) const override {
        const Role adversary = model::adversary(context.mover);
        const auto rank = defensive_.ranking();
        NodeId best = affordable.front();
        int best_class = 3;
        for (NodeId m : affordable) {
            if (best_class == 0 && rank[m] > rank[best]) {
                continue; // cannot beat an unanswerable move ranked higher
            }
            int cls = answer_class(context, adversary, m);
            if (cls < best_class || (cls == best_class && rank[m] < rank[best])) {
                best = m;
                best_class = cls;
            }
        }
        return best;
    }

  private:
    static int answer_class(const MoveContext& context, Role adversary, NodeId m) {
        const std::int64_t room = context.remaining(adversary);
        int cls = 0;
        for_each_open_attacker(context, adversary, m, std::span(&m, 1), [&](NodeId n) {
            cls = context.cost(adversary, n) <= room ? 2 : 1;
            return cls != 2; // the adversary can afford an answer: nothing worse can follow
        });
        return cls;
    }

    RankingStrategy defensive_;
};

// Ours, aimed at subjective fairness: a dialogue that ends in a concession is unfair, so avoid
// moves that lead to one within two plies. For a move m it counts the traps: the adversary
// having structurally possible answers to m but none it can afford (it would concede), and each
// affordable answer a after which the mover would have possible replies but none it can afford
// (the mover would concede). Structural means attacking, unuttered, unattacked by anything
// uttered (m and a included); verifiers are not consulted, as the mover cannot know the
// adversary's description. Fewest traps first, then the defensive ranking, then the lowest id.
class PrudentStrategy final : public Strategy {
  public:
    explicit PrudentStrategy(const DialogueTables& tables)
        : defensive_("defensive", tables,
                     [&](NodeId n) { return std::int64_t{tables.attacks_received(n)}; }) {}
    std::string_view name() const override { return "prudent"; }
    bool budget_blind() const override { return false; }

    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng&) const override {
        const auto rank = defensive_.ranking();
        NodeId best = affordable.front();
        int best_traps = std::numeric_limits<int>::max();
        for (NodeId m : affordable) {
            if (best_traps == 0 && rank[m] > rank[best]) {
                continue; // cannot beat a trap-free move ranked higher
            }
            int traps = count_traps(context, m);
            if (traps < best_traps || (traps == best_traps && rank[m] < rank[best])) {
                best = m;
                best_traps = traps;
            }
        }
        return best;
    }

  private:
    static int count_traps(const MoveContext& c, NodeId m) {
        const Role me = c.mover;
        const Role them = model::adversary(me);
        const std::int64_t my_room = c.remaining(me) - c.cost(me, m);
        const std::int64_t their_room = c.remaining(them);
        int traps = 0;
        bool they_can_answer = false;
        bool they_can_afford = false;
        for_each_open_attacker(c, them, m, std::span(&m, 1), [&](NodeId a) {
            they_can_answer = true;
            if (c.cost(them, a) > their_room) {
                return true;
            }
            they_can_afford = true;
            bool i_can_reply = false;
            bool i_can_afford = false;
            const NodeId both[] = {m, a};
            for_each_open_attacker(c, me, a, both, [&](NodeId r) {
                i_can_reply = true;
                i_can_afford = c.cost(me, r) <= my_room;
                return !i_can_afford; // one affordable reply is enough
            });
            traps += (i_can_reply && !i_can_afford) ? 1 : 0;
            return true;
        });
        traps += (they_can_answer && !they_can_afford) ? 1 : 0;
        return traps;
    }

    RankingStrategy defensive_;
};

// Ours. An agent knows its own description, so before raising a hypothesis it can judge how
// likely it is to back it up: it runs the argument's fact verifier with itself as speaker
// against kReferences reference adversaries, drawn once per culture uniformly over the feature
// domains (a fixed seed, so the strategy is deterministic). Facts come first (they hold for
// sure), then hypotheses by that likelihood, then the defensive ranking, then the lowest id.
// Without the mover's description (a fast-path caller that passed none) it is defensive.
class AssuredStrategy final : public Strategy {
  public:
    static constexpr std::size_t kReferences = 32;
    static constexpr std::uint32_t kInlineStack = 64;

    explicit AssuredStrategy(const DialogueTables& tables)
        : tables_(&tables), defensive_("defensive", tables, [&](NodeId n) {
              return std::int64_t{tables.attacks_received(n)};
          }) {
        const model::Culture& c = tables.culture();
        base::Rng rng(0x5eed);
        references_.resize(kReferences * c.features.size());
        for (std::size_t r = 0; r < kReferences; ++r) {
            for (std::size_t f = 0; f < c.features.size(); ++f) {
                references_[r * c.features.size() + f] =
                    static_cast<model::Value>(rng.between(c.features[f].min, c.features[f].max));
            }
        }
        stack_size_ = vm::max_stack(c);
    }
    std::string_view name() const override { return "assured"; }
    bool budget_blind() const override { return true; }

    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng& rng) const override {
        if (context.self.empty()) {
            return defensive_.choose(context, affordable, rng);
        }
        const model::Culture& c = tables_->culture();
        const auto rank = defensive_.ranking();
        std::int64_t inline_stack[kInlineStack];
        std::vector<std::int64_t> heap;
        std::span<std::int64_t> stack(inline_stack);
        if (stack_size_ > kInlineStack) {
            heap.resize(stack_size_);
            stack = heap;
        }
        NodeId best = affordable.front();
        std::int64_t best_score = -1;
        for (NodeId n : affordable) {
            const model::Node& node = c.nodes[n];
            std::int64_t score = 0;
            if (node.form == model::Form::Fact) {
                score = kReferences + 1;
            } else if (!c.arguments[node.argument].motion) {
                const model::ChunkId fact = c.arguments[node.argument].fact;
                const std::size_t features = c.features.size();
                for (std::size_t r = 0; r < kReferences; ++r) {
                    std::span<const model::Value> other(&references_[r * features], features);
                    score += vm::holds(c, fact, context.self, other, stack) ? 1 : 0;
                }
            }
            if (score > best_score || (score == best_score && rank[n] < rank[best])) {
                best = n;
                best_score = score;
            }
        }
        return best;
    }

  private:
    const DialogueTables* tables_;
    RankingStrategy defensive_;
    std::vector<model::Value> references_; // kReferences descriptions, row by row
    std::uint32_t stack_size_ = 1;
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
        {"prudent",
         "the fewest ways for either player to end up conceding within two plies, else "
         "defensive",
         [](const DialogueTables& t) { return std::make_unique<PrudentStrategy>(t); }},
        {"assured",
         "facts first, then the hypotheses the mover would most likely back up with a fact, "
         "else defensive",
         [](const DialogueTables& t) { return std::make_unique<AssuredStrategy>(t); }},
    };
}

} // namespace culture::dialogue
