// Scenario files (scenario_file.h): the shipped ones read and draw; a mistake is refused at its
// line and column; draws depend on the trial seed only (fleets from the Scenario stream, arrivals
// from the Spawn stream); a study keys its scenario by content and writes trajectories in trial
// order whatever the threads.

#include "culture/base/seeds.h"
#include "culture/compiler/compile.h"
#include "culture/results/store.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/obstacle.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/study.h"
#include "culture/sim/trajectories.h"
#include "culture/sim/trial.h"

#include <cmath>
#include <doctest/doctest.h>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace culture;

namespace {

std::string shipped(const std::string& name) {
    return std::string(CULTURE_SCENARIOS_DIR) + "/" + name + ".toml";
}

// The error a text gives, as "LINE:COLUMN: WHAT".
std::string error_of(const std::string& text) {
    try {
        (void)sim::parse_scenario(text, "bad.toml");
    } catch (const sim::ScenarioError& e) {
        CHECK(std::string(e.what()).starts_with("bad.toml:"));
        return std::to_string(e.line) + ":" + std::to_string(e.column) + ": " + e.what_;
    }
    return "no error";
}

const std::string kWater = "[water]\nx = [0.0, 5000.0]\ny = [0.0, 5000.0]\n";
const std::string kFleet =
    "[[fleet]]\nname = \"a\"\nstart = [100.0, 2500.0]\ngoal = [4900.0, 2500.0]\n";

} // namespace

TEST_CASE("every shipped scenario reads and draws inside its water") {
    for (const char* name : {"parade", "crossing", "overtaking", "intersection", "open_water"}) {
        INFO(name);
        const sim::ScenarioSpec spec = sim::load_scenario(shipped(name));
        CHECK(spec.name == name);
        CHECK_FALSE(spec.title.empty());
        const sim::Scenario s = sim::draw_scenario(spec, base::trial_seed(1, 0));
        REQUIRE(s.boats.size() >= 8);
        for (const sim::BoatPlan& b : s.boats) {
            for (const Eigen::Vector2d& p : {b.start, b.goal}) {
                CHECK(p.x() >= s.water.min.x());
                CHECK(p.x() <= s.water.max.x());
                CHECK(p.y() >= s.water.min.y());
                CHECK(p.y() <= s.water.max.y());
                CHECK(sim::obstacle_at(s.water, p) < 0);
            }
            CHECK(b.fleet < s.fleet_names.size());
        }
    }
    CHECK(sim::load_scenario(shipped("parade")).rules == sim::RoadRules::Paper);
    CHECK(sim::load_scenario(shipped("crossing")).rules == sim::RoadRules::Colregs);
    CHECK(sim::load_scenario(shipped("intersection")).water.obstacles.size() == 4);
}

TEST_CASE("the format's example in sim/README.md is a scenario that reads and draws") {
    std::ifstream in(std::string(CULTURE_SCENARIOS_DIR) + "/../README.md");
    std::stringstream text;
    text << in.rdbuf();
    const std::string readme = text.str();
    const std::size_t begin = readme.find("```toml\n");
    REQUIRE(begin != std::string::npos);
    const std::size_t end = readme.find("```", begin + 8);
    REQUIRE(end != std::string::npos);
    const sim::ScenarioSpec spec =
        sim::parse_scenario(readme.substr(begin + 8, end - begin - 8), "README.toml");
    CHECK(spec.name == "crossing");
    CHECK(spec.water.obstacles.size() == 1);
    CHECK(spec.fleets.size() == 1);
    CHECK(spec.arrivals.max == 20);
    CHECK(sim::draw_scenario(spec, base::trial_seed(1, 0)).boats.size() > 6);
}

