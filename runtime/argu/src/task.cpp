#include "culture/argu/task.h"

#include <algorithm>
#include <array>

namespace culture::argu {

namespace {

constexpr std::array<std::pair<std::string_view, Mode>, 4> kModes{{
    {"DC", Mode::Credulous},
    {"DS", Mode::Sceptical},
    {"SE", Mode::SomeExtension},
    {"EE", Mode::EveryExtension},
}};
constexpr std::array<std::pair<std::string_view, Semantics>, 8> kSemantics{{
    {"AD", Semantics::Admissible},
    {"CO", Semantics::Complete},
    {"PR", Semantics::Preferred},
    {"ST", Semantics::Stable},
    {"SST", Semantics::SemiStable},
    {"STG", Semantics::Stage},
    {"ID", Semantics::Ideal},
    {"GR", Semantics::Grounded},
}};

// Enumeration is offered where the engine has a dedicated procedure.
bool enumerable(Semantics s) {
    return s == Semantics::Complete || s == Semantics::Preferred || s == Semantics::Stable ||
           s == Semantics::Grounded;
}

} // namespace

std::optional<Task> parse_task(std::string_view name) {
    const std::size_t dash = name.find('-');
    if (dash == std::string_view::npos) {
        return std::nullopt;
    }
    const auto mode = std::find_if(kModes.begin(), kModes.end(),
                                   [&](const auto& m) { return m.first == name.substr(0, dash); });
    const auto sem = std::find_if(kSemantics.begin(), kSemantics.end(),
                                  [&](const auto& s) { return s.first == name.substr(dash + 1); });
    if (mode == kModes.end() || sem == kSemantics.end()) {
        return std::nullopt;
    }
    const Task task{mode->second, sem->second};
    if (!is_supported(task)) {
        return std::nullopt;
    }
    return task;
}

std::string_view semantics_name(Semantics semantics) {
    for (auto [text, s] : kSemantics) {
        if (s == semantics) {
            return text;
        }
    }
    return "?";
}

std::string task_name(Task task) {
    std::string out;
    for (auto [text, m] : kModes) {
        if (m == task.mode) {
            out = text;
        }
    }
    out += '-';
    out += semantics_name(task.semantics);
    return out;
}

bool is_supported(Task task) {
    return task.mode != Mode::EveryExtension || enumerable(task.semantics);
}

std::vector<Task> supported_tasks() {
    std::vector<Task> out;
    for (auto [mtext, m] : kModes) {
        for (auto [stext, s] : kSemantics) {
            if (is_supported({m, s})) {
                out.push_back({m, s});
            }
        }
    }
    return out;
}

} // namespace culture::argu
