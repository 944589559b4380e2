#pragma once
// Imports: `import a.b.c` loads a/b/c.culture from the first folder of the search path that has
// it. Each module is parsed once however often it is imported; a module importing (directly or
// not) itself is an error (E015).

#include "culture/diagnostics/diagnostic.h"
#include "culture/sema/check.h"
#include "culture/syntax/ast.h"

#include <deque>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

namespace culture::sema {

class ModuleLoader {
  public:
    ModuleLoader(std::vector<std::filesystem::path> search_path, SourceReader read_source,
                 diagnostics::SourceManager& sources, diagnostics::Diagnostics& diags)
        : search_path_(std::move(search_path)), read_source_(std::move(read_source)),
          sources_(sources), diags_(diags) {}

    // Loads every module `root` imports, transitively. Afterwards modules() lists them in
    // dependency order (a module after the modules it imports).
    void load_imports(const syntax::Module& root);
    const std::vector<const syntax::Module*>& modules() const { return order_; }
    // How modules()[i] was first reached: its own import, and the root's import that led to it
    // (the same one for a module the root imports itself).
    struct Via {
        const syntax::ImportDecl* import;
        const syntax::ImportDecl* root;
    };
    const std::vector<Via>& via() const { return via_; }

  private:
    enum class State : std::uint8_t { Loading, Done, Failed };
    // Starts loading `import`: its parsed module when it must be descended into, nullptr when
    // it was loaded already, failed (reported) or closes a cycle (reported).
    const syntax::Module* open(const syntax::ImportDecl& import);

    struct Frame {
        const syntax::ImportDecl* import; // how `module` was reached, for cycle notes
        const syntax::Module* module;
        std::size_t next; // index of the next of module->imports to load
    };

    std::vector<std::filesystem::path> search_path_;
    SourceReader read_source_;
    diagnostics::SourceManager& sources_;
    diagnostics::Diagnostics& diags_;
    std::deque<syntax::Module> storage_; // stable addresses
    std::unordered_map<std::string, State> state_;
    std::vector<const syntax::Module*> order_;
    std::vector<Via> via_;     // parallel to order_
    std::vector<Frame> stack_; // modules being loaded, outermost first
};

} // namespace culture::sema