TEST_CASE("a scenario's draws: the trial seed decides every one, arrivals by their own stream") {
    const sim::ScenarioSpec spec = sim::load_scenario(shipped("open_water"));
    const sim::Scenario a = sim::draw_scenario(spec, base::trial_seed(1, 0));
    const sim::Scenario b = sim::draw_scenario(spec, base::trial_seed(1, 0));
    const sim::Scenario c = sim::draw_scenario(spec, base::trial_seed(1, 1));
    REQUIRE(a.boats.size() == b.boats.size());
    for (std::size_t i = 0; i < a.boats.size(); ++i) {
        CHECK(a.boats[i].start == b.boats[i].start);
        CHECK(a.boats[i].depart == b.boats[i].depart);
    }
    CHECK(a.boats[0].start != c.boats[0].start);
    // Poisson: departures ascend within `until`, speeds within the range, never more than `max`.
    CHECK(a.boats.size() <= spec.arrivals.max);
    for (std::size_t i = 1; i < a.boats.size(); ++i) {
        CHECK(a.boats[i].depart > a.boats[i - 1].depart);
        CHECK(a.boats[i].depart < spec.arrivals.until);
        CHECK(a.boats[i].speed >= spec.arrivals.speed_min);
        CHECK(a.boats[i].speed <= spec.arrivals.speed_max);
    }
    // Arrivals do not move the fleets' draws: a fleet's boats are the same with or without them.
    sim::ScenarioSpec mixed = sim::load_scenario(shipped("crossing"));
    const sim::Scenario plain = sim::draw_scenario(mixed, base::trial_seed(3, 2));
    mixed.arrivals = spec.arrivals;
    const sim::Scenario with = sim::draw_scenario(mixed, base::trial_seed(3, 2));
    REQUIRE(with.boats.size() > plain.boats.size());
    for (std::size_t i = 0; i < plain.boats.size(); ++i) {
        CHECK(with.boats[i].start == plain.boats[i].start);
        CHECK(with.boats[i].goal == plain.boats[i].goal);
    }
    // The content hash: the same for the same content, another for one value changed; the
    // name and title are not part of it.
    sim::ScenarioSpec renamed = spec;
    renamed.name = "elsewhere";
    renamed.title = "elsewhere";
    CHECK(sim::scenario_hash(renamed) == sim::scenario_hash(spec));
    renamed.arrivals.rate *= 2;
    CHECK(sim::scenario_hash(renamed) != sim::scenario_hash(spec));
}

