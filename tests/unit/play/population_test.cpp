#include "culture/repl/population.h"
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
        auto x = repl::draw_agent(c, "x", a);
        auto y = repl::draw_agent(c, "x", b);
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
                                           .finish("population.require#0"));
    base::Rng rng(1);
    auto drawn = repl::draw_agent(c, "x", rng);
    REQUIRE(std::holds_alternative<repl::SpecError>(drawn));
    CHECK(std::get<repl::SpecError>(drawn).message.find("population.require#0") !=
          std::string::npos);
}

TEST_CASE("without a population every feature is uniform over its domain") {
    const model::Culture c = test::seat_culture();
    base::Rng rng(3);
    for (int i = 0; i < 100; ++i) {
        const model::Agent a = std::get<model::Agent>(repl::draw_agent(c, "x", rng));
        CHECK(a.values[0] >= 0);
        CHECK(a.values[0] <= 120);
        CHECK(a.values[1] >= 0);
        CHECK(a.values[1] <= 3);
    }
}
