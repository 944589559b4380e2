// libFuzzer target for REPL scripts: each line of the input is a command of one session over
// examples/seat.culture (what `culture repl --script` and the terminal run). A bad command
// prints an error and leaves the session usable; nothing crashes or hangs. `load` is left out:
// it reads the fuzzing machine's files (the agents reader has its own target, fuzz_agents).

#include "culture/repl/session.h"
#include "fuzz_support.h"

#include <cstdint>
#include <sstream>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const culture::model::Culture& culture = culture::fuzz::example_culture("seat.culture");
    culture::repl::Session session(culture);
    std::string_view script(reinterpret_cast<const char*>(data), size);
    std::ostringstream out;
    for (int lines = 0; !script.empty() && lines < 64; ++lines) {
        const std::size_t end = std::min(script.find('\n'), script.size());
        std::string_view line = script.substr(0, end);
        script.remove_prefix(std::min(end + 1, script.size()));
        const std::size_t first = line.find_first_not_of(" \t");
        if (first != std::string_view::npos && line.substr(first).starts_with("load")) {
            continue;
        }
        if (!session.execute(line, out)) {
            break; // quit
        }
        out.str({});
    }
    (void)session.prompt();
    return 0;
}
