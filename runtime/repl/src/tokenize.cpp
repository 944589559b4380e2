#include "tokenize.h"

namespace culture::repl {

Tokens tokenize(std::string_view line) {
    Tokens out;
    std::string word;
    bool in_word = false;
    bool quoted = false;
    for (char c : line) {
        if (quoted) {
            if (c == '"') {
                quoted = false;
            } else {
                word += c;
            }
            continue;
        }
        if (c == '#') {
            break;
        }
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            if (in_word) {
                out.words.push_back(std::move(word));
                word.clear();
                in_word = false;
            }
            continue;
        }
        in_word = true;
        if (c == '"') {
            quoted = true;
        } else {
            word += c;
        }
    }
    if (quoted) {
        out.error = "unterminated \" quote";
    } else if (in_word) {
        out.words.push_back(std::move(word));
    }
    return out;
}

} // namespace culture::repl
