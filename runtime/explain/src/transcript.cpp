#include "culture/explain/transcript.h"

namespace culture::explain {

std::int32_t Transcript::spent(model::Role r) const {
    std::int32_t total = 0;
    for (const Move& m : moves) {
        if (m.player == r) {
            total += m.cost;
        }
    }
    return total;
}

std::string_view end_name(End end) {
    switch (end) {
    case End::Ongoing:
        return "ongoing";
    case End::Convinced:
        return "convinced";
    case End::Conceded:
        return "conceded";
    }
    return "?";
}

} // namespace culture::explain
