#include "culture/sim/trajectories.h"

#include "culture/base/error.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fmt/format.h>
#include <unistd.h>
#include <vector>

namespace culture::sim {

namespace {

std::string reason() {
    return std::strerror(errno);
}

// A CSV field: quoted when it holds a comma or a quote (a fleet's name is the user's).
std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"") == std::string_view::npos) {
        return std::string(text);
    }
    std::string out = "\"";
    for (const char c : text) {
        out += c == '"' ? "\"\"" : std::string(1, c);
    }
    return out + "\"";
}

} // namespace

double path_sample_seconds(const RunRecord& run, const BoatTrack& track, std::size_t k,
                           const RunParams& p) {
    const std::uint32_t end = track.done_step == kNever ? run.steps : track.done_step;
    const double step = k + 1 == track.path.size()
                            ? end
                            : track.depart_step + static_cast<double>(k) * p.path_every;
    return step / p.hz;
}

std::uint32_t boats_off_water(const RunRecord& run, const Water& water) {
    std::uint32_t off = 0;
    for (const BoatTrack& track : run.boats) {
        const bool left =
            std::any_of(track.path.begin(), track.path.end(), [&](const PathSample& s) {
                const double x = s.x, y = s.y;
                return x < water.min.x() || x > water.max.x() || y < water.min.y() ||
                       y > water.max.y();
            });
        off += left ? 1 : 0;
    }
    return off;
}

void append_trajectories(std::string& out, const std::array<RunRecord, 3>& runs,
                         const Scenario& scenario, const RunParams& p, std::string_view strategy,
                         std::uint64_t trial) {
    for (const RunRecord& run : runs) {
        const std::string_view kind = run_kind_name(run.kind);
        for (std::size_t i = 0; i < run.boats.size(); ++i) {
            const BoatTrack& t = run.boats[i];
            if (t.depart_step == kNever) {
                continue; // never in the water
            }
            const std::string fleet = csv_field(scenario.fleet_names[scenario.boats[i].fleet]);
            for (std::size_t k = 0; k < t.path.size(); ++k) {
                const PathSample& s = t.path[k];
                fmt::format_to(std::back_inserter(out),
                               "{},{},{},{},{},{:.2f},{:.2f},{:.2f},{:.4f},{:.2f}\n", strategy,
                               trial, kind, i, fleet, path_sample_seconds(run, t, k, p), s.x, s.y,
                               s.heading, s.speed);
            }
        }
    }
}

TrajectoryFile::TrajectoryFile(std::filesystem::path target) : target_(std::move(target)) {
    const std::string pid = std::to_string(::getpid());
    spool_path_ = target_.string() + ".spool-" + pid;
    temporary_ = target_.string() + ".partial-" + pid;
    spool_ = std::fopen(spool_path_.c_str(), "w+b");
    if (spool_ == nullptr) {
        throw base::IoError(fmt::format("{}: cannot write: {}", target_.string(), reason()));
    }
    // Unlinked at once, read and written through spool_ only: a run killed or interrupted
    // (Ctrl-C, kill -9) leaves no spool behind, where a study's could be gigabytes.
    std::error_code ignored;
    std::filesystem::remove(spool_path_, ignored);
}

TrajectoryFile::~TrajectoryFile() {
    if (!committed_) {
        discard();
    }
}

void TrajectoryFile::discard() {
    if (spool_ != nullptr) {
        std::fclose(spool_);
        spool_ = nullptr;
    }
    std::error_code ignored;
    std::filesystem::remove(spool_path_, ignored);
    std::filesystem::remove(temporary_, ignored);
}

void TrajectoryFile::add(std::int64_t key, std::string_view rows) {
    const std::lock_guard lock(mutex_);
    if (std::fwrite(rows.data(), 1, rows.size(), spool_) != rows.size()) {
        throw base::IoError(fmt::format("{}: cannot write: {}", target_.string(), reason()));
    }
    chunks_.emplace(key, std::pair{size_, rows.size()});
    size_ += static_cast<long>(rows.size());
}

void TrajectoryFile::commit() {
    const std::lock_guard lock(mutex_);
    auto fail = [&](const std::string& why) {
        discard();
        throw base::IoError(fmt::format("{}: cannot write: {}", target_.string(), why));
    };
    if (std::fflush(spool_) != 0) {
        fail(reason());
    }
    std::error_code ec;
    const bool in_place =
        std::filesystem::exists(target_, ec) && !std::filesystem::is_regular_file(target_, ec);
    std::FILE* out = std::fopen((in_place ? target_ : temporary_).c_str(), "wb");
    if (out == nullptr) {
        fail(reason());
    }
    bool ok = std::fwrite(kTrajectoryHeader.data(), 1, kTrajectoryHeader.size(), out) ==
              kTrajectoryHeader.size();
    std::vector<char> buffer;
    for (const auto& [key, chunk] : chunks_) {
        buffer.resize(chunk.second);
        ok = ok && std::fseek(spool_, chunk.first, SEEK_SET) == 0 &&
             std::fread(buffer.data(), 1, buffer.size(), spool_) == buffer.size() &&
             std::fwrite(buffer.data(), 1, buffer.size(), out) == buffer.size();
    }
    ok = std::fflush(out) == 0 && ok;
    const std::string why = reason();
    ok = std::fclose(out) == 0 && ok;
    if (!ok) {
        fail(why);
    }
    if (!in_place) {
        std::filesystem::rename(temporary_, target_, ec);
        if (ec) {
            fail(ec.message());
        }
    }
    committed_ = true;
    std::fclose(spool_);
    spool_ = nullptr;
    std::filesystem::remove(spool_path_, ec);
}

} // namespace culture::sim
