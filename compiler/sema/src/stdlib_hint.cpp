// "unknown helper `higher`; it is declared in std.compare: add `import std.compare`". Runs
// only on the error path: it reads the modules on the import path that the culture did not
// import, looking for a `def` or `template` of the wanted name.
#include "checker.h"
#include "culture/io/file.h"

#include <filesystem>
#include <fmt/format.h>
#include <regex>
#include <variant>

namespace culture::sema {

std::string Checker::stdlib_hint(const std::string& name) const {
    namespace fs = std::filesystem;
    // Bounded: a search path pointing at a huge tree must not stall an error message.
    constexpr std::size_t kMaxFiles = 256;
    const std::regex declares("(^|\\n)\\s*(def|template)\\s+" + name + "\\s*\\(");
    const std::regex module_line("(^|\\n)\\s*module\\s+([A-Za-z0-9_.]+)");
    std::size_t seen = 0;
    for (const std::string& folder : import_path) {
        std::error_code ec;
        fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied,
                                            ec);
        for (; !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
            if (it.depth() > 2) {
                it.disable_recursion_pending();
            }
            if (!it->is_regular_file(ec) || it->path().extension() != ".culture") {
                continue;
            }
            if (++seen > kMaxFiles) {
                return {};
            }
            // Bounded like every input; an unreadable or oversized module gives no hint.
            auto text = io::read_file(it->path());
            if (std::holds_alternative<io::Error>(text)) {
                continue;
            }
            const std::string& source = std::get<std::string>(text);
            std::smatch module;
            if (!std::regex_search(source, declares) ||
                !std::regex_search(source, module, module_line)) {
                continue;
            }
            return fmt::format("; `{}` is declared in module {}: add `import {}`", name,
                               module[2].str(), module[2].str());
        }
    }
    return {};
}

} // namespace culture::sema