TEST_CASE("a scenario file with an error is refused at its line and column") {
    CHECK(error_of(kWater + kFleet) == "no error");
    // TOML syntax.
    CHECK(error_of(kWater + "[[fleet]]\nname = \"a\nstart = [1, 2]\n")
              .starts_with("5:10: Error while parsing string"));
    // An unknown key (a misspelt one), in its table.
    CHECK(error_of(kWater + kFleet + "spred = [0.0, 1.0]\n") ==
          "8:1: unknown key `spred` in [[fleet]] (known: name, count, start, step, start_spread, "
          "goal, goal_step, goal_spread, speed, depart, depart_step)");
    // Wrong types and ranges, at the value.
    CHECK(error_of(kWater + kFleet + "count = \"eight\"\n") ==
          "8:9: `count` must be a whole number");
    CHECK(
        error_of(kWater + kFleet + "count = 0\n").starts_with("8:9: `count` = 0 is out of range"));
    CHECK(error_of(kWater + kFleet + "speed = 500\n").starts_with("8:9: `speed` = 500 is out of"));
    // Above the vessels' top speed (full thrust against the water: 32.7 m/s) a speed would be
    // silently that.
    CHECK(error_of(kWater + kFleet + "speed = 32.7\n") == "no error");
    CHECK(error_of(kWater + kFleet + "speed = 40\n") ==
          "8:9: `speed` = 40 m/s is more than the vessels' top speed, 32.7 m/s (full thrust "
          "against the water's resistance; sim/README.md, Model and constants)");
    CHECK(error_of(kWater + kFleet + "step = [1.0]\n") ==
          "8:8: `step` must be a point [x, y] in metres");
    CHECK(error_of("rules = \"sail\"\n" + kWater + kFleet).starts_with("1:9: `rules` = \"sail\""));
    // Geometry: a start outside the water, a vessel whose spread reaches an obstacle.
    CHECK(error_of(kWater + "[[fleet]]\nstart = [-10.0, 2500.0]\ngoal = [4900.0, 2500.0]\n") ==
          "5:9: fleet `fleet 1`: vessel 0's start (-10.0, 2500.0) is outside the water (0..5000 "
          "x 0..5000 m)");
    const std::string island = "[[water.obstacle]]\nname = \"rock\"\npoints = [[2000.0, 2000.0], "
                               "[3000.0, 2000.0], [2500.0, 3000.0]]\n";
    CHECK(error_of(kWater + island +
                   "[[fleet]]\nstart = [100.0, 2500.0]\ngoal = [2500.0, 2400.0]\n") ==
          "9:8: fleet `fleet 1`: vessel 0's goal (2500.0, 2400.0) is inside obstacle `rock`");
    CHECK(error_of(kWater + "[[water.obstacle]]\npoints = [[0.0, 0.0], [1.0, 1.0]]\n" + kFleet)
              .starts_with("5:10: `points` must be an array of 3 to 1000 points"));
    CHECK(error_of(kWater + "[[water.obstacle]]\npoints = [[0, 0], [10, 10], [10, 0], [0, 20]]\n" +
                   kFleet) == "5:10: obstacle `obstacle 1` crosses itself (edges 1 and 3)");
    // An obstacle that misses the water (here: kilometres for metres, 5 km east of it).
    CHECK(error_of(kWater +
                   "[[water.obstacle]]\npoints = [[10000, 0], [11000, 0], [11000, 1000]]\n" +
                   kFleet) ==
          "5:10: obstacle `obstacle 1` lies outside the water (0..5000 x 0..5000 m)");
    CHECK(error_of(kWater +
                   "[[water.obstacle]]\npoints = [[4900, -100], [6000, -100], [6000, 100]]\n" +
                   kFleet) == "no error"); // a corner in the water
    // A section that must repeat, written once: named as the file writes it.
    CHECK(error_of(kWater + "[water.obstacle]\npoints = [[1, 1], [2, 1], [2, 2]]\n" + kFleet) ==
          "4:1: `obstacle` must be an array of tables ([[water.obstacle]])");
    // A bow tie crosses itself, though its signed area is zero.
    CHECK(error_of(kWater + "[[water.obstacle]]\npoints = [[0, 0], [10, 10], [10, 0], [0, 10]]\n" +
                   kFleet) == "5:10: obstacle `obstacle 1` crosses itself (edges 1 and 3)");
    // A spread is a half-width.
    CHECK(error_of(kWater + kFleet + "start_spread = [0.0, -50.0]\n") ==
          "8:16: `start_spread` = [0, -50]: a spread is the half-width in x and in y, at least 0");
    // Starts on top of each other as the run begins (the shipped scenarios pass, above), or on
    // the goal.
    CHECK(error_of(kWater + kFleet + "count = 2\nstart_spread = [0.0, 4.0]\n") ==
          "6:9: fleet `a`: vessels 0 and 1 may start within 10 m of each other less than 5 s "
          "apart (a collision as they leave): move the starts (`step`) or the departures "
          "(`depart_step`) apart");
    CHECK(error_of(kWater + kFleet + "count = 2\nstep = [0.0, 29.5]\nstart_spread = [0.0, 10.0]\n")
              .starts_with("6:9: fleet `a`: vessels 0 and 1 may start within 10 m"));
    CHECK(error_of(kWater + kFleet +
                   "count = 2\nstep = [0.0, 30.0]\nstart_spread = [0.0, 10.0]\n") == "no error");
    CHECK(error_of(kWater + kFleet + "count = 2\ndepart_step = 4.9\n")
              .starts_with("6:9: fleet `a`: vessels 0 and 1 may start"));
    CHECK(error_of(kWater + kFleet + "count = 2\ndepart_step = 5.0\n") == "no error");
    CHECK(error_of(kWater + kFleet + kFleet.substr(0, 10) +
                   "name = \"b\"\nstart = [105.0, 2500.0]\n" + "goal = [4900.0, 2000.0]\n") ==
          "10:9: fleet `a`'s vessel 0 and fleet `b`'s vessel 0 may start within 10 m of each "
          "other less than 5 s apart (a collision as they leave): move the starts (`step`) or the "
          "departures (`depart_step`) apart");
    CHECK(error_of(kWater + "[[fleet]]\nstart = [100.0, 2500.0]\ngoal = [150.0, 2550.0]\n") ==
          "5:9: fleet `fleet 1`: vessel 0 may start within 100 m of its goal (it would arrive at "
          "once)");
    // Names are one line of text.
    CHECK(error_of("title = \"a\\u001bb\"\n" + kWater + kFleet) ==
          "1:9: `title` has a control character U+001B");
    // Missing parts, at the table that lacks them.
    CHECK(error_of(kFleet) == "1:1: the scenario needs a [water] table (x = [west, east], y = "
                              "[south, north])");
    CHECK(error_of(kWater + "[[fleet]]\nname = \"a\"\n") == "4:1: [[fleet]] needs `start`");
    CHECK(error_of(kWater) == "1:1: the scenario has no vessels: give a [[fleet]] or [arrivals]");
    // Arrivals: an unknown edge, an edge twice, too many vessels.
    const std::string arrivals = "[arrivals]\nrate = 0.1\nuntil = 100\n";
    CHECK(error_of(kWater + arrivals + "edges = [\"up\"]\n") ==
          "7:10: an edge is one of \"west\", \"east\", \"south\", \"north\"");
    CHECK(error_of(kWater + arrivals + "edges = [\"west\"]\nspeed = [30.0, 20.0]\n") ==
          "8:9: `speed` = [30, 20]: the range is [low, high]");
    CHECK(error_of(kWater + arrivals + "edges = [\"west\"]\nspeed = [20.0, 35.0]\n")
              .starts_with("8:16: `speed` = 35 m/s is more than the vessels' top speed"));
    CHECK(error_of(kWater + arrivals + "edges = [\"west\", \"west\"]\n") ==
          "7:18: edge \"west\" is listed twice");
    CHECK(error_of(kWater + kFleet + "count = 200\n" + arrivals + "edges = [\"west\"]\nmax = 100\n")
              .starts_with("9:1: fleets (200) and at most `max` = 100 arrivals exceed 256"));
}

