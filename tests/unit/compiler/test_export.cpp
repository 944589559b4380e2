// Export formats over the canonical order.
#include "culture/export/export.h"
#include "helpers.h"

#include <algorithm>
#include <doctest/doctest.h>

using namespace culture;

TEST_CASE("i23, apx and dot write the seat expansion") {
    const auto out =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/seat.culture", test::test_options());
    REQUIRE(out.ok());
    const std::string i23 = exporter::write_i23(*out.culture);
    // The header, then one comment per node naming it, then the attacks.
    CHECK(i23.rfind("p af 10\n# culture seat: node ids (canonical order)\n# 1 Seat.H.pro\n", 0) ==
          0);
    CHECK(i23.find("# 10 WorseHealth.F.opp\n3 2\n3 4\n4 1\n") != std::string::npos);
    CHECK(std::count(i23.begin(), i23.end(), '\n') == 1 + 1 + 10 + 20);
    const std::string apx = exporter::write_apx(*out.culture);
    // ASP terms: an upper-case start or a `.` would not be one, so such names are quoted.
    CHECK(apx.rfind("arg(\"Seat.H.pro\").\narg(\"Seat.H.opp\").\n", 0) == 0);
    CHECK(apx.find("att(\"WorseHealth.H.opp\",\"Older.F.pro\").") != std::string::npos);
    exporter::DotOptions expanded;
    expanded.expanded = true;
    CHECK(exporter::write_dot(*out.culture, expanded).find("\"Older.F.pro\" -> \"Older.H.opp\"") !=
          std::string::npos);
    // The default drawing is the culture: its arguments and base attacks, sentences whole.
    const std::string drawing = exporter::write_dot(*out.culture);
    CHECK(drawing.find("\"Older\" -> \"Seat\"") != std::string::npos);
    CHECK(drawing.find("Older.H.pro") == std::string::npos);
    CHECK(drawing.find("MOTION Seat (cost 0)") != std::string::npos);
    const std::string json = exporter::write_json(*out.culture);
    CHECK(json.find("\"sentence\": \"I am older than you.\"") != std::string::npos);
    CHECK(json.find("\"label\": \"Older.fact\"") != std::string::npos);
    CHECK(exporter::apx_name("a b") == "\"a b\"");
    CHECK(exporter::apx_name("seat_h_pro2") == "seat_h_pro2");
    CHECK(exporter::apx_name("Seat") == "\"Seat\"");
    CHECK(exporter::apx_name("_x") == "\"_x\"");
    CHECK(exporter::apx_name("a\"b\\") == "\"a\\\"b\\\\\"");
    // The interchange formats: the same nodes and attacks, in canonical order.
    CHECK(exporter::write_i23_plain(*out.culture).rfind("p af 10\n3 2\n", 0) == 0);
    CHECK(exporter::write_i23_plain(*out.culture).find('#') == std::string::npos);
    CHECK(exporter::write_i23_names(*out.culture).rfind("1 Seat.H.pro\n2 Seat.H.opp\n", 0) == 0);
    const std::string tgf = exporter::write_tgf(*out.culture);
    CHECK(tgf.find("WorseHealth.F.opp\n#\nOlder.H.pro Seat.H.opp\n") != std::string::npos);
    const std::string graphml = exporter::write_graphml(*out.culture);
    CHECK(graphml.find("<edge source=\"Older.H.pro\" target=\"Seat.H.opp\"/>") !=
          std::string::npos);
    CHECK(exporter::write_node_link(*out.culture).find("\"links\"") != std::string::npos);
}

TEST_CASE("compiling from source gives each verifier's text, which the JSON export writes") {
    const auto seat =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/seat.culture", test::test_options());
    REQUIRE(seat.ok());
    // Chunk order: Seat.hypothesis, Older.hypothesis, Older.fact, WorseHealth.hypothesis and
    // .fact; missing hypotheses are the constant true, with no text.
    REQUIRE(seat.verifier_sources.size() == seat.culture->chunks.size());
    CHECK(seat.verifier_sources == std::vector<std::string>{"", "", "higher(age)",
                                                            "self.health > healthy",
                                                            "higher(health)"});
    const std::string with = exporter::write_json(*seat.culture, &seat.verifier_sources);
    CHECK(with.find("\"label\": \"WorseHealth.hypothesis\",\n      \"max_stack\": 2,\n      "
                    "\"location\": {\n        \"line\": 28,\n        \"column\": 17\n      },\n"
                    "      \"source\": \"self.health > healthy\"") != std::string::npos);
    // Without the sources (a .cbin keeps none) the chunks have no "source".
    CHECK(with.find("\"source\": \"higher(age)\"") != std::string::npos);
    CHECK(exporter::write_json(*seat.culture).find("\"source\": \"higher(age)\"") ==
          std::string::npos);
    // A template's verifiers are the template's text; a population constraint its own.
    const auto stop =
        compiler::compile_file(CULTURE_EXAMPLES_DIR "/four_way_stop.culture", test::test_options());
    REQUIRE(stop.ok());
    const auto& chunks = stop.culture->chunks;
    for (std::size_t i = 0; i < chunks.size(); ++i) {
        if (chunks[i].label == "Emergency.fact") {
            CHECK(stop.verifier_sources[i] == "self.f and not other.f");
        }
        if (chunks[i].label == "StraightOn.hypothesis") {
            CHECK(stop.verifier_sources[i] == "self.manoeuvre == straight_on");
        }
    }
}
