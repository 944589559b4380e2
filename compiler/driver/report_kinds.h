#pragma once
// What `culture report` adds to the reports of the study kinds (culture/sim/report_kinds.h, the
// dispatch it shares with the Python module): the culture a culture study's report replays to
// measure what cutting a cost does, compiled again from the file the store names.

#include "culture/model/culture.h"
#include "culture/results/store.h"
#include "culture/study/study.h"

#include <optional>

namespace culture::driver {

// The culture a `culture` study's report replays: the file the store names, compiled into
// `compiled`, if it still is the culture studied (same content hash); else why there is none.
study::StudyCulture replayable_culture(const results::Store& store,
                                       std::optional<model::Culture>& compiled);

} // namespace culture::driver
