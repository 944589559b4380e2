#pragma once
// Small text helpers shared by the explanation sources (not part of the public API).

#include <string_view>

namespace culture::explain::detail {

// A sentence without its final full stop and trailing spaces: callers add their own ending.
inline std::string_view strip_full_stop(std::string_view s) {
    while (!s.empty() && (s.back() == '.' || s.back() == ' ')) {
        s.remove_suffix(1);
    }
    return s;
}

} // namespace culture::explain::detail
