#pragma once
// Strategies choose one move among the affordable legal moves (the paper's section 5.3).
//
// A strategy is built once per culture (its factory receives the DialogueTables, so rankings
// over the whole expanded framework are computed once) and is then shared by every dialogue on
// that culture, from any number of threads: choose() is const and must not mutate shared
// state. Built in:
//   random     uniform over the affordable moves, from the dialogue's seeded generator;
//   min_cost   lowest cost;
//   offensive  most attacks made in the whole expanded framework;
//   defensive  fewest attackers in the whole expanded framework;
//   cornering  (ours) prefers a move the adversary cannot answer at all, then one it cannot
//              answer within its remaining budget, then falls back to defensive;
//   prudent    (ours) the fewest "traps" within two plies: ways for either player to be left
//              with answers it cannot afford (a concession, the subjectively unfair end), then
//              defensive;
//   assured    (ours) prefers facts, then the hypotheses whose fact the mover would most likely
//              verify against an unknown adversary (judged from its own description against
//              fixed reference adversaries drawn uniformly over the feature domains), then
//              defensive.
// Ties always go to the lowest canonical node id.
//
// To add a strategy: derive from Strategy and call register_strategy() with a factory (or add
// it to builtin_strategies.cpp). A strategy sees only what the mover knows: the public state of
// the dialogue (uttered moves, costs spent, features disclosed, budgets), never the adversary's
// undisclosed description.

#include "culture/base/rng.h"
#include "culture/dialogue/tables.h"

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace culture::dialogue {

// The state of the dialogue as the mover sees it when choosing.
struct MoveContext {
    const DialogueTables* tables = nullptr;
    Role mover = Role::Pro;
    NodeId last = 0;                        // the adversary's last move
    const Word* uttered = nullptr;          // node bitset: uttered so far, either player
    const Word* attacked = nullptr;         // node bitset: attacked by an uttered node
    std::array<const Word*, 2> disclosed{}; // feature bitsets: disclosed so far, by role_index
    std::array<std::int32_t, 2> spent{};    // by role_index
    std::array<std::int32_t, 2> budget{};   // by role_index
    // The mover's own full description (an agent always knows itself). Empty when the caller
    // of the fast path did not pass descriptions; strategies that need it then fall back.
    std::span<const model::Value> self;

    // What uttering n now would cost the player in role `who`.
    std::int32_t cost(Role who, NodeId n) const {
        return tables->cost(n, disclosed[static_cast<std::size_t>(role_index(who))]);
    }
    std::int64_t remaining(Role who) const {
        auto i = static_cast<std::size_t>(role_index(who));
        return std::int64_t{budget[i]} - spent[i];
    }
};

// Every node's attackers in ranking order, as compressed rows: the attackers of n are
// nodes[begin[n], begin[n + 1]).
struct RankedAttackers {
    std::vector<std::uint32_t> begin;
    std::vector<NodeId> nodes;
    std::span<const NodeId> of(NodeId n) const {
        return {nodes.data() + begin[n], nodes.data() + begin[n + 1]};
    }
};

class Strategy {
  public:
    virtual ~Strategy() = default;
    virtual std::string_view name() const = 0;

    // Picks one of `affordable` (non-empty, ascending node ids). Must return one of them.
    virtual NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                          base::Rng& rng) const = 0;

    // Ranking strategies return one key per node (smaller = preferred, all distinct, ties
    // already broken by id): choose() is then "the affordable move of least key", and the fast
    // path uses the keys directly. Empty for other strategies.
    virtual std::span<const std::uint32_t> ranking() const { return {}; }

    // Ranking strategies also give, for every node, its attackers sorted by key, so that the
    // fast path can stop at the first legal affordable one. nullptr for other strategies.
    virtual const RankedAttackers* ranked_attackers() const { return nullptr; }

    // True when choose() is exactly affordable[rng.below(affordable.size())] (the random
    // strategy): the fast path then draws the move without listing the affordable set.
    virtual bool uniform() const { return false; }

    // True when choose() depends on the dialogue only through the affordable set and the
    // uttered/attacked/disclosed state, not on budgets or spending: then dialogues with
    // different budgets follow the same path until affordability differs, and the budget sweep
    // (FastDialogue::sweep) may share their prefix. False by default, which is always correct
    // (the sweep then plays every budget): a strategy that reads budgets and claimed otherwise
    // would silently get wrong sweep results. Built-ins that never read budgets override it.
    virtual bool budget_blind() const { return false; }
};

// A strategy that ranks nodes by a key computed once per culture.
class RankingStrategy : public Strategy {
  public:
    // `score` gives each node's preference (smaller = better); ties go to the lower id.
    RankingStrategy(std::string name, const DialogueTables& tables,
                    const std::function<std::int64_t(NodeId)>& score);
    std::string_view name() const override { return name_; }
    NodeId choose(const MoveContext& context, std::span<const NodeId> affordable,
                  base::Rng& rng) const override;
    std::span<const std::uint32_t> ranking() const override { return rank_; }
    const RankedAttackers* ranked_attackers() const override { return &ranked_; }
    // A fixed ranking never reads budgets.
    bool budget_blind() const override { return true; }

  private:
    std::string name_;
    std::vector<std::uint32_t> rank_;
    RankedAttackers ranked_;
};

using StrategyFactory = std::function<std::unique_ptr<Strategy>(const DialogueTables&)>;

// Builds the named strategy for a culture; nullptr if no strategy has that name. A strategy may
// refer to the tables it was built from: keep them alive as long as the strategy. It may be used
// with any other DialogueTables of the same culture.
std::unique_ptr<Strategy> make_strategy(std::string_view name, const DialogueTables& tables);
// Every registered name, built-ins first ("random", "min_cost", "offensive", "defensive",
// "cornering", "prudent", "assured"), then user registrations in order.
std::vector<std::string> strategy_names();
// "unknown strategy 'mincost' (strategies: random, min_cost, ...); did you mean `min_cost`?":
// the one wording of a name that make_strategy refused, for every command that takes one.
std::string unknown_strategy_message(std::string_view name);
// One-line description of a registered strategy ("" if unknown).
std::string strategy_description(std::string_view name);
// Adds a strategy; returns false (and changes nothing) if the name is taken.
bool register_strategy(std::string name, std::string description, StrategyFactory factory);

} // namespace culture::dialogue
