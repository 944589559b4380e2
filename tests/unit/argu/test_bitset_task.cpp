#include "culture/argu/framework.h"
#include "culture/argu/task.h"
#include "culture/base/bitset.h"

#include <doctest/doctest.h>
#include <stdexcept>

using namespace culture::argu;

TEST_CASE("bitset keeps bits past its size clear") {
    Bitset b(70, true);
    REQUIRE(b.count() == 70);
    b.reset(3);
    REQUIRE_FALSE(b.test(3));
    REQUIRE(b.to_vector().size() == 69);
    b.clear();
    REQUIRE(b.none());
}

TEST_CASE("task names round-trip") {
    for (Task t : supported_tasks()) {
        REQUIRE(parse_task(task_name(t)) == t);
    }
    REQUIRE(parse_task("DS-PR") == Task{Mode::Sceptical, Semantics::Preferred});
    REQUIRE_FALSE(parse_task("DS-XX"));
    REQUIRE_FALSE(parse_task("DSPR"));
    REQUIRE_FALSE(parse_task(""));
}

TEST_CASE("framework merges duplicate attacks and rejects out-of-range ones") {
    const Attack dup[] = {{0, 1}, {0, 1}, {1, 1}};
    const Framework af(2, dup);
    REQUIRE(af.attack_count() == 2);
    REQUIRE(af.self_attacking(1));
    REQUIRE(af.attacks(0, 1));
    REQUIRE_FALSE(af.attacks(1, 0));
    const Attack bad[] = {{0, 2}};
    REQUIRE_THROWS_AS(Framework(2, bad), std::invalid_argument);
}
