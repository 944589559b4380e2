#pragma once
// ICCMA problem names: a reasoning mode (DC, DS, SE, EE) and a semantics (AD, CO, PR, ST, SST,
// STG, ID, GR): the problem list of µ-toksia's ICCMA 2023 release (DC, DS and SE for the first
// seven) plus the grounded tasks and enumeration for CO, PR, ST and GR.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace culture::argu {

enum class Semantics : std::uint8_t {
    Admissible, // conflict-free sets that defend their members
    Complete,   // admissible sets that contain every argument they defend
    Preferred,  // maximal admissible (equivalently maximal complete) sets
    Stable,     // conflict-free sets attacking every argument outside them
    SemiStable, // complete sets whose range (the set plus what it attacks) is maximal
    Stage,      // conflict-free sets whose range is maximal
    Ideal,      // the largest admissible set contained in every preferred extension
    Grounded,   // the least complete extension
};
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
std::string_view semantics_name(Semantics semantics); // "AD", "SST", ...
// Every supported task, in the order `--problems` prints them.
std::vector<Task> supported_tasks();
bool is_supported(Task task);

} // namespace culture::argu
