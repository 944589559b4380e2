#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/model/serialize.h"
#include "culture/random/random_culture.h"
#include "test_cultures.h"

#include <doctest/doctest.h>
#include <filesystem>

using namespace culture;

namespace {

model::Culture rich_culture() {
    model::Culture c = test::seat_culture();
    c.source_path = "examples/seat.culture";
    c.accounting = model::Accounting::PerFeature;
    c.default_budget = 12;
    c.lines.push_back({0, {4, 5}});
    c.lines.push_back({3, {9, 1}});
    c.arguments[1].location = {7, 1};
    c.population.declared = true;
    c.population.features.resize(2);
    c.population.features[0].kind = model::Distribution::Kind::Uniform;
    c.population.features[0].low = 18;
    c.population.features[0].high = 95;
    c.population.features[1].kind = model::Distribution::Kind::Weighted;
    c.population.features[1].weights = {6, 3, 2, 1};
    c.population.constraints.push_back(c.arguments[2].hypothesis);
    // The author's words for explanations (format version 2).
    c.features[0].label = "age";
    c.features[0].unit = "year";
    c.features[0].unit_plural = "years";
    c.arguments[1].hypothesis_sentence = "I may well be older than you.";
    c.agents[0].display_name = "Belle B.";
    c.agents[1].budget = 7;
    return c;
}

model::Culture load_ok(const std::vector<std::uint8_t>& bytes) {
    auto result = model::deserialize(bytes);
    if (auto* e = std::get_if<model::LoadError>(&result)) {
        FAIL(e->message);
    }
    return std::get<model::Culture>(std::move(result));
}

} // namespace

TEST_CASE("a culture survives the .cbin round trip field by field") {
    model::Culture c = rich_culture();
    std::vector<std::uint8_t> bytes = model::serialize(c);
    REQUIRE(bytes.size() > 12);
    CHECK(std::string(bytes.begin(), bytes.begin() + 7) == "CULTBIN");
    CHECK(bytes[7] == 0);
    model::Culture back = load_ok(bytes);
    CHECK(back.name == c.name);
    CHECK(back.source_path == c.source_path);
    CHECK(back.accounting == model::Accounting::PerFeature);
    CHECK(back.default_budget == 12);
    CHECK(back.features[1].values == c.features[1].values);
    CHECK(back.features[0].cost == 2);
    CHECK(back.code == c.code);
    CHECK(back.chunks.size() == c.chunks.size());
    CHECK(back.chunks[3].label == c.chunks[3].label);
    CHECK(back.arguments[1].location.line == 7);
    CHECK(back.arguments[2].sentence == c.arguments[2].sentence);
    CHECK(back.attacks == c.attacks);
    CHECK(back.node_attacks == c.node_attacks);
    CHECK(back.agents[1].values == c.agents[1].values);
    CHECK(back.features[0].label == "age");
    CHECK(back.features[0].unit == "year");
    CHECK(back.features[0].unit_plural == "years");
    CHECK(back.features[1].label.empty());
    CHECK(back.arguments[1].hypothesis_sentence == "I may well be older than you.");
    CHECK(back.agents[0].display_name == "Belle B.");
    CHECK(back.agents[0].budget == std::nullopt);
    CHECK(back.agents[1].budget == 7);
    CHECK(back.population.features[1].weights == c.population.features[1].weights);
    CHECK(back.population.constraints == c.population.constraints);
    CHECK(model::serialize(back) == bytes);
}

TEST_CASE("random cultures round-trip byte for byte") {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
        model::Culture c = random::random_culture(seed);
        c.agents = std::get<std::vector<model::Agent>>(agents::draw_population(c, 10, seed, 0));
        auto bytes = model::serialize(c);
        CHECK(model::serialize(load_ok(bytes)) == bytes);
    }
}

TEST_CASE("every truncation of a .cbin is a LoadError: a byte offset or the checksum") {
    auto bytes = model::serialize(rich_culture());
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        std::vector<std::uint8_t> prefix(bytes.begin(), bytes.begin() + static_cast<long>(n));
        auto result = model::deserialize(prefix);
        REQUIRE(std::holds_alternative<model::LoadError>(result));
        const std::string& message = std::get<model::LoadError>(result).message;
        CHECK((message.rfind("byte ", 0) == 0 || message.rfind("checksum mismatch", 0) == 0));
    }
}

TEST_CASE("no single-bit flip of a .cbin loads: the checksum covers every byte") {
    // Without it about half of all flips loaded, some changing a verifier's constants.
    const auto bytes = model::serialize(rich_culture());
    for (std::size_t at = 0; at < bytes.size(); ++at) {
        for (int bit = 0; bit < 8; ++bit) {
            auto damaged = bytes;
            damaged[at] = static_cast<std::uint8_t>(damaged[at] ^ (1U << bit));
            auto result = model::deserialize(damaged);
            REQUIRE_MESSAGE(std::holds_alternative<model::LoadError>(result),
                            "flipping bit " << bit << " of byte " << at << " still loads");
        }
    }
}

