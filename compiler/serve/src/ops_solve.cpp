// solve: an ICCMA query on a framework given in the request (not the loaded culture).
#include "culture/argu/read.h"
#include "culture/argu/solve.h"
#include "culture/argu/task.h"
#include "state.h"

#include <fmt/format.h>

namespace culture::serve {

namespace {

// Bounds of the framework a request may carry.
constexpr std::size_t kMaxSolveArguments = 100000;
constexpr std::size_t kMaxSolveAttacks = 1000000;
constexpr std::size_t kMaxExtensions = 10000; // EE-*: answered up to this many

} // namespace

// {"task": "DS-PR", "arguments": N, "attacks": [[1, 2], ...], "argument": K}: a framework
// of its own (ICCMA ids from 1), independent of the loaded culture.
Json op_solve(const Json& request) {
    const std::optional<argu::Task> task = argu::parse_task(string_field(request, "task", true));
    if (!task || !argu::is_supported(*task)) {
        throw RequestError{"solve", "\"task\": not a supported ICCMA task (DC-PR, DS-PR, "
                                    "SE-GR, ...)"};
    }
    const Json* n = field(request, "arguments");
    if (n == nullptr || !n->is_number_unsigned() || n->get<std::uint64_t>() == 0 ||
        n->get<std::uint64_t>() > kMaxSolveArguments) {
        throw RequestError{
            "solve", fmt::format("\"arguments\" must be an integer in 1..{}", kMaxSolveArguments)};
    }
    const auto count = static_cast<argu::NodeId>(n->get<std::uint64_t>());
    const Json* attacks = field(request, "attacks");
    if (attacks == nullptr || !attacks->is_array() || attacks->size() > kMaxSolveAttacks) {
        throw RequestError{"solve", fmt::format("\"attacks\" must be an array of at most {} "
                                                "[attacker, target] pairs",
                                                kMaxSolveAttacks)};
    }
    std::string text = fmt::format("p af {}\n", count);
    for (const Json& a : *attacks) {
        if (!a.is_array() || a.size() != 2 || !a[0].is_number_unsigned() ||
            !a[1].is_number_unsigned() || a[0].get<std::uint64_t>() - 1 >= count ||
            a[1].get<std::uint64_t>() - 1 >= count) {
            throw RequestError{"solve", fmt::format("\"attacks\": {} is not a pair of ids in "
                                                    "1..{}",
                                                    a.dump(), count)};
        }
        text += fmt::format("{} {}\n", a[0].get<std::uint64_t>(), a[1].get<std::uint64_t>());
    }
    argu::ReadResult read = argu::read_framework_text(text, argu::Format::I23, "<request>");
    if (read.error) {
        throw RequestError{"solve", read.error->to_string()};
    }
    const argu::Framework& af = read.framework;
    if (task->mode == argu::Mode::EveryExtension) {
        Json all = Json::array();
        argu::each_extension(af, task->semantics, [&](const argu::Extension& ext) {
            Json members = Json::array();
            for (argu::NodeId id : ext) {
                members.push_back(id + 1);
            }
            all.push_back(std::move(members));
            return all.size() < kMaxExtensions;
        });
        return {{"extensions", all}, {"complete", all.size() < kMaxExtensions}};
    }
    if (task->mode == argu::Mode::SomeExtension) {
        const std::optional<argu::Extension> ext = argu::some_extension(af, task->semantics);
        Json members = Json::array();
        if (ext) {
            for (argu::NodeId id : *ext) {
                members.push_back(id + 1);
            }
        }
        return {{"extension", ext ? members : Json(nullptr)}};
    }
    const Json* query = field(request, "argument");
    if (query == nullptr || !query->is_number_unsigned() ||
        query->get<std::uint64_t>() - 1 >= count) {
        throw RequestError{"solve", fmt::format("\"argument\" must be an id in 1..{}", count)};
    }
    const argu::Decision d =
        argu::decide(af, *task, static_cast<argu::NodeId>(query->get<std::uint64_t>() - 1));
    return {{"accepted", d.accepted}};
}

} // namespace culture::serve
