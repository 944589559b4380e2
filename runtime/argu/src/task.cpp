#include "culture/argu/task.h"

#include <array>

namespace culture::argu {

namespace {

constexpr std::array<std::pair<std::string_view, Mode>, 4> kModes{{
    {"DC", Mode::Credulous},
    {"DS", Mode::Sceptical},
    {"SE", Mode::SomeExtension},
    {"EE", Mode::EveryExtension},
}};
constexpr std::array<std::pair<std::string_view, Semantics>, 4> kSemantics{{
    {"CO", Semantics::Complete},
    {"PR", Semantics::Preferred},
    {"ST", Semantics::Stable},
    {"GR", Semantics::Grounded},
}};

} // namespace

std::optional<Task> parse_task(std::string_view name) {
    if (name.size() != 5 || name[2] != '-') {
        return std::nullopt;
    }
    std::optional<Mode> mode;
    std::optional<Semantics> semantics;
    for (auto [text, m] : kModes) {
        if (name.substr(0, 2) == text) {
            mode = m;
        }
    }
    for (auto [text, s] : kSemantics) {
        if (name.substr(3) == text) {
            semantics = s;
        }
    }
    if (!mode || !semantics) {
        return std::nullopt;
    }
    return Task{*mode, *semantics};
}

std::string task_name(Task task) {
    std::string out;
    for (auto [text, m] : kModes) {
        if (m == task.mode) {
            out = text;
        }
    }
    out += '-';
    for (auto [text, s] : kSemantics) {
        if (s == task.semantics) {
            out += text;
        }
    }
    return out;
}

std::vector<Task> supported_tasks() {
    std::vector<Task> out;
    for (auto [mtext, m] : kModes) {
        for (auto [stext, s] : kSemantics) {
            out.push_back({m, s});
        }
    }
    return out;
}

} // namespace culture::argu
