#include "report_kinds.h"

#include "commands.h"
#include "culture/model/serialize.h"

#include <filesystem>
#include <fmt/format.h>
#include <system_error>

namespace culture::driver {

study::StudyCulture replayable_culture(const results::Store& store,
                                       std::optional<model::Culture>& compiled) {
    const std::string file = store.fact("culture").value_or("");
    const std::string hash = store.require("culture_hash").value;
    study::StudyCulture source;
    std::error_code error;
    if (file.empty() || !std::filesystem::is_regular_file(file, error)) {
        source.missing = fmt::format("the culture file `{}` the study read is not found from "
                                     "here (run the report where the study ran)",
                                     file);
    } else if (compiled = load_culture(file, Context{}, nullptr, false); !compiled) {
        source.missing = fmt::format("`{}` does not compile now", file);
    } else if (fmt::format("{:016x}", model::content_hash(*compiled)) != hash) {
        // The hash is of the compiled culture: an unchanged file compiled by a newer `culture`
        // can differ too (a sentence the compiler now writes otherwise).
        source.missing =
            fmt::format("`{}` has changed since the study, or compiles differently "
                        "with this version of culture (its content hash is not the store's {})",
                        file, hash);
    } else {
        source.culture = &*compiled;
    }
    return source;
}

} // namespace culture::driver
