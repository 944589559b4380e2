#pragma once
// A glance at a message's JSON without parsing it: enough to see that a didChange is replaced
// by the one after it, so that a burst of full-text edits costs one JSON parse (a 1 MB text
// takes nlohmann::json about 20 ms; twenty of them were most of a hover's wait).

#include <optional>
#include <string>
#include <string_view>

namespace culture::lsp {

// What the skim saw of a textDocument/didChange notification.
struct ChangeSkim {
    std::string uri;       // as written in the JSON (escapes not decoded)
    bool full_text = true; // every content change is a whole text (none has a range)
};

// The didChange a message body is, or nullopt for anything else, and for anything the skim is
// not sure of (malformed JSON, nesting past a small depth, an id, a URI with escapes).
std::optional<ChangeSkim> skim_change(std::string_view body);

// Whether `later` makes `earlier` irrelevant: both are didChange of the same document and every
// change of `later` is a whole text. Conservative: false when unsure.
bool supersedes(std::string_view later, std::string_view earlier);

} // namespace culture::lsp