// Found by tests/fuzz/fuzz_scenario or by hand while fuzzing it (tests/fuzz/FINDINGS.md): each
// was a crash, undefined behaviour, a run away or a broken promise of the reader.
TEST_CASE("what the scenario fuzzer found is refused at its place, or kept") {
    // toml++ 3.3.0 reached __builtin_unreachable on a non-ASCII character where it looked for
    // whitespace (UBSan; sim/CMakeLists.txt patches the headers): now its parse error.
    CHECK(error_of(kWater + kFleet + "speed = 3.\xd0\x9b\n") ==
          "8:11: Error while parsing floating-point: expected decimal digit, saw '\xd0\x9b'");
    CHECK(error_of("s = \"\"\"\\\n\xc2\xa7\"\"\"\n" + kWater + kFleet)
              .starts_with("1:1: unknown key `s`"));
    CHECK(error_of("\xcc\xaa").starts_with("1:1: Error while parsing"));
    // A dotted key 100,000 parts deep overflowed the stack in toml++'s recursion.
    std::string deep = "a";
    for (int k = 0; k < 100000; ++k) {
        deep += ".a";
    }
    CHECK(error_of(deep + " = 1\n" + kWater + kFleet) ==
          "1:16: a dotted key or table name of more than 8 parts");
    CHECK(error_of("[" + deep + "]\n").starts_with("1:17: a dotted key"));
    // ...but dots in strings, comments and numbers are not keys.
    CHECK(error_of("title = \"a.b.c.d.e.f.g.h.i.j\" # k.l.m.n.o.p.q.r.s\n" + kWater + kFleet) ==
          "no error");
    CHECK(error_of("\"a\".\"b\".c.d.e.f.g.h = 1\n").starts_with("1:1: unknown key `a`"));
    CHECK(error_of("\"a\".\"b\".c.d.e.f.g.h.i = 1\n") ==
          "1:20: a dotted key or table name of more than 8 parts");
    // Arrays and inline tables nest at most 8 deep (toml++ allowed 256).
    CHECK(error_of("a = " + std::string(100, '[') + std::string(100, ']') + "\n")
              .starts_with("1:13: Error while parsing value: exceeded maximum nested value depth"));
    // The file: at most 1 MiB.
    CHECK(error_of(kWater + kFleet + "#" + std::string(sim::kMaxScenarioBytes, 'x') + "\n") ==
          "1:1: the scenario is larger than 1048576 bytes");
    // Obstacles: 2,000 points in all (each boat measures every edge at every step: 300 islands
    // of 1,000 points ran for minutes per trial).
    std::string islands;
    for (int o = 0; o < 3; ++o) {
        islands += "[[water.obstacle]]\npoints = [";
        for (int k = 0; k < 700; ++k) {
            const double a = 2 * 3.141592653589793 * k / 700;
            islands += fmt::format("[{:.3f}, {:.3f}], ", 1000 + 1500 * o + 300 * std::cos(a),
                                   1000 + 300 * std::sin(a));
        }
        islands += "]\n";
    }
    CHECK(error_of(kWater + islands + kFleet) ==
          "8:1: the obstacles have more than 2000 points in all (every boat measures every edge "
          "at every step)");
    // Water beyond 1,000 km, departures after the longest run (6000 s) never sail.
    CHECK(error_of("[water]\nx = [-1e7, 1e7]\ny = [0.0, 5000.0]\n" + kFleet) ==
          "2:6: `x` = -10000000 is out of range: give -1000000..1000000");
    CHECK(error_of(kWater + kFleet + "depart = 1e7\n").starts_with("8:10: `depart` = 10000000 is"));
    CHECK(error_of(kWater + kFleet + "count = 11\ndepart_step = 600.0\n") == "no error");
    CHECK(error_of(kWater + kFleet + "count = 12\ndepart_step = 600.0\n") ==
          "9:15: fleet `a`: vessel 11 departs at 6600 s, after the longest run (6000 s)");
    CHECK(error_of(kWater + "[arrivals]\nrate = 100\nuntil = 1e9\nedges = [\"west\"]\n")
              .starts_with("6:9: `until` = 1000000000 is out of range: give 1..6000"));
    // A start's spread whose ends are clear but whose middle is in an obstacle: a boat was
    // placed inside the rock (the fuzzer's check of the draws).
    CHECK(error_of(kWater +
                   "[[water.obstacle]]\nname = \"rock\"\npoints = [[2400.0, 2400.0], [2600.0, "
                   "2400.0], [2500.0, 2600.0]]\n[[fleet]]\nstart = [2500.0, 2500.0]\n"
                   "start_spread = [0.0, 1000.0]\ngoal = [4900.0, 2500.0]\n") ==
          "8:9: fleet `fleet 1`: vessel 0's start may fall inside obstacle `rock`: its spread "
          "from (2500.0, 1500.0) to (2500.0, 3500.0) crosses it");
}

