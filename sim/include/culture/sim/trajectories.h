#pragma once
// Trajectories out (`culture sim --trajectories FILE`): every boat's path in every run of every
// trial as CSV, one row per path sample (2 Hz, and each boat's last position):
//   strategy,trial,run,boat,fleet,t,x,y,heading,speed
// t in s from the start of the run, x and y in m (x east, y north), heading in rad
// (counter-clockwise from east), speed in m/s. A boat that never entered the water has no rows.
//
// TrajectoryFile writes the file atomically (the error contract: a temporary beside the target,
// renamed by commit(); without commit the target is untouched) and in trial order whatever order
// the study's threads finish in: each trial's rows are spooled as they come, and commit() copies
// them into place in the order of their keys. Memory stays bounded by one trial's rows.

#include "culture/sim/run.h"
#include "culture/sim/scenario.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

namespace culture::sim {

inline constexpr std::string_view kTrajectoryHeader =
    "strategy,trial,run,boat,fleet,t,x,y,heading,speed\n";

// The time of sample k of a boat's path (s from the start of the run): k path_every steps after
// its departure, the last sample at its end (arrived, or the run's last step). The one rule, for
// this file and the Python module's arrays.
double path_sample_seconds(const RunRecord& run, const BoatTrack& track, std::size_t k,
                           const RunParams& params);

// The boats of `run` whose path leaves the water (a sample outside its edges): the water's edges
// are not a field (obstacle.h has the obstacles'), so nothing but the goals keeps a boat on it;
// `culture sim` reports the count per run and scenario_test holds the shipped scenarios to 0.
std::uint32_t boats_off_water(const RunRecord& run, const Water& water);

// Appends the rows of one trial's three runs to `out`.
void append_trajectories(std::string& out, const std::array<RunRecord, 3>& runs,
                         const Scenario& scenario, const RunParams& params,
                         std::string_view strategy, std::uint64_t trial);

class TrajectoryFile {
  public:
    // Opens the spool beside `target` (base::IoError when it cannot).
    explicit TrajectoryFile(std::filesystem::path target);
    ~TrajectoryFile(); // without commit: the spool and the temporary removed, the target untouched
    TrajectoryFile(const TrajectoryFile&) = delete;
    TrajectoryFile& operator=(const TrajectoryFile&) = delete;

    // Thread-safe: one trial's rows under `key` (the trial's unit); each key once.
    void add(std::int64_t key, std::string_view rows);
    // Writes the header and the rows by ascending key, then renames the temporary onto the target
    // (a device such as /dev/stdout is written in place). base::IoError on failure.
    void commit();
    const std::filesystem::path& target() const { return target_; }

  private:
    void discard();
    std::filesystem::path target_, spool_path_, temporary_;
    std::FILE* spool_ = nullptr;
    std::mutex mutex_;
    std::map<std::int64_t, std::pair<long, std::size_t>> chunks_; // key -> offset, size
    long size_ = 0;
    bool committed_ = false;
};

} // namespace culture::sim
