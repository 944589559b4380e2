#include "culture/agents/population.h"
#include "test_cultures.h"

#include <doctest/doctest.h>

using namespace culture;

namespace {

model::Culture seat_with_population() {
    model::Culture c = test::seat_culture();
    c.population.declared = true;
    model::Distribution age;
    age.kind = model::Distribution::Kind::Uniform;
    age.low = 18;
    age.high = 95;
    model::Distribution health;
    health.kind = model::Distribution::Kind::Weighted;
    health.weights = {0, 3, 0, 1}; // only minor or serious
    c.population.features = {age, health};
    return c;
}

} // namespace

TEST_CASE("draws follow the distributions and are reproducible from the seed") {
    const model::Culture c = seat_with_population();
    base::Rng a(7), b(7);
    for (int i = 0; i < 200; ++i) {
        auto x = agents::draw_agent(c, "x", a);
        auto y = agents::draw_agent(c, "x", b);
        REQUIRE(std::holds_alternative<model::Agent>(x));
        const model::Agent& agent = std::get<model::Agent>(x);
        CHECK(agent.values == std::get<model::Agent>(y).values);
        CHECK(agent.values[0] >= 18);
        CHECK(agent.values[0] <= 95);
        CHECK((agent.values[1] == 1 || agent.values[1] == 3));
    }
}

TEST_CASE("constraints reject draws; an impossible one is an error, not a hang") {
    model::Culture c = seat_with_population();
    // require self.age > 200: never true.
    c.population.constraints.push_back(test::ChunkWriter(c)
                                           .self(0)
                                           .push(200)
                                           .op(model::Opcode::GT)
                                           .finish("population.require#1"));
    base::Rng rng(1);
    auto drawn = agents::draw_agent(c, "x", rng);
    REQUIRE(std::holds_alternative<agents::SpecError>(drawn));
    CHECK(std::get<agents::SpecError>(drawn).message.find("population.require#1") !=
          std::string::npos);
}

TEST_CASE("without a population every feature is uniform over its domain") {
    const model::Culture c = test::seat_culture();
    base::Rng rng(3);
    for (int i = 0; i < 100; ++i) {
        const model::Agent a = std::get<model::Agent>(agents::draw_agent(c, "x", rng));
        CHECK(a.values[0] >= 0);
        CHECK(a.values[0] <= 120);
        CHECK(a.values[1] >= 0);
        CHECK(a.values[1] <= 3);
    }
}

TEST_CASE("a feature with a default and no distribution draws its default") {
    model::Culture c = test::seat_culture();
    c.features[1].default_value = 3;
    base::Rng rng(5);
    for (int i = 0; i < 50; ++i) {
        const model::Agent a = std::get<model::Agent>(agents::draw_agent(c, "x", rng));
        CHECK(a.values[1] == 3);
    }
    // A declared distribution wins over the default.
    model::Culture declared = seat_with_population();
    declared.features[1].default_value = 0;
    CHECK(agents::feature_distribution(declared, 1).kind == model::Distribution::Kind::Weighted);
    CHECK(agents::feature_distribution(c, 1).kind == model::Distribution::Kind::Fixed);
    CHECK(agents::feature_distribution(c, 0).kind == model::Distribution::Kind::Uniform);
    CHECK(agents::feature_distribution(c, 0).high == 120);
}

TEST_CASE("seeds are a pure function of (run, trial, agent)") {
    CHECK(agents::agent_seed(1, 2, 3) == agents::agent_seed(1, 2, 3));
    // Neighbouring indices give unrelated seeds, and the three positions do not commute.
    CHECK(agents::agent_seed(1, 2, 3) != agents::agent_seed(1, 2, 4));
    CHECK(agents::agent_seed(1, 2, 3) != agents::agent_seed(1, 3, 2));
    CHECK(agents::agent_seed(1, 2, 3) != agents::agent_seed(2, 2, 3));
    CHECK(agents::agent_seed(0, 0, 0) != agents::agent_seed(0, 0, 1));
}

TEST_CASE("a trial's population does not depend on the order agents are drawn in") {
    const model::Culture c = seat_with_population();
    auto population = agents::draw_population(c, 20, 42, 7);
    REQUIRE(std::holds_alternative<std::vector<model::Agent>>(population));
    const auto& list = std::get<std::vector<model::Agent>>(population);
    REQUIRE(list.size() == 20);
    // Drawing agent k alone, in reverse order, gives the same agent.
    for (std::size_t k = list.size(); k-- > 0;) {
        auto alone = agents::draw_agent(c, "agent" + std::to_string(k), 42, 7, k);
        CHECK(std::get<model::Agent>(alone).values == list[k].values);
        CHECK(list[k].name == "agent" + std::to_string(k));
    }
    // Another trial or run gives another population; the same trial the same one.
    const auto again = std::get<std::vector<model::Agent>>(agents::draw_population(c, 20, 42, 7));
    const auto other = std::get<std::vector<model::Agent>>(agents::draw_population(c, 20, 42, 8));
    bool same = true, differs = false;
    for (std::size_t k = 0; k < list.size(); ++k) {
        same = same && again[k].values == list[k].values;
        differs = differs || other[k].values != list[k].values;
    }
    CHECK(same);
    CHECK(differs);
}

TEST_CASE("an impossible constraint fails the whole population with the constraint's name") {
    model::Culture c = seat_with_population();
    c.population.constraints.push_back(test::ChunkWriter(c)
                                           .self(0)
                                           .push(200)
                                           .op(model::Opcode::GT)
                                           .finish("population.require#1"));
    auto population = agents::draw_population(c, 3, 1, 0);
    REQUIRE(std::holds_alternative<agents::SpecError>(population));
    CHECK(std::get<agents::SpecError>(population).message.find("population.require#1") !=
          std::string::npos);
}
