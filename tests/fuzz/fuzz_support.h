#pragma once
// What the fuzz targets share: a culture of the examples, compiled once per process from the
// source tree (CULTURE_SOURCE_DIR), so that a target fuzzes its reader, not the compiler.

#include "culture/compiler/compile.h"

#include <cstdlib>
#include <string>

namespace culture::fuzz {

inline const model::Culture& example_culture(const char* file) {
    static const model::Culture culture = [&] {
        compiler::CompileOptions options;
        options.use_environment_path = false;
        compiler::CompileOutput out =
            compiler::compile_file(std::string(CULTURE_SOURCE_DIR) + "/examples/" + file, options);
        if (!out.ok()) {
            std::abort(); // the examples compile in every test run: a broken tree, not a finding
        }
        return std::move(*out.culture);
    }();
    return culture;
}

} // namespace culture::fuzz
