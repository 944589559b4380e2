#include "culture/dialogue/player.h"

namespace culture::dialogue {

Player make_player(const model::Agent& agent, std::int32_t budget, const Strategy* strategy) {
    return Player{agent.name, agent.values, budget, strategy};
}

} // namespace culture::dialogue