TEST_CASE("the water goes into a study's store as text and comes back exactly") {
    for (const char* name : {"parade", "intersection", "open_water"}) {
        INFO(name);
        const sim::Water w = sim::load_scenario(shipped(name)).water;
        const sim::Water back = sim::water_from_text(sim::water_text(w));
        CHECK(back.min == w.min);
        CHECK(back.max == w.max);
        REQUIRE(back.obstacles.size() == w.obstacles.size());
        for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
            CHECK(back.obstacles[k].name == w.obstacles[k].name);
            CHECK(back.obstacles[k].points == w.obstacles[k].points);
        }
    }
    CHECK(sim::water_text(sim::load_scenario(shipped("open_water")).water) ==
          "water 0 0 10000 10000\nobstacle\tisland\t4400 4200 5300 4000 5900 4700 5600 5700 4700 "
          "5900 4100 5200\n");
    // A damaged fact is refused (the report turns it into a StoreError), never half read.
    for (const char* bad :
         {"", "water 0 0 10 10", "water 0 0 10\n", "water 10 0 0 10\n", "water 0 0 10 nan\n",
          "water 0 0 10 10\nobstacle\tx\t1 2 3 4\n", "water 0 0 10 10\nobstacle\tx\t1 2 3 4 5\n",
          "water 0 0 10 10\nisland\t1 2 3 4 5 6\n", "water 0 0 10 10\nobstacle\tx\t1 2  3 4 5 6\n",
          "water 0 0 10 10\nobstacle\tx\t1 2 3 4 5 6 \n", "water  0 0 10 10\n"}) {
        INFO(bad);
        CHECK_THROWS_AS(sim::water_from_text(bad), std::invalid_argument);
    }
}

