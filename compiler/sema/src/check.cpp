// The checking passes in order. Names resolve over the whole file, so every declaration is
// entered before any body is checked.
#include "culture/sema/check.h"

#include "checker.h"
#include "modules.h"
#include "warnings.h"

namespace culture::sema {

std::optional<ir::Culture> check(const syntax::Module& main, diagnostics::SourceManager& sources,
                                 diagnostics::Diagnostics& diags, const CheckOptions& options) {
    ModuleLoader loader(options.import_path, options.read_source, sources, diags);
    loader.load_imports(main);
    Checker checker(sources, diags);
    for (const std::filesystem::path& folder : options.import_path) {
        checker.import_path.push_back(folder.string());
    }
    for (const syntax::Module* module : loader.modules()) {
        checker.declare_module_items(*module);
    }
    checker.declare_module_items(main);
    checker.out.source_path = sources.file(main.file).name();
    checker.check_header(main);
    checker.check_features(main);
    checker.check_arguments(main);
    checker.check_cost_totals(main);
    checker.check_attacks(main);
    checker.check_agents(main);
    checker.check_population(main);
    if (checker.has_errors()) {
        return std::nullopt;
    }
    if (options.warnings) {
        warn_accounting(main, checker.out, diags);
        run_warnings(
            checker.out,
            [&](ir::ArgumentId a, ir::ArgumentId t) { return checker.attack_site(main, a, t); },
            diags);
    }
    return std::move(checker.out);
}

} // namespace culture::sema
