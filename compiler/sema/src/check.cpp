// The checking passes in order. Names resolve over the whole file, so every declaration is
// entered before any body is checked. A module file checked alone (CheckOptions::allow_module)
// has only its declarations checked, and gives no culture.
#include "culture/sema/check.h"

#include "checker.h"
#include "modules.h"
#include "warnings.h"

#include <fmt/format.h>

namespace culture::sema {

std::optional<ir::Culture> check(const syntax::Module& main, diagnostics::SourceManager& sources,
                                 diagnostics::Diagnostics& diags, const CheckOptions& options) {
    ModuleLoader loader(options.import_path, options.read_source, sources, diags);
    loader.load_imports(main);
    Checker checker(sources, diags);
    for (const std::filesystem::path& folder : options.import_path) {
        checker.import_path.push_back(folder.string());
    }
    std::vector<Checker::DeclarationFile> files;
    for (std::size_t i = 0; i < loader.modules().size(); ++i) {
        const syntax::Module& module = *loader.modules()[i];
        checker.declare_module_items(module);
        const ModuleLoader::Via& via = loader.via()[i];
        Checker::DeclarationFile& file = files.emplace_back();
        file.module = &module;
        file.notes.emplace_back(fmt::format("module `{}` is imported here", via.import->module),
                                via.import->range);
        if (via.root != via.import) {
            file.notes.emplace_back(fmt::format("through `import {}`", via.root->module),
                                    via.root->range);
        }
    }
    checker.declare_module_items(main);
    files.push_back({&main, {}});
    const bool module_alone = main.kind == syntax::Module::Kind::Module && options.allow_module;
    if (!module_alone) {
        checker.out.source_path = sources.file(main.file).name();
        checker.check_header(main);
        checker.check_features(main);
        checker.check_arguments(main);
        checker.check_cost_totals(main);
        checker.check_attacks(main);
        checker.check_agents(main);
        checker.check_population(main);
        checker.check_expectations(main, options.strategies);
    }
    checker.check_declarations(files);
    if (checker.has_errors() || module_alone) {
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