// The water's edges are not a field: only the goals keep a boat on the water. Every shipped
// scenario keeps every boat on it, in every run of a few trials (sim::boats_off_water, which
// `culture sim` prints per run).
TEST_CASE("the shipped scenarios keep every boat on the water") {
    auto out = compiler::compile_file(std::string(CULTURE_EXAMPLES_DIR) + "/boat.culture");
    REQUIRE(out.culture.has_value());
    const sim::Negotiator negotiator(*out.culture, "defensive", 30);
    auto workspace = std::make_unique<sim::TrialWorkspace>();
    for (const char* name : {"parade", "crossing", "overtaking", "intersection", "open_water"}) {
        const sim::ScenarioSpec spec = sim::load_scenario(shipped(name));
        for (std::uint64_t trial = 0; trial < 3; ++trial) {
            INFO(name << " trial " << trial);
            const std::uint64_t seed = base::trial_seed(1, trial);
            const sim::Scenario s = sim::draw_scenario(spec, seed);
            const auto boats =
                negotiator.draw_boats(seed, static_cast<std::uint32_t>(s.boats.size()));
            sim::Negotiator::Worker worker(negotiator.context());
            const sim::Verdicts verdicts = negotiator.negotiate(boats, seed, worker);
            (void)sim::evaluate_trial(s, verdicts, sim::SimParams{}, *workspace);
            for (const sim::RunRecord& run : workspace->runs) {
                CHECK(sim::boats_off_water(run, s.water) == 0);
            }
        }
    }
    // ...and the count sees a boat that did leave: one path sample past the east edge.
    sim::RunRecord run = workspace->runs[0];
    const sim::Water water = sim::load_scenario(shipped("open_water")).water;
    REQUIRE(run.boats.size() >= 2);
    CHECK(sim::boats_off_water(run, water) == 0);
    run.boats[1].path.push_back({10001.0F, 500.0F, 0.0F, 20.0F});
    CHECK(sim::boats_off_water(run, water) == 1);
}

