#pragma once
// Where a study's units go. Without --mpi: this process computes its shard and writes the store.
// With --mpi (OpenMPI, an optional build feature): rank r of R computes shard r+1 of R of the
// units, ranks other than 0 send each finished unit's rows to rank 0, and rank 0 alone opens
// the store, writes what it and the others computed, and tells the others which units a
// --resume already has. Only the main thread of each rank calls MPI.

#include "culture/results/store.h"
#include "culture/study/runner.h"

#include <functional>
#include <vector>

namespace culture::study {

class Gather {
  public:
    // Throws std::runtime_error if --mpi is asked of a build without MPI.
    explicit Gather(const RunControl& control);
    ~Gather();
    Gather(const Gather&) = delete;
    Gather& operator=(const Gather&) = delete;

    bool writes() const { return rank_ == 0; } // this process owns the store
    int ranks() const { return size_; }
    // The units already done (rank 0's store), known to every rank.
    std::vector<std::int64_t> share_done(std::vector<std::int64_t> done);
    // This process's share [begin, end) of a list of `units`.
    std::pair<std::int64_t, std::int64_t> range(std::int64_t units) const;
    // Units to compute over all ranks (for the progress bar of rank 0).
    std::int64_t total_todo(std::int64_t here);

    using Accept = std::function<void(results::UnitRows)>;
    // Rank 0: hands over the units other ranks have sent so far / until all are done.
    void poll(const Accept& accept);
    void drain(const Accept& accept);
    // Other ranks: send one unit / say that all are sent.
    void send(const results::UnitRows& rows);
    void finish();
    // After an error: stop every rank (MPI_Abort), so that none waits for ever.
    void abort();

  private:
    const RunControl& control_;
    bool mpi_ = false;
    int rank_ = 0, size_ = 1;
    [[maybe_unused]] int finished_ = 0; // rank 0: ranks that said they are done (MPI only)
};

// A unit's rows as one buffer of integers and back (for MPI messages).
std::vector<std::int64_t> pack(const results::UnitRows& rows);
results::UnitRows unpack(const std::vector<std::int64_t>& buffer);

} // namespace culture::study
