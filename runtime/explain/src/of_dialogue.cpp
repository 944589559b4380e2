#include "culture/explain/of_dialogue.h"

namespace culture::explain {

explain::Player explain_player(const model::Agent& agent, std::int32_t budget,
                               std::string strategy) {
    explain::Player out;
    out.agent = agent;
    if (budget != dialogue::kUnlimitedBudget) {
        out.budget = budget;
    }
    out.strategy = std::move(strategy);
    return out;
}

std::vector<model::NodeId> unaffordable_at_end(const dialogue::Dialogue& d) {
    if (d.end_kind() != dialogue::EndKind::Conceded) {
        return {};
    }
    const model::Role loser = d.to_move();
    if (d.moves().empty()) {
        // The proponent could not afford to open.
        if (auto opening = d.tables().opening()) {
            return {*opening};
        }
        return {};
    }
    dialogue::Player players[2] = {d.player(model::Role::Pro), d.player(model::Role::Opp)};
    players[dialogue::role_index(loser)].budget = dialogue::kUnlimitedBudget;
    dialogue::DialogueConfig config;
    config.objective = false;
    dialogue::Dialogue replay(d.tables(), players[0], players[1], config);
    const auto& moves = d.moves();
    // moves[0] is the opening, which the dialogue plays itself.
    for (std::size_t i = 1; i < moves.size(); ++i) {
        if (replay.play(moves[i].node)) {
            return {}; // cannot happen: budgets do not change legality
        }
    }
    return replay.legal_moves();
}

explain::Transcript transcript_of(const dialogue::Dialogue& d, explain::Player pro,
                                  explain::Player opp) {
    explain::Transcript t;
    t.pro = std::move(pro);
    t.opp = std::move(opp);
    for (const dialogue::MoveRecord& record : d.moves()) {
        explain::Move move;
        move.player = record.mover;
        move.node = record.node;
        move.cost = record.cost;
        for (const dialogue::Disclosure& disclosure : record.disclosed) {
            if (disclosure.fresh) {
                move.disclosed.push_back(disclosure.feature);
            }
        }
        t.moves.push_back(std::move(move));
    }
    if (const auto end = d.end_kind()) {
        t.end =
            *end == dialogue::EndKind::Conceded ? explain::End::Conceded : explain::End::Convinced;
        t.winner = *d.winner();
        t.unaffordable = unaffordable_at_end(d);
        t.objective = d.outcome().objective;
    }
    return t;
}

} // namespace culture::explain