TEST_CASE("a study keys its scenario by content and writes trajectories in trial order") {
    auto out = compiler::compile_file(std::string(CULTURE_EXAMPLES_DIR) + "/boat.culture");
    REQUIRE(out.culture.has_value());
    sim::StudyOptions o;
    o.culture_label = "boat.culture";
    o.scenario = sim::load_scenario(shipped("crossing"));
    o.scenario_label = "crossing.toml";
    o.trials = 3;
    o.strategies = {"defensive"};
    o.privacy_dialogues = 0;
    o.step_limit = 4000;
    const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                       ("culture-sim-scenario-" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
    study::RunControl control;
    control.quiet = true;
    auto read = [](const std::filesystem::path& p) {
        std::ifstream in(p);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    std::string csv[2];
    for (unsigned threads : {1U, 3U}) {
        control.threads = threads;
        control.out = root / ("t" + std::to_string(threads));
        sim::TrajectoryFile file(root / ("t" + std::to_string(threads) + ".csv"));
        o.trajectories = &file;
        sim::run_study(*out.culture, o, control);
        file.commit();
        csv[threads == 1 ? 0 : 1] = read(file.target());
    }
    CHECK(csv[0] == csv[1]);
    CHECK(csv[0].starts_with(sim::kTrajectoryHeader));
    CHECK(csv[0].find("\ndefensive,2,objective,6,northbound,") != std::string::npos);
    // Rows of trial 0 come before trial 1's.
    CHECK(csv[0].find("\ndefensive,0,") < csv[0].find("\ndefensive,1,"));
    CHECK(std::filesystem::directory_iterator(root) != std::filesystem::directory_iterator());
    for (const auto& e : std::filesystem::directory_iterator(root)) {
        CHECK(e.path().string().find(".spool-") == std::string::npos); // nothing left behind
    }
    const results::Store store = results::Store::open(root / "t1");
    CHECK(store.require("scenario_digest").value.size() == 16);
    CHECK(store.fact("scenario_name") == "crossing");
    // Resumed with another scenario: refused, naming it.
    o.trajectories = nullptr;
    o.scenario = sim::load_scenario(shipped("overtaking"));
    control.resume = true;
    control.out = root / "t1";
    CHECK_THROWS_WITH_AS(sim::run_study(*out.culture, o, control),
                         doctest::Contains("scenario_digest"), results::StoreError);
    // An uncommitted trajectory file leaves no file behind.
    {
        sim::TrajectoryFile file(root / "dropped.csv");
        file.add(0, "x\n");
    }
    CHECK_FALSE(std::filesystem::exists(root / "dropped.csv"));
    std::filesystem::remove_all(root);
}

TEST_CASE("trajectory rows: SI units from the boat's departure, a fleet's name quoted for CSV") {
    const sim::ScenarioSpec spec = sim::parse_scenario(
        kWater + "[[fleet]]\nname = 'north, \"fast\"'\nstart = [100.0, 2500.0]\n"
                 "goal = [900.0, 2500.0]\ndepart = 2.0\n",
        "one.toml");
    const sim::Scenario s = sim::draw_scenario(spec, 1);
    const sim::SimParams params;
    auto ws = std::make_unique<sim::TrialWorkspace>();
    (void)sim::evaluate_trial(s, {}, params, *ws);
    std::string rows;
    sim::append_trajectories(rows, ws->runs, s, params.run, "defensive", 4);
    // The first sample at its departure (2 s), at rest at its start; then every 0.5 s.
    CHECK(rows.starts_with("defensive,4,nominal,0,\"north, \"\"fast\"\"\",2.00,100.00,2500.00,"
                           "0.0000,0.00\ndefensive,4,nominal,0,\"north, \"\"fast\"\"\",2.50,"));
    CHECK(ws->runs[0].arrived == 1);
}

TEST_CASE("a boat whose goal is dead behind an island goes round it and arrives") {
    // Without the kept side, the push along the outline flipped with the boat's heading where the
    // goal is dead behind, and the boat circled there until the step limit (open_water, seed 1).
    for (const char* island : {"[[4500.0, 4500.0], [5500.0, 4500.0], [5500.0, 5500.0], "
                               "[4500.0, 5500.0]]",
                               "[[4400.0, 4200.0], [5300.0, 4000.0], [5900.0, 4700.0], "
                               "[5600.0, 5700.0], [4700.0, 5900.0], [4100.0, 5200.0]]"}) {
        INFO(island);
        const sim::ScenarioSpec spec = sim::parse_scenario(
            "[water]\nx = [0.0, 10000.0]\ny = [0.0, 10000.0]\n[[water.obstacle]]\npoints = " +
                std::string(island) +
                "\n[[fleet]]\nstart = [5000.0, 1000.0]\ngoal = [5000.0, 9000.0]\n",
            "island.toml");
        const sim::Scenario s = sim::draw_scenario(spec, 1);
        const sim::SimParams params;
        auto ws = std::make_unique<sim::TrialWorkspace>();
        const sim::TrialResult r = sim::evaluate_trial(s, {}, params, *ws);
        CHECK(r.runs[0].arrived == 1);
        CHECK(r.runs[0].obstacle_hits == 0);
        float widest = 0; // it went round: at some point well to one side of x = 5000
        for (const sim::PathSample& p : ws->runs[0].boats[0].path) {
            widest = std::max(widest, std::abs(p.x - 5000.0F));
        }
        CHECK(widest > 500);
    }
}
