#pragma once
// The progress bar of a study on stderr: units (trials) done, rate, ETA. Drawn only when stderr is
// a terminal and --quiet is off; redrawn at most ten times a second.

#include <chrono>
#include <cstdint>
#include <string>

namespace culture::study {

class Progress {
  public:
    Progress(std::int64_t total, bool enabled, std::string noun = "trials");
    void advance(std::int64_t done);
    void finish();

  private:
    std::int64_t total_;
    bool enabled_;
    std::chrono::steady_clock::time_point start_, last_draw_;
    std::int64_t done_ = 0;
    std::string noun_;
    void draw();
};

} // namespace culture::study
