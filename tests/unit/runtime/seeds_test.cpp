// The one seeding rule (culture/base/seeds.h): streams are disjoint, and the rule the studies
// had before the streams were named still holds (their digests did not move).

#include "culture/agents/population.h"
#include "culture/base/seeds.h"

#include <doctest/doctest.h>
#include <set>
#include <vector>

namespace base = culture::base;

TEST_CASE("named streams under one parent never give the same seed") {
    const std::vector<std::uint8_t> trial_tags{
        static_cast<std::uint8_t>(base::TrialStream::Agent),
        static_cast<std::uint8_t>(base::TrialStream::Scenario),
        static_cast<std::uint8_t>(base::TrialStream::Spawn),
        static_cast<std::uint8_t>(base::TrialStream::BoatDialogue),
        static_cast<std::uint8_t>(base::TrialStream::PrivacyPairs),
        static_cast<std::uint8_t>(base::TrialStream::Dialogue),
        static_cast<std::uint8_t>(base::TrialStream::Culture)};
    CHECK(std::set<std::uint8_t>(trial_tags.begin(), trial_tags.end()).size() == trial_tags.size());
    for (std::uint64_t parent : {std::uint64_t{0}, std::uint64_t{1}, base::trial_seed(7, 3)}) {
        std::set<std::uint64_t> seen;
        std::size_t drawn = 0;
        for (std::uint8_t tag : trial_tags) {
            // The first indices, the last ones (kWhole: the one-seed streams) and a spread.
            for (std::uint64_t i = 0; i < 2000; ++i) {
                seen.insert(base::stream_seed(parent, tag, i));
                seen.insert(base::stream_seed(parent, tag, base::kWhole - i));
                seen.insert(base::stream_seed(parent, tag, (i + 1) * 0x9e3779b97f4a7ULL));
                drawn += 3;
            }
        }
        CHECK(seen.size() == drawn);
    }
    // The run-level streams: trials and the privacy experiment.
    std::set<std::uint64_t> run_level;
    for (std::uint64_t t = 0; t < 10000; ++t) {
        run_level.insert(base::trial_seed(5, t));
    }
    run_level.insert(base::stream_seed(5, base::RunStream::Privacy, 0));
    CHECK(run_level.size() == 10001);
}

TEST_CASE("an index does not reach the stream's tag") {
    // Bits above the 56 of an index are masked: they cannot turn one stream into another.
    const std::uint64_t high = std::uint64_t{0x40} << base::kStreamIndexBits;
    CHECK(base::stream_seed(9, base::TrialStream::Agent, high | 5) ==
          base::stream_seed(9, base::TrialStream::Agent, 5));
    CHECK(base::stream_seed(9, base::TrialStream::Agent, 5) !=
          base::stream_seed(9, base::TrialStream::Dialogue, 5));
}

TEST_CASE("the rule the studies always had: trial t is derive_seed(run, t), agent k of it "
          "derive_seed(trial, k)") {
    CHECK(base::trial_seed(3, 11) == base::derive_seed(3, 11));
    CHECK(culture::agents::agent_seed(3, 11, 4) == base::derive_seed(base::derive_seed(3, 11), 4));
    // The random culture of a trial and a dialogue's first step, as engine.cpp drew them.
    CHECK(base::stream_seed(base::trial_seed(3, 11), base::TrialStream::Culture) ==
          base::derive_seed(base::derive_seed(3, 11), ~std::uint64_t{0}));
    CHECK(base::stream_seed(17, base::TrialStream::Dialogue, 6) ==
          base::derive_seed(17, (std::uint64_t{1} << 62) | 6));
}
