#include "culture/repl/run.h"

#include "culture/base/text.h"
#include "culture/repl/line_editor.h"

#include <csignal>
#include <iostream>
#include <string>
#include <unistd.h>

namespace culture::repl {

namespace {

volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int) {
    interrupted = 1;
}

void print_banner(std::ostream& out) {
    out << "culture repl: type `help` for the commands, Tab to complete, `quit` to leave.\n";
}

} // namespace

int run_interactive(Session& session, const RunOptions& options) {
    if (options.banner) {
        print_banner(std::cout);
    }
    // Ctrl-C must not throw away the session and its agents: it abandons the line being typed
    // (libedit then returns no line, which the flag tells apart from Ctrl-D).
    const auto previous = std::signal(SIGINT, on_interrupt);
    LineEditor editor([&session](std::string_view line,
                                 std::string_view word) { return session.complete(line, word); },
                      default_history_file());
    while (true) {
        std::optional<std::string> line = editor.read(session.prompt());
        if (!line) {
            std::cout << "\n";
            if (interrupted != 0) {
                interrupted = 0;
                continue;
            }
            break;
        }
        if (!session.execute(*line, std::cout)) {
            break;
        }
        std::cout.flush();
    }
    std::signal(SIGINT, previous);
    return 0;
}

int run_script(Session& session, std::istream& in, std::ostream& out, const RunOptions& options) {
    std::string line;
    while (std::getline(in, line)) {
        if (options.echo) {
            out << "> " << base::printable(line) << "\n"; // the script is user text too
        }
        if (!session.execute(line, out)) {
            break;
        }
    }
    out.flush();
    return session.error_count() == 0 ? 0 : 1;
}

int run(Session& session, const RunOptions& options) {
    if (isatty(STDIN_FILENO) != 0 && isatty(STDOUT_FILENO) != 0) {
        return run_interactive(session, options);
    }
    return run_script(session, std::cin, std::cout, options);
}

} // namespace culture::repl
