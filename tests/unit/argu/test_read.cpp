// The file readers: good files in each format, and malformed files rejected with the line and
// the reason.

#include "culture/argu/read.h"

#include <doctest/doctest.h>
#include <string>

using namespace culture::argu;

namespace {

std::string error_of(std::string_view text, Format format) {
    const ReadResult r = read_framework_text(text, format, "t.af");
    return r.error ? r.error->to_string() : "";
}

} // namespace

TEST_CASE("i23, apx and tgf describe the same framework") {
    const ReadResult i23 =
        read_framework_text("# c\np af 3\n1 2\n2 3\n# x\n3 3\n", Format::I23, "a");
    const ReadResult apx = read_framework_text(
        "arg(a).\narg(b).\narg(c).\natt(a,b).\natt(b, c).\natt(c,c).\n", Format::Apx, "b");
    const ReadResult tgf = read_framework_text("a\nb\nc\n#\na b\nb c\nc c", Format::Tgf, "c");
    for (const ReadResult* r : {&i23, &apx, &tgf}) {
        REQUIRE_FALSE(r->error);
        REQUIRE(r->framework.size() == 3);
        REQUIRE(r->framework.attack_list() == std::vector<Attack>{{0, 1}, {1, 2}, {2, 2}});
    }
    REQUIRE(find_argument(i23, "3") == NodeId{2});
    REQUIRE_FALSE(find_argument(i23, "4"));
    REQUIRE(find_argument(apx, "c") == NodeId{2});
    REQUIRE(argument_name(apx, 1) == "b");
    REQUIRE(argument_name(i23, 1) == "2");
}

TEST_CASE("CRLF line ends and a framework without attacks are fine") {
    const ReadResult r = read_framework_text("p af 2\r\n", Format::I23, "x");
    REQUIRE_FALSE(r.error);
    REQUIRE(r.framework.size() == 2);
    REQUIRE(r.framework.attack_count() == 0);
}

TEST_CASE("malformed i23 files name the line and the problem") {
    CHECK(error_of("", Format::I23) == "t.af: error: missing the header \"p af N\" (empty file?)");
    CHECK(error_of("p af x\n", Format::I23).find("t.af:1: error: the argument count") == 0);
    CHECK(error_of("p cnf 3\n", Format::I23).find("t.af:1: error: expected the header") == 0);
    CHECK(error_of("p af 2\n1 3\n", Format::I23) == "t.af:2: error: argument \"3\" is not in 1..2");
    CHECK(error_of("p af 2\n0 1\n", Format::I23).find("t.af:2:") == 0);
    CHECK(error_of("p af 2\n1\n", Format::I23).find("t.af:2: error: expected an attack") == 0);
    CHECK(error_of("p af 2\n1 2 3\n", Format::I23).find("t.af:2: error: expected an attack") == 0);
    CHECK(error_of("p af 2\n1 2\n\n2 1\n1 2\n", Format::I23) ==
          "t.af:5: error: duplicate attack 1 -> 2 (first on line 2)");
    CHECK(error_of("p af 99999999999999999999\n", Format::I23).find("t.af:1:") == 0);
    CHECK(error_of("p af 2\n1 -2\n", Format::I23).find("t.af:2:") == 0);
    CHECK(error_of(std::string("p af 2\n1\0 2\n", 12), Format::I23).find("t.af:2: error: binary") ==
          0);
    CHECK(error_of(std::string((1 << 20) + 10, 'x'), Format::I23)
              .find("t.af:1: error: line longer") == 0);
}

TEST_CASE("frameworks past the size limits are refused where they cross them, in every format") {
    // The i23 header is checked before anything is allocated: `p af 50000000` used to take 1.9 GB.
    CHECK(error_of("p af 50000000\n", Format::I23) ==
          "t.af:1: error: 50000000 arguments: more than the limit of 2000000 (see the README's "
          "Limits)");
    const ReadResult at_limit = read_framework_text("p af 2000000\n", Format::I23, "t.af");
    CHECK_FALSE(at_limit.error);
    CHECK(at_limit.framework.size() == kMaxArguments);
    // Smaller limits, to reach them cheaply: the line that crosses one is named.
    const ReadLimits small{3, 2};
    auto error_small = [&](std::string_view text, Format format) {
        const ReadResult r = read_framework_text(text, format, "t.af", small);
        return r.error ? r.error->to_string() : "";
    };
    CHECK(error_small("p af 4\n", Format::I23).find("t.af:1: error: 4 arguments: more than") == 0);
    CHECK(error_small("p af 3\n1 2\n2 3\n3 1\n", Format::I23) ==
          "t.af:4: error: more than the limit of 2 attacks (see the README's Limits)");
    CHECK(error_small("arg(a).\narg(b).\narg(c).\narg(d).\n", Format::Apx) ==
          "t.af:4: error: more than the limit of 3 arguments (see the README's Limits)");
    CHECK(error_small("arg(a).\narg(b).\natt(a,b).\natt(b,a).\natt(a,a).\n", Format::Apx)
              .find("t.af:5: error: more than the limit of 2 attacks") == 0);
    CHECK(error_small("a\nb\n#\na b\nb a\na a\n", Format::Tgf)
              .find("t.af:6: error: more than the limit of 2 attacks") == 0);
    CHECK_FALSE(read_framework_text("p af 3\n1 2\n2 3\n", Format::I23, "t.af", small).error);
}

TEST_CASE("malformed apx and tgf files name the line and the problem") {
    CHECK(error_of("arg(a).\natt(a,b).\n", Format::Apx) ==
          "t.af:2: error: attack names the undeclared argument \"b\"");
    CHECK(error_of("arg(a).\narg(a).\n", Format::Apx) ==
          "t.af:2: error: argument \"a\" is declared twice");
    CHECK(
        error_of("arg(a).\natt(a,a).\natt(a,a).\n", Format::Apx).find("t.af:3: error: duplicate") ==
        0);
    CHECK(error_of("arg(a\n", Format::Apx).find("t.af:1: error: expected") == 0);
    CHECK(error_of("arg(a).\nfoo.\n", Format::Apx).find("t.af:2:") == 0);
    CHECK(error_of("a\n#\na b\n", Format::Tgf).find("t.af:3: error: attack names") == 0);
    CHECK(error_of("a b\n", Format::Tgf).find("t.af:1:") == 0);
}

TEST_CASE("a missing file is an error, not a crash") {
    const ReadResult r = read_framework("/nonexistent/x.af", Format::I23);
    REQUIRE(r.error);
    CHECK(r.error->to_string() == "/nonexistent/x.af: error: cannot open the file");
}
