#pragma once
// Where `import a.b.c` is found: a/b/c.culture in the first folder of the search path that has
// it. The module loader and the editor's go-to-definition share this one rule.

#include <filesystem>
#include <string_view>
#include <vector>

namespace culture::sema {

// "a.b.c" -> "a/b/c.culture".
std::filesystem::path module_relative_path(std::string_view module);

// The module's file in the first folder of `search_path` that holds it; empty when none does.
std::filesystem::path find_module(std::string_view module,
                                  const std::vector<std::filesystem::path>& search_path);

} // namespace culture::sema
