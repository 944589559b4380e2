#pragma once
// The REPL's front end: reads lines from a terminal (line editing, history, completion) or, when
// standard input is not a terminal, plainly line by line with no prompt, so that
// `culture repl FILE < script` gives a clean transcript.

#include "culture/repl/session.h"

#include <istream>
#include <ostream>

namespace culture::repl {

struct RunOptions {
    // Echo each command after a "> " marker before its answer (for golden transcripts).
    bool echo = false;
    // Print the banner with the culture's name and a hint to type `help`.
    bool banner = true;
};

// Runs until `quit` or end of input. Returns 0, or 1 in non-interactive mode when a command
// failed.
int run_interactive(Session& session, const RunOptions& options);
int run_script(Session& session, std::istream& in, std::ostream& out, const RunOptions& options);
// Picks run_interactive when stdin and stdout are terminals, else run_script on std::cin.
int run(Session& session, const RunOptions& options);

} // namespace culture::repl
