#pragma once
// Where `import a.b.c` is found: a/b/c.culture in the first folder of the search path that has
// it. The module loader and the editor's go-to-definition share this one rule, and the
// loader's "did you mean" and the editor's completion share the one walk over the modules.

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace culture::sema {

// "a.b.c" -> "a/b/c.culture".
std::filesystem::path module_relative_path(std::string_view module);

// The module's file in the first folder of `search_path` that holds it; empty when none does.
std::filesystem::path find_module(std::string_view module,
                                  const std::vector<std::filesystem::path>& search_path);

// Every module file on the search path, a few folders deep: fn(dotted name, path), for at most
// `max_modules` files (a search path pointing at a large tree must not stall an error message).
template <typename Fn>
void for_each_module(const std::vector<std::filesystem::path>& search_path, Fn fn,
                     std::size_t max_modules = std::numeric_limits<std::size_t>::max()) {
    std::size_t seen = 0;
    for (const std::filesystem::path& folder : search_path) {
        std::error_code ec;
        auto it = std::filesystem::recursive_directory_iterator(folder, ec);
        for (; !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
            if (it.depth() > 3) {
                it.disable_recursion_pending();
            }
            const std::filesystem::path& p = it->path();
            if (p.extension() != ".culture" || !it->is_regular_file(ec)) {
                continue;
            }
            if (seen++ == max_modules) {
                return;
            }
            std::string dotted = p.lexically_relative(folder).replace_extension().generic_string();
            std::replace(dotted.begin(), dotted.end(), '/', '.');
            fn(dotted, p);
        }
    }
}

} // namespace culture::sema
