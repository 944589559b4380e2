#pragma once
// Options read strictly, for the study and simulator commands: an integer is refused unless the
// whole value is a decimal integer in the option's range (never saturated: `--seed -1`,
// `--seed 18446744073709551616` and `--trials 9223372036854775808` are errors, not the largest
// value), and a list refuses empty items (`--strategies defensive,`). A refusal is a CLI11
// validation error, so it exits 2 like every usage error (culture/base/error.h).

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <string>
#include <vector>

namespace culture::driver {

// Parses `text` as an integer of type T in [low, high], or throws CLI::ValidationError naming
// `option` and the range.
template <class T>
T parse_integer(const std::string& option, const std::string& text, T low, T high) {
    T value{};
    const char* end = text.data() + text.size();
    auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec == std::errc::result_out_of_range ||
        (ec == std::errc{} && ptr == end && (value < low || value > high))) {
        throw CLI::ValidationError(option,
                                   fmt::format("{}: out of range (give {}..{})", text, low, high));
    }
    if (ec != std::errc{} || ptr != end || text.empty()) {
        // `--seed -1` is an integer, only not one an unsigned option takes.
        const bool negative = text.size() > 1 && text[0] == '-' &&
                              text.find_first_not_of("0123456789", 1) == std::string::npos;
        throw CLI::ValidationError(
            option, negative ? fmt::format("{}: out of range (give {}..{})", text, low, high)
                             : fmt::format("{}: not an integer", text));
    }
    return value;
}

// `--name N` into `target`, N in [low, high]. `given` (optional) records that it was given.
template <class T>
CLI::Option* add_integer(CLI::App* cmd, const std::string& name, T& target, const std::string& help,
                         T low = std::numeric_limits<T>::min(),
                         T high = std::numeric_limits<T>::max()) {
    return cmd->add_option_function<std::string>(
        name,
        [&target, name, low, high](const std::string& text) {
            target = parse_integer<T>(name, text, low, high);
        },
        help);
}

// `--name a,b,c` into `target`: every item non-empty.
inline CLI::Option* add_list(CLI::App* cmd, const std::string& name,
                             std::vector<std::string>& target, const std::string& help) {
    return cmd->add_option_function<std::string>(
        name,
        [&target, name](const std::string& text) {
            target.clear();
            std::size_t start = 0;
            for (;;) {
                const std::size_t comma = text.find(',', start);
                const std::string item = text.substr(start, comma - start);
                if (item.empty()) {
                    throw CLI::ValidationError(
                        name, fmt::format("'{}' has an empty item (a stray comma?)", text));
                }
                target.push_back(item);
                if (comma == std::string::npos) {
                    return;
                }
                start = comma + 1;
            }
        },
        help);
}

} // namespace culture::driver
