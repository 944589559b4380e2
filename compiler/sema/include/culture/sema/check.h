#pragma once
// AST -> culture IR: loads imported modules, resolves names, checks types, expands helpers and
// templates, generates the attack relation, and (when asked) runs the warning analyses. Errors
// are collected, never thrown; the IR is returned only when there were none.

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/syntax/ast.h"

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace culture::sema {

// The text of an imported module's file, when the caller holds a newer one than the disk (an
// editor's unsaved buffer); nullopt reads the file.
using SourceReader = std::function<std::optional<std::string>(const std::filesystem::path&)>;

struct CheckOptions {
    std::vector<std::filesystem::path> import_path; // folders searched for `import a.b`
    SourceReader read_source;                       // unset: every module is read from disk
    bool warnings = true;
    // A module file (`module a.b`) is checked alone: its declarations and its imports; no IR is
    // returned. Otherwise a module is E010 (it cannot be built).
    bool allow_module = false;
    // The strategies the runtime knows (dialogue::strategy_names()), for `expect ... under S`.
    std::vector<std::string> strategies;
};

std::optional<ir::Culture> check(const syntax::Module& main, diagnostics::SourceManager& sources,
                                 diagnostics::Diagnostics& diags, const CheckOptions& options);

// Which parts of a culture that has errors are still sound. A check that reads only sound parts
// runs in the same pass, so that one run reports every independent finding (an agent's E042
// does not hide an attack cycle or an impossible population); a check that reads a part with
// errors does not run, so that one mistake is not reported again as a cascade. Sample agents
// are sound one by one: an agent with an error of its own (E042, a bad value) is left out, and
// the others are still checked against the population (E063).
struct Soundness {
    bool features = false;   // the header, types and features (everything else reads them)
    bool arguments = false;  // motions, arguments, their costs and attacks
    bool agents = false;     // every sample agent
    bool population = false; // the population block
    bool all() const { return features && arguments && agents && population; }
};

struct CheckResult {
    // The IR, whole when there were no errors; with errors, present when the features are
    // sound, its unsound parts emptied (no arguments and attacks or no population as `sound`
    // says; only the sample agents without an error of their own) and never its expectations:
    // for the checks that read the sound parts.
    std::optional<ir::Culture> culture;
    Soundness sound;
};

// check(), keeping what is sound when there are errors. The warnings (W001-W006) run when the
// arguments are sound, whatever errors the agents, population or expectations have.
CheckResult check_parts(const syntax::Module& main, diagnostics::SourceManager& sources,
                        diagnostics::Diagnostics& diags, const CheckOptions& options);

} // namespace culture::sema
