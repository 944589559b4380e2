#include "modules.h"

#include "culture/base/suggest.h"
#include "culture/io/file.h"
#include "culture/sema/module_path.h"
#include "culture/syntax/parse.h"

#include <fmt/format.h>

namespace culture::sema {

using diagnostics::Code;

// Depth-first, with an explicit stack rather than recursion: a chain of thousands of modules
// each importing the next must not overflow the C++ stack.
void ModuleLoader::load_imports(const syntax::Module& root) {
    for (const syntax::ImportDecl& import : root.imports) {
        if (const syntax::Module* module = open(import)) {
            stack_.push_back({&import, module, 0});
        }
        while (!stack_.empty()) {
            Frame& top = stack_.back();
            if (top.next < top.module->imports.size()) {
                const syntax::ImportDecl& nested = top.module->imports[top.next++];
                if (const syntax::Module* module = open(nested)) {
                    stack_.push_back({&nested, module, 0}); // `top` is not used after this
                }
                continue;
            }
            state_[top.import->module] = State::Done;
            order_.push_back(top.module);
            via_.push_back({top.import, stack_.front().import});
            stack_.pop_back();
        }
    }
}

const syntax::Module* ModuleLoader::open(const syntax::ImportDecl& import) {
    if (import.module.empty()) {
        return nullptr; // a syntax error, already reported
    }
    auto [it, inserted] = state_.try_emplace(import.module, State::Loading);
    if (!inserted) {
        if (it->second == State::Loading) {
            diags_.report(Code::E015, import.range,
                          fmt::format("import cycle: `{}` imports itself", import.module));
            for (auto at = stack_.rbegin(); at != stack_.rend(); ++at) {
                diags_.note(fmt::format("through `import {}`", at->import->module),
                            at->import->range);
            }
        }
        return nullptr; // importing twice is harmless
    }
    const std::filesystem::path relative = module_relative_path(import.module);
    const std::filesystem::path found = find_module(import.module, search_path_);
    if (found.empty()) {
        std::string searched;
        for (const std::filesystem::path& folder : search_path_) {
            searched += (searched.empty() ? "" : ", ") + folder.string();
        }
        std::vector<std::string> modules; // for "did you mean `std.compare`?"
        for_each_module(
            search_path_,
            [&](const std::string& dotted, const std::filesystem::path&) {
                modules.push_back(dotted);
            },
            256);
        diags_.report(Code::E014, import.range,
                      fmt::format("module `{}` not found: no {} in {}{}", import.module,
                                  relative.string(),
                                  searched.empty() ? "(empty search path)" : searched,
                                  base::did_you_mean(import.module, modules)));
        it->second = State::Failed;
        return nullptr;
    }
    std::string text;
    if (std::optional<std::string> unsaved = read_source_ ? read_source_(found) : std::nullopt) {
        text = std::move(*unsaved);
    } else {
        auto read = io::read_file(found);
        if (auto* error = std::get_if<io::Error>(&read)) {
            diags_.report(Code::E006, import.range,
                          fmt::format("cannot read module `{}` ({}): {}", import.module,
                                      found.string(), error->reason));
            it->second = State::Failed;
            return nullptr;
        }
        text = std::move(std::get<std::string>(read));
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
        return nullptr;
    }
    return &module;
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
