#pragma once
// Splits a command line into words: blanks separate words, "double quotes" keep blanks inside a
// word, `#` outside quotes starts a comment.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::repl {

struct Tokens {
    std::vector<std::string> words;
    std::optional<std::string> error; // e.g. an unterminated quote
};

Tokens tokenize(std::string_view line);

} // namespace culture::repl
