#pragma once
// Scratch memory for queries. A query borrows a Workspace and leaves its buffers allocated, so
// the next query on a framework of the same size allocates nothing. One Workspace per thread;
// a Workspace may be used with different frameworks (it grows as needed).

#include "culture/base/bitset.h"

#include <cstdint>
#include <vector>

namespace culture::argu {

using base::Bitset;

// Marks a node that is not in the current residual framework (Workspace::local_id).
inline constexpr std::uint32_t kNoLocal = ~std::uint32_t{0};

struct Workspace {
    Workspace();
    ~Workspace();
    Workspace(Workspace&&) noexcept;
    Workspace& operator=(Workspace&&) noexcept;

    // Grounded labelling of the last query: in / out; neither = undecided.
    Bitset in, out;
    // Per-node counters and queues of the propagation and the restriction.
    std::vector<std::uint32_t> live_attackers;
    std::vector<std::uint32_t> queue;
    std::vector<std::uint32_t> local_id; // node -> index in the residual framework, or ~0
    std::vector<std::uint32_t> residual; // residual index -> node
    Bitset all_active;                   // the mask of the overloads that take none

    // How the last query was decided (for benchmarks and tests).
    enum class Path : std::uint8_t { Grounded, Search } last_path = Path::Grounded;
    std::uint64_t searches = 0; // queries that needed the exact search, since construction

    // Makes every per-node buffer at least n long.
    void prepare(std::uint32_t n);
};

} // namespace culture::argu
