// libFuzzer target for the ICCMA readers (i23, apx, tgf; the first byte picks one) and the
// solver on what they accept: a framework or a ReadError naming a line, never a crash; and on
// small frameworks every task answers with a witness that the definition-level checks
// (culture/argu/check.h) accept: DC YES and DS NO witnesses are extensions that contain,
// respectively leave out, the argument; SE answers are extensions.

#include "culture/argu/check.h"
#include "culture/argu/read.h"
#include "culture/argu/solve.h"

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>

using namespace culture::argu;

namespace {

bool contains(const Extension& extension, NodeId x) {
    return std::binary_search(extension.begin(), extension.end(), x);
}

void check_decision(const Framework& af, Task task, NodeId query) {
    const Decision d = decide(af, task, query);
    if (!d.witness) {
        return;
    }
    const bool wanted_in = task.mode == Mode::Credulous; // DC YES holds it, DS NO leaves it out
    if (d.accepted != wanted_in || contains(*d.witness, query) != wanted_in ||
        !is_extension(af, task.semantics, to_bitset(af, *d.witness))) {
        __builtin_trap();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) {
        return 0;
    }
    const Format format = data[0] % 3 == 0   ? Format::I23
                          : data[0] % 3 == 1 ? Format::Apx
                                             : Format::Tgf;
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    const ReadResult read = read_framework_text(text, format, "fuzz");
    if (read.error) {
        if (read.error->message.empty() || read.framework.size() != 0) {
            __builtin_trap(); // an error says what, and leaves no half-read framework
        }
        return 0;
    }
    const Framework& af = read.framework;
    if (af.size() == 0 || af.size() > 48 || af.attack_count() > 400) {
        return 0; // the solver's answers are checked on small frameworks, where checks are cheap
    }
    const auto query = static_cast<NodeId>(size % af.size());
    for (Task task : supported_tasks()) {
        if (task.needs_argument()) {
            check_decision(af, task, query);
        } else if (task.mode == Mode::SomeExtension) {
            const auto extension = some_extension(af, task.semantics);
            if (extension && !is_extension(af, task.semantics, to_bitset(af, *extension))) {
                __builtin_trap();
            }
        }
    }
    return 0;
}
