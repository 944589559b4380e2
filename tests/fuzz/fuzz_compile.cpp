// libFuzzer target for the front end: any byte string goes through compile_source (parse, check,
// expansion, bytecode) and must come back as diagnostics or a culture, never a crash, a
// sanitizer report, a hang or a runaway allocation. Built only with -DCULTURE_FUZZ=ON (clang):
//
//   make fuzz FUZZ_SECONDS=1200
//
// Imports resolve against the source tree's stdlib only, so that an input cannot read the
// fuzzing machine's $CULTURE_PATH. Rendering is part of the target: a diagnostic whose source
// range points outside the text is a bug too.

#include "culture/compiler/compile.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    culture::compiler::CompileOptions options;
    options.use_environment_path = false;
    const culture::compiler::CompileOutput out =
        culture::compiler::compile_source(text, "fuzz.culture", options);
    const std::string rendered = out.render();
    // A culture comes back exactly when no error was reported, and every diagnostic renders.
    if (out.ok() == (out.error_count() > 0) || (rendered.empty() && !out.diagnostics.empty())) {
        __builtin_trap();
    }
    return 0;
}
