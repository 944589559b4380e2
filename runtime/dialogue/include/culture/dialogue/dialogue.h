#pragma once
// The privacy-aware dialogue game (the paper's Definitions "Dialogue" and "Privacy-Aware
// Dialogue"), driven move by move. This is the knowledge-based path the interactive tools use:
// each verifier runs on the VM against the mover's knowledge (its own description plus what the
// adversary disclosed), undisclosed features being unknown.
//
// Rules (runtime/SEMANTICS.md, section 2): the proponent opens with motion.H.pro. A move n is legal
// for the mover iff n is the mover's own node, attacks the adversary's last move, was never
// uttered, is not attacked by any uttered node (either player's), does not attack itself, and its
// verifier holds from the mover's knowledge. It is affordable iff spent + cost(n) <= budget. The
// player to move with no affordable legal move loses: "conceded" if it had legal moves, else
// "convinced". Uttering n discloses the speaker's features Culture::node_discloses(n) to the
// adversary.
//
//     DialogueTables tables(culture);
//     auto defensive = make_strategy("defensive", tables);
//     Dialogue d(tables, make_player(culture.agents[0], 20, defensive.get()),
//                        make_player(culture.agents[1], 20, defensive.get()));
//     while (!d.ended()) { auto options = d.affordable_moves(); d.play(options[0]); }
//     Outcome o = d.outcome();

#include "culture/base/rng.h"
#include "culture/dialogue/knowledge.h"
#include "culture/dialogue/move.h"
#include "culture/dialogue/outcome.h"
#include "culture/dialogue/player.h"
#include "culture/dialogue/strategy.h"
#include "culture/dialogue/tables.h"
#include "culture/vm/machine.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace culture::dialogue {

struct DialogueConfig {
    std::optional<model::ArgumentId> motion; // default: the culture's first motion
    std::uint64_t seed = 0;                  // seeds the random strategy
    bool objective = true;                   // compute Outcome::objective (omega) at the end
};

class Dialogue {
  public:
    // The tables (and the culture they refer to) must outlive the dialogue. Throws
    // std::invalid_argument if the culture has no such motion or a description has the wrong
    // number of values.
    Dialogue(const DialogueTables& tables, Player pro, Player opp, DialogueConfig config = {});

    const model::Culture& culture() const { return tables_->culture(); }
    const DialogueTables& tables() const { return *tables_; }

    Role to_move() const { return mover_; }
    bool ended() const { return end_.has_value(); }
    std::optional<EndKind> end_kind() const { return end_; }
    std::optional<Role> winner() const;
    // The adversary's last move (what the mover must attack).
    NodeId last_move() const { return moves_.empty() ? opening_ : moves_.back().node; }

    // The mover's legal moves now (ascending ids), whether affordable or not. Empty once ended.
    std::vector<NodeId> legal_moves() const;
    // The legal moves the mover can afford now (ascending ids).
    std::vector<NodeId> affordable_moves() const;
    // What uttering n now would cost the mover.
    std::int32_t cost_of(NodeId n) const;
    // Why the mover may not play n now, in one sentence; nullopt if it may.
    std::optional<std::string> why_not(NodeId n) const;

    // Plays n for the mover. Returns an error (and changes nothing) if the move is refused.
    std::optional<std::string> play(NodeId n);
    // Lets the mover's strategy choose and plays it; returns the node, or nullopt if the
    // dialogue has ended or the mover has no strategy.
    std::optional<NodeId> step();
    // Steps until the end (every player must have a strategy).
    void run();

    const std::vector<MoveRecord>& moves() const { return moves_; }
    const Player& player(Role r) const { return players_[idx(r)]; }
    std::int32_t spent(Role r) const { return spent_[idx(r)]; }
    std::int32_t budget(Role r) const { return players_[idx(r)].budget; }
    std::int64_t remaining(Role r) const { return std::int64_t{budget(r)} - spent(r); }
    // What `who` knows of its adversary.
    const Knowledge& knowledge(Role who) const { return knowledge_[idx(who)]; }
    // The context a strategy of the mover sees.
    MoveContext context() const;

    // The result so far; complete once ended(). omega is filled when the config asks for it.
    Outcome outcome() const;

  private:
    static std::size_t idx(Role r) { return static_cast<std::size_t>(role_index(r)); }
    bool verifies_for_mover(NodeId n) const;
    void utter(NodeId n);
    void settle(); // ends the dialogue if the mover has no affordable legal move

    const DialogueTables* tables_;
    std::array<Player, 2> players_;
    DialogueConfig config_;
    NodeId opening_ = 0;
    Role mover_ = Role::Pro;
    std::optional<EndKind> end_;
    std::vector<MoveRecord> moves_;
    std::vector<Word> uttered_, attacked_;
    std::array<std::vector<Word>, 2> disclosed_;
    std::array<std::int32_t, 2> spent_{};
    std::array<Knowledge, 2> knowledge_;
    mutable std::vector<vm::Slot> stack_;
    base::Rng rng_;
};

// One call: plays a whole dialogue between two strategy-driven players.
Outcome play(const model::Culture& culture, const Player& pro, const Player& opp,
             const DialogueConfig& config = {});

} // namespace culture::dialogue
