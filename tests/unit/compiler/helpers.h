#pragma once
// Small helpers shared by the compiler tests: compile a snippet, list diagnostic codes.

#include "culture/compiler/compile.h"

#include <string>
#include <vector>

namespace culture::test {

inline compiler::CompileOptions test_options() {
    compiler::CompileOptions options;
    options.use_environment_path = false; // tests must not depend on the caller's $CULTURE_PATH
    return options;
}

inline compiler::CompileOutput compile(std::string_view text,
                                       compiler::CompileOptions options = test_options()) {
    return compiler::compile_source(text, "test.culture", options);
}

// Every diagnostic code, in order, e.g. {"E030", "W002"}.
inline std::vector<std::string> codes(const compiler::CompileOutput& out) {
    std::vector<std::string> list;
    for (const auto& d : out.diagnostics) {
        list.emplace_back(diagnostics::code_name(d.code));
    }
    return list;
}

inline bool has_code(const compiler::CompileOutput& out, std::string_view code) {
    for (const auto& d : out.diagnostics) {
        if (diagnostics::code_name(d.code) == code) {
            return true;
        }
    }
    return false;
}

// A culture header, features and a motion to which snippets append arguments.
inline constexpr std::string_view kPrelude = R"(culture t "test"
feature age: int 0..120 cost 2
feature health: enum { healthy, minor, chronic, serious } cost 3
motion Seat "I think I should have this seat."
)";

} // namespace culture::test
