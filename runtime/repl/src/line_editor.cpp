#include "culture/repl/line_editor.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
// libedit's readline emulation; it needs <cstdio> first for FILE.
#include <editline/readline.h>

namespace culture::repl {

namespace {

// libedit calls plain C function pointers, so the active editor's completer lives here.
const Completer* active_completer = nullptr;
std::vector<std::string> pending_matches;

char* next_match(const char* /*text*/, int state) {
    static std::size_t index = 0;
    if (state == 0) {
        index = 0;
    }
    if (index >= pending_matches.size()) {
        return nullptr;
    }
    // libedit frees each match with free().
    return strdup(pending_matches[index++].c_str());
}

char** attempt_completion(const char* text, int start, int end) {
    rl_attempted_completion_over = 1; // never fall back to file names
    if (active_completer == nullptr || rl_line_buffer == nullptr) {
        return nullptr;
    }
    (void)start;
    const std::size_t length = std::strlen(rl_line_buffer);
    const std::size_t cursor = end < 0 ? 0 : static_cast<std::size_t>(end);
    const std::string_view line(rl_line_buffer, cursor < length ? cursor : length);
    // An exception must not unwind through libedit's C frames: no completions instead.
    try {
        pending_matches = (*active_completer)(line, text);
    } catch (...) {
        pending_matches.clear();
    }
    if (pending_matches.empty()) {
        return nullptr;
    }
    return rl_completion_matches(text, next_match);
}

} // namespace

std::string default_history_file() {
    if (const char* path = std::getenv("CULTURE_HISTORY")) {
        return path;
    }
    if (const char* home = std::getenv("HOME")) {
        return std::string(home) + "/.culture_history";
    }
    return {};
}

LineEditor::LineEditor(Completer completer, std::string history_file)
    : completer_(std::move(completer)), history_file_(std::move(history_file)) {
    active_completer = &completer_;
    rl_readline_name = "culture";
    rl_attempted_completion_function = attempt_completion;
    using_history();
    stifle_history(1000);
    if (!history_file_.empty()) {
        read_history(history_file_.c_str());
    }
}

LineEditor::~LineEditor() {
    if (!history_file_.empty()) {
        write_history(history_file_.c_str());
    }
    rl_attempted_completion_function = nullptr;
    active_completer = nullptr;
}

std::optional<std::string> LineEditor::read(const std::string& prompt) {
    char* raw = readline(prompt.c_str());
    if (raw == nullptr) {
        return std::nullopt;
    }
    std::string line(raw);
    std::free(raw);
    if (line.find_first_not_of(" \t") != std::string::npos) {
        add_history(line.c_str());
    }
    return line;
}

} // namespace culture::repl
