#include "progress.h"

#include <cstdio>
#include <fmt/format.h>
#include <unistd.h>

namespace culture::study {

Progress::Progress(std::int64_t total, bool enabled, std::string noun)
    : total_(total), enabled_(enabled && isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_), noun_(std::move(noun)) {}

void Progress::advance(std::int64_t done) {
    done_ = done;
    if (!enabled_) {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_draw_ >= std::chrono::milliseconds(100) || done_ == total_) {
        last_draw_ = now;
        draw();
    }
}

void Progress::draw() {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0;
    constexpr int kWidth = 30;
    const auto filled = static_cast<int>(total_ > 0 ? kWidth * done_ / total_ : kWidth);
    fmt::print(stderr, "\r[{:=<{}}{:<{}}] {}/{} {}  {:.1f}/s  ETA {:.0f} s  ", "", filled,
               filled < kWidth ? ">" : "", kWidth - filled, done_, total_, noun_, rate, eta);
    std::fflush(stderr);
}

void Progress::finish() {
    if (enabled_) {
        draw();
        fmt::print(stderr, "\n");
    }
}

} // namespace culture::study
