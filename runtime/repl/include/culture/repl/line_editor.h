#pragma once
// Line editing, history and tab completion for the REPL under a terminal, through libedit's
// readline-compatible interface. Only one LineEditor may exist at a time (libedit keeps its
// state in globals).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::repl {

// Given the whole line up to the cursor and the word being completed (its suffix), returns the
// candidate words that start with that word.
using Completer =
    std::function<std::vector<std::string>(std::string_view line_to_cursor, std::string_view word)>;

class LineEditor {
  public:
    // `history_file` (may be empty: no persistent history) is read now and written on
    // destruction.
    LineEditor(Completer completer, std::string history_file);
    ~LineEditor();
    LineEditor(const LineEditor&) = delete;
    LineEditor& operator=(const LineEditor&) = delete;

    // One line without its newline; nullopt at end of input (Ctrl-D).
    std::optional<std::string> read(const std::string& prompt);

  private:
    Completer completer_;
    std::string history_file_;
};

// The default history file: $CULTURE_HISTORY if set, else $HOME/.culture_history, else none.
std::string default_history_file();

} // namespace culture::repl
