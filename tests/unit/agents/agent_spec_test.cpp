#include "culture/agents/agent_spec.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;

namespace {

template <class T> std::string error_of(const agents::Parsed<T>& p) {
    const auto* e = std::get_if<agents::SpecError>(&p);
    return e ? e->message : std::string("(no error)");
}

// JSON descriptions over the culture's own agents, as `culture play --agents` reads them.
agents::Parsed<std::vector<model::Agent>> json_agents(const model::Culture& c,
                                                      std::string_view text) {
    return agents::parse_agents_json(c, text, c.agents);
}

} // namespace

TEST_CASE("feature values are read as a person writes them") {
    const model::Culture c = test::seat_culture();
    CHECK(std::get<model::Value>(agents::parse_value(c, 0, "60")) == 60);
    CHECK(std::get<model::Value>(agents::parse_value(c, 1, "serious")) == 3);
    CHECK(error_of(agents::parse_value(c, 0, "121")) ==
          "'121' is not a value of feature age (expected int 0..120)");
    CHECK(error_of(agents::parse_value(c, 0, "old")).find("int 0..120") != std::string::npos);
    CHECK(error_of(agents::parse_value(c, 1, "dying")) ==
          "'dying' is not a value of feature health (expected one of healthy, minor, chronic, "
          "serious)");
}

TEST_CASE("an agent on one line: a name of the pool, or name:feature=value,...") {
    const model::Culture c = test::seat_culture();
    auto belle = agents::parse_agent_spec(c, "belle", c.agents);
    REQUIRE(std::holds_alternative<model::Agent>(belle));
    CHECK(std::get<model::Agent>(belle).values == std::vector<model::Value>{60, 1});

    auto dora = agents::parse_agent_spec(c, "dora:age=70,health=chronic", c.agents);
    REQUIRE(std::holds_alternative<model::Agent>(dora));
    CHECK(std::get<model::Agent>(dora).name == "dora");
    CHECK(std::get<model::Agent>(dora).values == std::vector<model::Value>{70, 2});

    // A name of the pool with some values changed keeps the others.
    auto older = agents::parse_agent_spec(c, "belle:age=80", c.agents);
    REQUIRE(std::holds_alternative<model::Agent>(older));
    CHECK(std::get<model::Agent>(older).values == std::vector<model::Value>{80, 1});
}

TEST_CASE("bad agent descriptions name what is wrong and the choices") {
    const model::Culture c = test::seat_culture();
    CHECK(error_of(agents::parse_agent_spec(c, "nobody", c.agents)) ==
          "unknown agent 'nobody' (agents: belle, cadence)");
    CHECK(error_of(agents::parse_agent_spec(c, "x:height=3,age=2", c.agents)) ==
          "agent x: unknown feature 'height' (features: age, health)");
    CHECK(error_of(agents::parse_agent_spec(c, "x:age=20", c.agents)) ==
          "agent x: missing value for health (one of healthy, minor, chronic, serious)");
    CHECK(error_of(agents::parse_agent_spec(c, "x:age", c.agents)) ==
          "agent x: expected feature=value, got 'age'");
    CHECK(error_of(agents::parse_agent_spec(c, "1x:age=3,health=minor", c.agents))
              .find("not a valid agent name") != std::string::npos);
}

TEST_CASE("JSON descriptions, as an object or an array") {
    const model::Culture c = test::seat_culture();
    auto object = json_agents(
        c,
        R"({"dora": {"age": 70, "health": "chronic"}, "eve": {"age": 20, "health": "healthy"}})");
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(object));
    const auto& list = std::get<std::vector<model::Agent>>(object);
    REQUIRE(list.size() == 2);
    CHECK(list[0].name == "dora");
    CHECK(list[1].values == std::vector<model::Value>{20, 0});

    auto array = json_agents(c, R"([{"name": "fay", "age": 5, "health": "serious"}])");
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(array));
    CHECK(std::get<std::vector<model::Agent>>(array)[0].values == std::vector<model::Value>{5, 3});

    CHECK(error_of(json_agents(c, "{")) == "not valid JSON");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 500, "health": "minor"}})")) ==
          "agent g: '500' is not a value of feature age (expected int 0..120)");
    CHECK(error_of(json_agents(c, R"([{"age": 5}])")) ==
          "element 0: expected an object with a \"name\" string");
    CHECK(error_of(json_agents(c, R"({"g": {"age": [1], "health": "minor"}})"))
              .find("takes a JSON integer, not [1]") != std::string::npos);
}

TEST_CASE("a feature an agent does not give takes its default, everywhere an agent is made") {
    model::Culture c = test::seat_culture();
    c.features[1].default_value = 2; // health defaults to chronic
    // Inline spec (culture play --pro, the REPL's `agent`).
    auto inline_agent = agents::parse_agent_spec(c, "dora:age=70", c.agents);
    REQUIRE(std::holds_alternative<model::Agent>(inline_agent));
    CHECK(std::get<model::Agent>(inline_agent).values == std::vector<model::Value>{70, 2});
    // A given value wins over the default.
    auto given = agents::parse_agent_spec(c, "dora:age=70,health=minor", c.agents);
    CHECK(std::get<model::Agent>(given).values == std::vector<model::Value>{70, 1});
    // JSON files.
    auto json = json_agents(c, R"({"eve": {"age": 20}})");
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(json));
    CHECK(std::get<std::vector<model::Agent>>(json)[0].values == std::vector<model::Value>{20, 2});
    // A feature without a default must still be given.
    CHECK(error_of(json_agents(c, R"({"eve": {"health": "minor"}})")) ==
          "agent eve: missing value for age (int 0..120)");
    // An existing agent changed inline keeps its own value, not the default.
    auto belle = agents::parse_agent_spec(c, "belle:age=61", c.agents);
    CHECK(std::get<model::Agent>(belle).values == std::vector<model::Value>{61, 1});
}

