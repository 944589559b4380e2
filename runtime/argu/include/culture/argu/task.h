#pragma once
// ICCMA problem names: a reasoning mode (DC, DS, SE, EE) and a semantics (CO, PR, ST, GR).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::argu {

enum class Semantics : std::uint8_t { Complete, Preferred, Stable, Grounded };
enum class Mode : std::uint8_t {
    Credulous,      // DC: is the argument in some extension?
    Sceptical,      // DS: is the argument in every extension?
    SomeExtension,  // SE: one extension, or none
    EveryExtension, // EE: all extensions
};

struct Task {
    Mode mode = Mode::Sceptical;
    Semantics semantics = Semantics::Preferred;
    bool needs_argument() const { return mode == Mode::Credulous || mode == Mode::Sceptical; }
    friend bool operator==(const Task&, const Task&) = default;
};

// "DS-PR" -> Task; nullopt for unknown or unsupported names.
std::optional<Task> parse_task(std::string_view name);
std::string task_name(Task task);
// Every supported task, in the order `--problems` prints them.
std::vector<Task> supported_tasks();

} // namespace culture::argu