TEST_CASE("corrupted .cbin files never crash the loader") {
    auto bytes = model::serialize(rich_culture());
    base::Rng rng(42);
    int rejected = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        auto damaged = bytes;
        int flips = 1 + static_cast<int>(rng.below(4));
        for (int i = 0; i < flips; ++i) {
            damaged[rng.below(damaged.size())] = static_cast<std::uint8_t>(rng.next());
        }
        auto result = model::deserialize(damaged);
        rejected += std::holds_alternative<model::LoadError>(result) ? 1 : 0;
    }
    CHECK(rejected > 0);
    std::vector<std::uint8_t> garbage(5000);
    for (auto& b : garbage) {
        b = static_cast<std::uint8_t>(rng.next());
    }
    CHECK(std::holds_alternative<model::LoadError>(model::deserialize(garbage)));
}

TEST_CASE("load errors say what is wrong and where") {
    auto bytes = model::serialize(rich_culture());
    auto message = [](const std::vector<std::uint8_t>& b) {
        auto r = model::deserialize(b);
        REQUIRE(std::holds_alternative<model::LoadError>(r));
        return std::get<model::LoadError>(r).message;
    };
    auto bad_magic = bytes;
    bad_magic[0] = 'X';
    CHECK(message(bad_magic) == "byte 0: bad magic (not a .cbin file)");
    auto bad_version = bytes;
    bad_version[8] = 99;
    CHECK(message(bad_version).find("format version 99") != std::string::npos);
    auto trailing = bytes;
    trailing.push_back(0);
    CHECK(message(trailing).find("checksum mismatch") != std::string::npos);
    // A chunk whose feature operand is out of range fails validate_chunk.
    model::Culture c = rich_culture();
    c.code[c.chunks[c.arguments[1].fact].offset + 1] = 7;
    CHECK(message(model::serialize(c)).find("feature 7") != std::string::npos);
    // Negative costs: the paper's tau maps into the positive integers.
    model::Culture negative = rich_culture();
    negative.arguments[1].fact_cost = -1;
    CHECK(message(model::serialize(negative)).find("'Older': negative cost") != std::string::npos);
    model::Culture huge = rich_culture();
    huge.arguments[1].fact_cost = 2000000000;
    CHECK(message(model::serialize(huge)).find("add up to more than") != std::string::npos);
    // The disclosure rule the two dialogue paths rely on.
    model::Culture peeking = rich_culture();
    peeking.arguments[2].hypothesis = peeking.arguments[2].fact; // reads other.health
    CHECK(message(model::serialize(peeking)).find("hypothesis verifier reads `other`") !=
          std::string::npos);
    model::Culture silent = rich_culture();
    silent.arguments[1].fact_discloses.clear();
    CHECK(message(model::serialize(silent)).find("fact_discloses misses") != std::string::npos);
    // Node attacks that are not the expansion of the argument attacks.
    model::Culture tampered = rich_culture();
    tampered.node_attacks.pop_back();
    CHECK(message(model::serialize(tampered)).find("not the expansion") != std::string::npos);
    // An argument naming a chunk that does not exist.
    model::Culture d = rich_culture();
    d.arguments[2].fact = 99;
    CHECK(message(model::serialize(d)).find("fact chunk 99 out of range") != std::string::npos);
}

TEST_CASE("a crafted .cbin (valid checksum) holding text no source can hold is refused") {
    auto message = [](const model::Culture& c) {
        auto r = model::deserialize(model::serialize(c));
        REQUIRE(std::holds_alternative<model::LoadError>(r));
        return std::get<model::LoadError>(r).message;
    };
    model::Culture esc = rich_culture();
    esc.arguments[1].sentence = "red \x1b[31m text";
    CHECK(message(esc).find("argument sentence: control character U+001B") != std::string::npos);
    model::Culture utf8 = rich_culture();
    utf8.agents[0].name = "bel\xffle";
    CHECK(message(utf8).find("agent name: invalid UTF-8 (byte 0xFF)") != std::string::npos);
    model::Culture c1 = rich_culture();
    c1.features[0].values.push_back("\xc2\x9b");
    CHECK(message(c1).find("control character U+009B") != std::string::npos);
    // What the lexer lets through still loads: UTF-8 text, tabs, the newline of a \n escape.
    model::Culture fine = rich_culture();
    fine.arguments[1].sentence = "caf\xc3\xa9\tline\nnext \xf0\x9f\x99\x82";
    CHECK(load_ok(model::serialize(fine)).arguments[1].sentence == fine.arguments[1].sentence);
}

TEST_CASE("save, load and looks_compiled work on files and name the path on error") {
    auto dir = std::filesystem::temp_directory_path() / "culture_runtime_serialize_test";
    std::filesystem::create_directories(dir);
    auto path = dir / "seat.cbin";
    model::Culture c = rich_culture();
    REQUIRE_FALSE(model::save(c, path).has_value());
    CHECK(model::looks_compiled(path));
    auto loaded = model::load(path);
    REQUIRE(std::holds_alternative<model::Culture>(loaded));
    CHECK(std::get<model::Culture>(loaded).name == "seat");
    auto missing = model::load(dir / "missing.cbin");
    REQUIRE(std::holds_alternative<model::LoadError>(missing));
    CHECK(std::get<model::LoadError>(missing).message.find("missing.cbin") != std::string::npos);
    CHECK_FALSE(model::looks_compiled(dir / "missing.cbin"));
    std::filesystem::remove_all(dir);
}
