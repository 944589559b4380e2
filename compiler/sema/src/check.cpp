// The checking passes in order. Names resolve over the whole file, so every declaration is
// entered before any body is checked. A module file checked alone (CheckOptions::allow_module)
// has only its declarations checked, and gives no culture.
#include "culture/sema/check.h"

#include "checker.h"
#include "modules.h"
#include "warnings.h"

#include <algorithm>
#include <fmt/format.h>

namespace culture::sema {

CheckResult check_parts(const syntax::Module& main, diagnostics::SourceManager& sources,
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
    CheckResult result;
    // A pass is sound when it added no error. A failed import counts against the features:
    // every part may read what a module declares.
    std::size_t errors = 0;
    auto pass_sound = [&] {
        const bool sound = diags.error_count() == errors && !diags.saturated();
        errors = diags.error_count();
        return sound;
    };
    if (!module_alone) {
        checker.out.source_path = sources.file(main.file).name();
        checker.check_header(main);
        checker.check_features(main);
        result.sound.features = pass_sound();
        checker.check_arguments(main);
        checker.check_cost_totals(main);
        checker.check_attacks(main);
        result.sound.arguments = pass_sound();
        checker.check_agents(main);
        result.sound.agents = pass_sound();
        checker.check_population(main);
        result.sound.population = pass_sound();
        checker.check_expectations(main, options.strategies);
    }
    // An error in a declaration nothing uses (a helper, type or template checked on its own)
    // leaves every part sound: a used one was reported where it is used.
    checker.check_declarations(files);
    // Past a size limit (E059-E062) the culture is not one to analyse further: its findings
    // would be thousands of lines about a culture nobody reads.
    const bool past_limit =
        std::any_of(diags.all().begin(), diags.all().end(), [](const diagnostics::Diagnostic& d) {
            return d.code >= diagnostics::Code::E059 && d.code <= diagnostics::Code::E062;
        });
    if (module_alone || !result.sound.features || past_limit) {
        result.sound = {};
        return result;
    }
    if (options.warnings && result.sound.arguments) {
        warn_accounting(main, checker.out, diags);
        run_warnings(
            checker.out,
            [&](ir::ArgumentId a, ir::ArgumentId t) { return checker.attack_site(main, a, t); },
            diags);
    }
    if (checker.has_errors()) {
        checker.out.expectations.clear();
        if (!result.sound.arguments) {
            checker.out.arguments.clear();
            checker.out.attacks.clear();
        }
        if (!result.sound.agents) {
            std::vector<ir::Agent> sound_agents;
            for (std::size_t a = 0; a < checker.out.agents.size(); ++a) {
                if (!checker.agent_has_error[a]) {
                    sound_agents.push_back(std::move(checker.out.agents[a]));
                }
            }
            checker.out.agents = std::move(sound_agents);
        }
        if (!result.sound.population) {
            checker.out.population = {};
        }
    }
    result.culture = std::move(checker.out);
    return result;
}

std::optional<ir::Culture> check(const syntax::Module& main, diagnostics::SourceManager& sources,
                                 diagnostics::Diagnostics& diags, const CheckOptions& options) {
    CheckResult result = check_parts(main, sources, diags, options);
    if (diags.has_errors()) {
        return std::nullopt;
    }
    return std::move(result.culture);
}

} // namespace culture::sema
