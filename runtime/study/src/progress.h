#pragma once
// The progress bar of a study on stderr: trials done, rate, ETA. Drawn only when stderr is a
// terminal and --quiet is off; redrawn at most ten times a second.

#include <chrono>
#include <cstdint>

namespace culture::study {

class Progress {
  public:
    Progress(std::int64_t total, bool enabled);
    void advance(std::int64_t done);
    void finish();

  private:
    std::int64_t total_;
    bool enabled_;
    std::chrono::steady_clock::time_point start_, last_draw_;
    std::int64_t done_ = 0;
    void draw();
};

} // namespace culture::study
