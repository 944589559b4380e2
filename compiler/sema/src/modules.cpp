#include "modules.h"

#include "culture/sema/module_path.h"
#include "culture/syntax/parse.h"

#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace culture::sema {

using diagnostics::Code;

void ModuleLoader::load_imports(const syntax::Module& root) {
    for (const syntax::ImportDecl& import : root.imports) {
        load(import);
    }
}

void ModuleLoader::load(const syntax::ImportDecl& import) {
    if (import.module.empty()) {
        return; // a syntax error, already reported
    }
    auto [it, inserted] = state_.try_emplace(import.module, State::Loading);
    if (!inserted) {
        if (it->second == State::Loading) {
            diags_.report(Code::E015, import.range,
                          fmt::format("import cycle: `{}` imports itself", import.module));
            for (auto at = stack_.rbegin(); at != stack_.rend(); ++at) {
                diags_.note(fmt::format("through `import {}`", (*at)->module), (*at)->range);
            }
        }
        return; // importing twice is harmless
    }
    const std::filesystem::path relative = module_relative_path(import.module);
    const std::filesystem::path found = find_module(import.module, search_path_);
    if (found.empty()) {
        std::string searched;
        for (const std::filesystem::path& folder : search_path_) {
            searched += (searched.empty() ? "" : ", ") + folder.string();
        }
        diags_.report(Code::E014, import.range,
                      fmt::format("module `{}` not found: no {} in {}", import.module,
                                  relative.string(),
                                  searched.empty() ? "(empty search path)" : searched));
        it->second = State::Failed;
        return;
    }
    std::string text;
    if (const std::optional<std::string> unsaved =
            read_source_ ? read_source_(found) : std::nullopt) {
        text = *unsaved;
    } else {
        std::ifstream in(found, std::ios::binary);
        std::ostringstream buffer;
        buffer << in.rdbuf();
        text = buffer.str();
    }
    const diagnostics::FileId id = sources_.add(found.string(), std::move(text));
    syntax::Module& module = storage_.emplace_back(syntax::parse(sources_.file(id), id, diags_));
    if (module.kind != syntax::Module::Kind::Module || module.name.text != import.module) {
        diags_.report(Code::E016, import.range,
                      fmt::format("`{}` is not the module `{}`: it must start with `module {}`",
                                  found.string(), import.module, import.module));
        if (module.kind != syntax::Module::Kind::Missing) {
            diags_.note("its header is here", module.header_range);
        }
        it->second = State::Failed;
        return;
    }
    stack_.push_back(&import);
    for (const syntax::ImportDecl& nested : module.imports) {
        load(nested);
    }
    stack_.pop_back();
    state_[import.module] = State::Done;
    order_.push_back(&module);
}

std::filesystem::path module_relative_path(std::string_view module) {
    std::string relative(module);
    for (char& c : relative) {
        c = c == '.' ? '/' : c;
    }
    return relative + ".culture";
}

std::filesystem::path find_module(std::string_view module,
                                  const std::vector<std::filesystem::path>& search_path) {
    const std::filesystem::path relative = module_relative_path(module);
    for (const std::filesystem::path& folder : search_path) {
        std::error_code ec;
        std::filesystem::path candidate = folder / relative;
        if (std::filesystem::is_regular_file(candidate, ec)) {
            return candidate;
        }
    }
    return {};
}

} // namespace culture::sema
