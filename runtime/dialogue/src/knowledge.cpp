#include "culture/dialogue/knowledge.h"

#include <algorithm>

namespace culture::dialogue {

std::size_t Knowledge::known_count() const {
    return static_cast<std::size_t>(std::count(known_.begin(), known_.end(), std::uint8_t{1}));
}

} // namespace culture::dialogue
