// The fast dialogue loop: legality is a handful of ANDs per word of the dense rows (small
// cultures) or a walk over the last move's attackers (large sparse ones), ranking strategies
// are applied inline, nothing is allocated per dialogue.

#include "culture/dialogue/fast.h"

#include <algorithm>
#include <fmt/format.h>
#include <limits>
#include <stdexcept>

namespace culture::dialogue {

namespace {

constexpr std::int64_t kNoChange = std::numeric_limits<std::int64_t>::max();

NodeId opening_or_throw(const DialogueTables& tables, std::optional<model::ArgumentId> motion) {
    auto opening = tables.opening(motion);
    if (!opening) {
        throw std::invalid_argument(motion ? fmt::format("argument {} is not a motion", *motion)
                                           : std::string("the culture declares no motion"));
    }
    return *opening;
}

} // namespace

FastDialogue::FastDialogue(const DialogueTables& tables, std::optional<model::ArgumentId> motion)
    : tables_(&tables), opening_(opening_or_throw(tables, motion)), words_(tables.words()),
      available_(words_), uttered_(words_), attacked_(words_), legal_words_(words_),
      affordable_words_(words_), affordable_(tables.nodes()),
      path_(std::size_t{tables.nodes()} + 1) {
    for (auto& d : disclosed_) {
        d.assign(tables.feature_words(), 0);
    }
}

FastResult FastDialogue::play(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                              const Strategy& pro, const Strategy& opp, std::uint64_t seed,
                              Descriptions descriptions) {
    return run(verdicts, budgets, pro, opp, seed, descriptions, nullptr);
}

std::uint32_t FastDialogue::sweep(std::span<const Word> verdicts, const Strategy& pro,
                                  const Strategy& opp, std::uint64_t seed,
                                  std::span<FastResult> results, Descriptions descriptions) {
    const bool shareable = pro.budget_blind() && opp.budget_blind();
    const auto size = static_cast<std::int64_t>(results.size());
    std::uint32_t played = 0;
    std::int64_t g = 0;
    while (g < size) {
        auto budget = static_cast<std::int32_t>(g);
        std::int64_t next = kNoChange;
        FastResult r = run(verdicts, {budget, budget}, pro, opp, seed, descriptions,
                           shareable ? &next : nullptr);
        ++played;
        std::int64_t end = shareable ? std::min(next, size) : g + 1;
        for (; g < end; ++g) {
            results[static_cast<std::size_t>(g)] = r;
        }
    }
    return played;
}

FastResult FastDialogue::run(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                             const Strategy& pro, const Strategy& opp, std::uint64_t seed,
                             const Descriptions& descriptions, std::int64_t* next_budget) {
    const DialogueTables& t = *tables_;
    const bool per_feature = t.accounting() == model::Accounting::PerFeature;
    const bool dense = t.dense();
    const Strategy* strategies[2] = {&pro, &opp};
    const RankedAttackers* ranked[2] = {pro.ranked_attackers(), opp.ranked_attackers()};
    // Strategies that are neither ranked nor uniform see the full MoveContext: keep its sets.
    const bool full_context =
        (ranked[0] == nullptr && !pro.uniform()) || (ranked[1] == nullptr && !opp.uniform());
    const Word* self_attacking = t.self_attacking();
    for (std::uint32_t w = 0; w < words_; ++w) {
        available_[w] = verdicts[w] & ~self_attacking[w];
    }
    if (full_context) {
        std::fill(uttered_.begin(), uttered_.end(), Word{0});
        std::fill(attacked_.begin(), attacked_.end(), Word{0});
    }
    if (per_feature) {
        for (auto& d : disclosed_) {
            std::fill(d.begin(), d.end(), Word{0});
        }
    }
    std::array<std::int32_t, 2> spent{};
    FastResult result;
    path_length_ = 0;
    std::int64_t change = kNoChange;
    // Where the steps lower `change`, or nullptr when no sweep asked for it.
    std::int64_t* const change_at = next_budget != nullptr ? &change : nullptr;

    auto utter = [&](int who, NodeId n, std::int32_t cost) {
        spent[static_cast<std::size_t>(who)] += cost;
        if (dense) {
            const Word* hits = t.targets_of(n);
            for (std::uint32_t w = 0; w < words_; ++w) {
                available_[w] &= ~hits[w];
            }
            if (full_context) {
                for (std::uint32_t w = 0; w < words_; ++w) {
                    attacked_[w] |= hits[w];
                }
            }
        } else {
            for (NodeId hit : t.targets(n)) {
                base::clear_bit(available_.data(), hit);
                if (full_context) {
                    base::set_bit(attacked_.data(), hit);
                }
            }
        }
        base::clear_bit(available_.data(), n);
        if (full_context) {
            base::set_bit(uttered_.data(), n);
        }
        if (per_feature) {
            Word* mine = disclosed_[static_cast<std::size_t>(who)].data();
            for (model::FeatureId f : t.discloses(n)) {
                base::set_bit(mine, f);
            }
        }
        path_[path_length_++] = n;
    };

    // The forced opening.
    const std::int32_t opening_cost = cost_for(0, opening_);
    if (std::int64_t{opening_cost} > budgets[0]) {
        if (next_budget != nullptr) {
            *next_budget = opening_cost;
        }
        result.winner = Role::Opp;
        result.end = EndKind::Conceded;
        return result;
    }
    utter(0, opening_, opening_cost);
    NodeId last = opening_;
    int mover = 1;
    // Seeded lazily: only strategies without a ranking draw from it.
    std::optional<base::Rng> rng;

    for (;;) {
        const auto m = static_cast<std::size_t>(mover);
        const std::int64_t room = std::int64_t{budgets[m]} - spent[m];
        NodeId chosen = 0;
        std::int32_t chosen_cost = 0;
        bool found = false;
        bool any_legal = false;
        if (ranked[m] != nullptr) {
            // Attackers of the last move in preference order: the first legal affordable one
            // is the choice. (The expansion only makes attacks between opposite roles, so the
            // role test never fails on an expanded culture; it guards hand-made ones.)
            const Word* own = t.role_nodes(mover == 0 ? Role::Pro : Role::Opp);
            for (NodeId n : ranked[m]->of(last)) {
                if (!base::test_bit(available_.data(), n) || !base::test_bit(own, n)) {
                    continue;
                }
                any_legal = true;
                std::int32_t c = cost_for(mover, n);
                if (c <= room) {
                    chosen = n;
                    chosen_cost = c;
                    found = true;
                    break;
                }
                if (change_at != nullptr) {
                    // A better-ranked move that becomes affordable changes this step's choice.
                    change = std::min(change, std::int64_t{spent[m]} + c);
                }
            }
        } else {
            // The legal attackers of the last move, and among them the affordable ones: as bits
            // in affordable_words_ (dense) or listed ascending in affordable_ (sparse).
            const StepMoves moves = dense ? dense_moves(last, mover, room, spent[m], change_at)
                                          : sparse_moves(last, mover, room, spent[m], change_at);
            any_legal = moves.any_legal;
            if (moves.affordable > 0) {
                if (!rng) {
                    rng.emplace(seed);
                }
                if (strategies[m]->uniform()) {
                    auto k = static_cast<std::uint32_t>(rng->below(moves.affordable));
                    chosen = dense ? kth_affordable_bit(k) : affordable_[k];
                } else {
                    if (dense) {
                        std::uint32_t listed = 0;
                        base::for_each_bit(affordable_words_.data(), words_,
                                           [&](std::uint32_t n) { affordable_[listed++] = n; });
                    }
                    MoveContext ctx;
                    ctx.tables = &t;
                    ctx.mover = mover == 0 ? Role::Pro : Role::Opp;
                    ctx.last = last;
                    ctx.uttered = uttered_.data();
                    ctx.attacked = attacked_.data();
                    ctx.disclosed = {disclosed_[0].data(), disclosed_[1].data()};
                    ctx.spent = spent;
                    ctx.budget = budgets;
                    ctx.self = descriptions[m];
                    chosen =
                        strategies[m]->choose(ctx, {affordable_.data(), moves.affordable}, *rng);
                }
                chosen_cost = cost_for(mover, chosen);
                found = true;
            }
        }
        if (!found) {
            result.end = any_legal ? EndKind::Conceded : EndKind::Convinced;
            break;
        }
        utter(mover, chosen, chosen_cost);
        last = chosen;
        mover = 1 - mover;
    }
    result.winner = mover == 0 ? Role::Opp : Role::Pro;
    result.moves = path_length_;
    result.spent = spent;
    if (next_budget != nullptr) {
        *next_budget = change;
    }
    return result;
}

std::int32_t FastDialogue::cost_for(int who, NodeId n) const {
    return tables_->accounting() == model::Accounting::PerFeature
               ? tables_->fresh_feature_cost(n, disclosed_[static_cast<std::size_t>(who)].data())
               : tables_->node_cost(n);
}

// Dense rows: legality is a few ANDs per word, and under per-argument accounting so is
// affordability (the mask of nodes costing at most `room`).
FastDialogue::StepMoves FastDialogue::dense_moves(NodeId last, int mover, std::int64_t room,
                                                  std::int32_t spent, std::int64_t* change) {
    const DialogueTables& t = *tables_;
    const Word* attackers = t.attackers_of(last);
    const Word* own = t.role_nodes(mover == 0 ? Role::Pro : Role::Opp);
    StepMoves out;
    if (t.accounting() == model::Accounting::PerArgument) {
        const std::size_t levels = t.levels_within(room);
        const Word* cheap = levels > 0 ? t.cheaper_or_equal(levels - 1) : nullptr;
        Word legal_any = 0;
        for (std::uint32_t w = 0; w < words_; ++w) {
            Word legal = attackers[w] & own[w] & available_[w];
            Word affordable = cheap != nullptr ? legal & cheap[w] : Word{0};
            legal_words_[w] = legal;
            affordable_words_[w] = affordable;
            legal_any |= legal;
            out.affordable += static_cast<std::uint32_t>(std::popcount(affordable));
        }
        out.any_legal = legal_any != 0;
        if (change != nullptr && out.any_legal) {
            // The cheapest unaffordable legal move: any change of the affordable set may change
            // the choice.
            const auto costs = t.cost_levels();
            for (std::size_t level = levels; level < costs.size(); ++level) {
                const Word* mask = t.cheaper_or_equal(level);
                Word grows = 0;
                for (std::uint32_t w = 0; w < words_; ++w) {
                    grows |= legal_words_[w] & mask[w] & ~affordable_words_[w];
                }
                if (grows != 0) {
                    *change = std::min(*change, std::int64_t{spent} + costs[level]);
                    break;
                }
            }
        }
        return out;
    }
    for (std::uint32_t w = 0; w < words_; ++w) {
        Word legal = attackers[w] & own[w] & available_[w];
        Word affordable = 0;
        out.any_legal = out.any_legal || legal != 0;
        while (legal != 0) {
            auto bit = static_cast<std::uint32_t>(std::countr_zero(legal));
            legal &= legal - 1;
            std::int32_t cost = cost_for(mover, w * 64 + bit);
            if (cost <= room) {
                affordable |= Word{1} << bit;
                ++out.affordable;
            } else if (change != nullptr) {
                // Any change of the affordable set may change the choice.
                *change = std::min(*change, std::int64_t{spent} + cost);
            }
        }
        affordable_words_[w] = affordable;
    }
    return out;
}

// Adjacency lists: a walk over the last move's attackers, which come ascending, so the
// affordable ones are listed in the order the dense bits would give.
FastDialogue::StepMoves FastDialogue::sparse_moves(NodeId last, int mover, std::int64_t room,
                                                   std::int32_t spent, std::int64_t* change) {
    const DialogueTables& t = *tables_;
    const Word* own = t.role_nodes(mover == 0 ? Role::Pro : Role::Opp);
    StepMoves out;
    for (NodeId n : t.attackers(last)) {
        if (!base::test_bit(available_.data(), n) || !base::test_bit(own, n)) {
            continue;
        }
        out.any_legal = true;
        const std::int32_t cost = cost_for(mover, n);
        if (cost <= room) {
            affordable_[out.affordable++] = n;
        } else if (change != nullptr) {
            // The cheapest unaffordable legal move: any change of the affordable set may change
            // the choice.
            *change = std::min(*change, std::int64_t{spent} + cost);
        }
    }
    return out;
}

// The k-th set bit of affordable_words_ (dense), without listing them.
NodeId FastDialogue::kth_affordable_bit(std::uint32_t k) const {
    for (std::uint32_t w = 0;; ++w) {
        Word bits = affordable_words_[w];
        auto here = static_cast<std::uint32_t>(std::popcount(bits));
        if (k < here) {
            for (; k > 0; --k) {
                bits &= bits - 1;
            }
            return w * 64 + static_cast<std::uint32_t>(std::countr_zero(bits));
        }
        k -= here;
    }
}

} // namespace culture::dialogue
