// Randomly damaged cultures (fixed seed) must give diagnostics or a culture, never a crash;
// run under the sanitizers this is a small deterministic fuzz pass.
#include "helpers.h"

#include <doctest/doctest.h>
#include <fstream>
#include <random>
#include <sstream>

using namespace culture;

namespace {

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return buffer.str();
}

} // namespace

TEST_CASE("damaged example cultures never crash the compiler") {
    const std::vector<std::string> sources = {read(CULTURE_EXAMPLES_DIR "/seat.culture"),
                                              read(CULTURE_EXAMPLES_DIR "/boat.culture")};
    const std::vector<std::string> pieces = {
        "(",     ")",        "{",        "}",         "not ",
        "if ",   " then ",   " else ",   "\"",        "/*",
        "..",    " below",   " except ", " attacks ", "other.",
        "self.", "-",        "=",        ",",         std::string(1, '\0'),
        "\xff",  " motion ", "def "};
    std::mt19937 rng(20261213);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    for (int round = 0; round < 200; ++round) {
        std::string text = sources[pick(sources.size())];
        const std::size_t edits = 1 + pick(6);
        for (std::size_t e = 0; e < edits && !text.empty(); ++e) {
            const std::size_t at = pick(text.size());
            switch (pick(4)) {
            case 0:
                text.insert(at, pieces[pick(pieces.size())]);
                break;
            case 1:
                text.erase(at, 1 + pick(20));
                break;
            case 2:
                text[at] = static_cast<char>(rng() & 0xff);
                break;
            default:
                text.insert(at, text.substr(pick(text.size()), 1 + pick(200)));
                break;
            }
        }
        const auto out = test::compile(text);
        CHECK(out.ok() == (out.error_count() == 0));
        CHECK((out.ok() || !out.render().empty()));
    }
}