TEST_CASE("JSON values have the feature's type: \"30\" is not an int, 1 is not a bool") {
    model::Culture c = test::seat_culture();
    CHECK(error_of(json_agents(c, R"({"g": {"age": "30", "health": "minor"}})")) ==
          "agent g: feature age takes a JSON integer, not \"30\"");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 30.5, "health": "minor"}})")) ==
          "agent g: feature age takes a JSON integer, not 30.5");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 30, "health": 2}})")) ==
          "agent g: feature health takes a value name as a JSON string, not 2");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 30, "height": 2}})")) ==
          "agent g: unknown feature 'height' (features: age, health)");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 18446744073709551615, "health": "minor"}})"))
              .find("is not a value of feature age") != std::string::npos);
}

TEST_CASE("a key or an agent given twice in JSON is an error, not the last one silently") {
    model::Culture c = test::seat_culture();
    CHECK(error_of(json_agents(c, R"({"g": {"age": 30, "age": 31, "health": "minor"}})")) ==
          "key \"age\" given twice (in g)");
    CHECK(error_of(json_agents(c, R"({"g": {"age": 30, "health": "minor"}, "g": {"age": 1}})")) ==
          "agent g is described twice");
    CHECK(error_of(json_agents(c, R"([{"name": "g", "age": 3, "health": "minor"},
                                      {"name": "g", "age": 4, "health": "minor"}])")) ==
          "element 1: agent g is described twice");
    CHECK(error_of(json_agents(c, R"([{"name": "g", "age": 3, "age": 4, "health": "minor"}])")) ==
          "key \"age\" given twice (in an element)");
}

TEST_CASE("a feature given twice inline is refused, as E043 in the language") {
    const model::Culture c = test::seat_culture();
    CHECK(error_of(agents::parse_agent_spec(c, "x:age=60,age=61,health=minor", c.agents)) ==
          "agent x: feature age assigned twice ('age=60' and 'age=61')");
    CHECK(error_of(agents::parse_agent_spec(c, "belle:age=60,age=61", c.agents)) ==
          "agent belle: feature age assigned twice ('age=60' and 'age=61')");
}

TEST_CASE("one rule: a description naming an existing agent changes it, inline or in JSON") {
    model::Culture c = test::seat_culture();
    c.agents[0].display_name = "Belle";
    c.agents[0].budget = 7;
    // JSON: the given feature replaces belle's, the rest of belle is kept.
    auto json = json_agents(c, R"({"belle": {"age": 30}})");
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(json));
    const model::Agent& from_json = std::get<std::vector<model::Agent>>(json).at(0);
    CHECK(from_json.values == std::vector<model::Value>{30, 1});
    CHECK(from_json.display_name == "Belle");
    CHECK(from_json.budget == 7);
    // Inline: the same agent.
    auto inline_agent = agents::parse_agent_spec(c, "belle:age=30", c.agents);
    REQUIRE(std::holds_alternative<model::Agent>(inline_agent));
    CHECK(std::get<model::Agent>(inline_agent).values == from_json.values);
    CHECK(std::get<model::Agent>(inline_agent).budget == 7);
    // Put into the pool, it takes belle's place: one belle, listed once.
    std::vector<model::Agent> pool = c.agents;
    agents::define_agent(pool, from_json);
    REQUIRE(pool.size() == 2);
    CHECK(pool[0].values == std::vector<model::Value>{30, 1});
    CHECK(error_of(agents::find_agent(pool, "nobody")) ==
          "unknown agent 'nobody' (agents: belle, cadence)");
}

TEST_CASE("user text echoed in errors never carries control characters to the terminal") {
    const model::Culture c = test::seat_culture();
    auto clean = [](const std::string& message) {
        return message.find('\x1b') == std::string::npos &&
               message.find('\x07') == std::string::npos;
    };
    // A JSON \u001b escape decodes to ESC: in an agent name, a feature key or a value.
    const std::string name = error_of(json_agents(c, R"({"e\u001b[2J": {"age": 5}})"));
    CHECK(name.find("'e?[2J' is not a valid agent name") != std::string::npos);
    CHECK(clean(name));
    const std::string key = error_of(json_agents(c, R"({"g": {"a\u001bge": 5}})"));
    CHECK(key.find("unknown feature 'a?ge'") != std::string::npos);
    CHECK(clean(key));
    const std::string value =
        error_of(json_agents(c, R"({"g": {"age": 5, "health": "\u0007bad"}})"));
    CHECK(value.find("'?bad' is not a value of feature health") != std::string::npos);
    CHECK(clean(value));
    const std::string twice = error_of(json_agents(c, R"({"x\u001b": {}, "x\u001b": {}})"));
    CHECK(twice == "agent x? is described twice");
    // Inline descriptions (--pro / --opp) too.
    const std::string inline_name =
        error_of(agents::parse_agent_spec(c, "x\x1b[31m:age=3,health=minor", c.agents));
    CHECK(inline_name.find("'x?[31m' is not a valid agent name") != std::string::npos);
    CHECK(clean(inline_name));
}
