#include "gather.h"

#include "culture/base/error.h"
#include "culture/study/options.h"
#include "culture/study/study.h"

#include <stdexcept>

#ifdef CULTURE_HAVE_MPI
#include <mpi.h>
#endif

namespace culture::study {

namespace {
[[maybe_unused]] constexpr int kTagUnit = 1;
[[maybe_unused]] constexpr int kTagDone = 2;
} // namespace

std::vector<std::int64_t> pack(const results::UnitRows& rows) {
    std::vector<std::int64_t> out{rows.unit, static_cast<std::int64_t>(rows.rows.size())};
    for (const auto& table : rows.rows) {
        out.push_back(static_cast<std::int64_t>(table.size()));
        out.insert(out.end(), table.begin(), table.end());
    }
    return out;
}

results::UnitRows unpack(const std::vector<std::int64_t>& buffer) {
    results::UnitRows rows;
    std::size_t at = 0;
    auto next = [&]() {
        if (at >= buffer.size()) {
            throw std::runtime_error("a truncated unit message from another rank");
        }
        return buffer[at++];
    };
    rows.unit = next();
    const std::int64_t tables = next();
    for (std::int64_t t = 0; t < tables; ++t) {
        const auto size = static_cast<std::size_t>(next());
        if (size > buffer.size() - at) {
            throw std::runtime_error("a truncated unit message from another rank");
        }
        rows.rows.emplace_back(buffer.begin() + static_cast<std::ptrdiff_t>(at),
                               buffer.begin() + static_cast<std::ptrdiff_t>(at + size));
        at += size;
    }
    return rows;
}

bool mpi_linked() {
#ifdef CULTURE_HAVE_MPI
    return true;
#else
    return false;
#endif
}

Gather::Gather(const RunControl& control) : control_(control), mpi_(control.mpi) {
    if (!mpi_) {
        return;
    }
#ifdef CULTURE_HAVE_MPI
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
#else
    throw base::UsageError("--mpi: this executable sends no units over MPI (run culture-mpi, "
                           "which `culture study --mpi` execs)");
#endif
}

Gather::~Gather() {
#ifdef CULTURE_HAVE_MPI
    if (mpi_) {
        MPI_Finalize();
    }
#endif
}

void Gather::abort() {
#ifdef CULTURE_HAVE_MPI
    if (mpi_ && size_ > 1) {
        MPI_Abort(MPI_COMM_WORLD, 1);
    }
#endif
}

std::vector<std::int64_t> Gather::share_done(std::vector<std::int64_t> done) {
#ifdef CULTURE_HAVE_MPI
    if (mpi_) {
        auto count = static_cast<long long>(done.size());
        MPI_Bcast(&count, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
        done.resize(static_cast<std::size_t>(count));
        MPI_Bcast(done.data(), static_cast<int>(count), MPI_INT64_T, 0, MPI_COMM_WORLD);
    }
#endif
    return done;
}

std::pair<std::int64_t, std::int64_t> Gather::range(std::int64_t units) const {
    if (mpi_) {
        return shard_range(units, rank_, size_);
    }
    return shard_range(units, control_.shard_index, control_.shard_count);
}

std::int64_t Gather::total_todo(std::int64_t here) {
#ifdef CULTURE_HAVE_MPI
    if (mpi_) {
        long long mine = here, all = 0;
        MPI_Allreduce(&mine, &all, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
        return all;
    }
#endif
    return here;
}

#ifdef CULTURE_HAVE_MPI
namespace {
// Receives one message that is known to be there.
void receive(const MPI_Status& probe, const Gather::Accept& accept, int& finished) {
    int count = 0;
    MPI_Get_count(&probe, MPI_INT64_T, &count);
    std::vector<std::int64_t> buffer(static_cast<std::size_t>(count));
    MPI_Recv(buffer.data(), count, MPI_INT64_T, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (probe.MPI_TAG == kTagDone) {
        ++finished;
    } else {
        accept(unpack(buffer));
    }
}
} // namespace
#endif

void Gather::poll([[maybe_unused]] const Accept& accept) {
#ifdef CULTURE_HAVE_MPI
    if (!mpi_) {
        return;
    }
    for (;;) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (flag == 0) {
            return;
        }
        receive(status, accept, finished_);
    }
#endif
}

void Gather::drain([[maybe_unused]] const Accept& accept) {
#ifdef CULTURE_HAVE_MPI
    if (!mpi_) {
        return;
    }
    while (finished_ < size_ - 1) {
        MPI_Status status;
        MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
        receive(status, accept, finished_);
    }
#endif
}

void Gather::send([[maybe_unused]] const results::UnitRows& rows) {
#ifdef CULTURE_HAVE_MPI
    const std::vector<std::int64_t> buffer = pack(rows);
    MPI_Send(buffer.data(), static_cast<int>(buffer.size()), MPI_INT64_T, 0, kTagUnit,
             MPI_COMM_WORLD);
#endif
}

void Gather::finish() {
#ifdef CULTURE_HAVE_MPI
    if (mpi_) {
        std::int64_t nothing = 0;
        MPI_Send(&nothing, 1, MPI_INT64_T, 0, kTagDone, MPI_COMM_WORLD);
    }
#endif
}

} // namespace culture::study
