#pragma once
// The REPL engine: one session exploring one compiled culture. It reads command lines and writes
// their answers to a stream, so that the terminal front end (run.h), scripted sessions and unit
// tests drive exactly the same code. A bad command prints an error and leaves the session as it
// was; only `quit` (or the end of input) ends it. `help` lists the commands.

#include "culture/model/culture.h"

#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace culture::repl {

struct SessionState; // everything a command reads or changes (src/session_state.h)

class Session {
  public:
    explicit Session(model::Culture culture);
    ~Session();
    Session(Session&&) noexcept;
    Session& operator=(Session&&) noexcept;

    // Runs one command line, writing its answer to `out`. Returns false once the session is over
    // (`quit`). Blank lines and `# comments` do nothing.
    bool execute(std::string_view line, std::ostream& out);

    // Completions of `word`, the last (partial) word of `line_to_cursor`: command names first,
    // then the names that fit the command's argument at that position.
    std::vector<std::string> complete(std::string_view line_to_cursor, std::string_view word) const;

    // How many commands failed so far (a scripted session exits 1 when any did).
    std::size_t error_count() const;

    // The prompt, e.g. "seat> " or "seat[cadence vs belle, cadence to move]> ".
    std::string prompt() const;

  private:
    std::unique_ptr<SessionState> state_;
};

} // namespace culture::repl
