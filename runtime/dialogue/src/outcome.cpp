#include "culture/dialogue/outcome.h"

namespace culture::dialogue {

std::string_view end_kind_name(EndKind e) {
    return e == EndKind::Convinced ? "convinced" : "conceded";
}

} // namespace culture::dialogue
