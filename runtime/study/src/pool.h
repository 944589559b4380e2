#pragma once
// A fixed set of threads that run one parallel loop at a time: run(n, body) calls
// body(thread, i) for every i in [0, n), indices handed out in small blocks from an atomic
// counter, and returns when all are done. The calling thread is thread 0. Which thread runs
// which index is unspecified: callers keep per-thread state and combine it in thread order with
// operations (integer sums) for which the order does not matter.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace culture::study {

class Pool {
  public:
    // Starts threads - 1 threads. If the system refuses one (ulimit -u, -v), the started ones are
    // stopped and joined and base::IoError says how many could start.
    explicit Pool(unsigned threads);
    ~Pool();
    Pool(const Pool&) = delete;
    Pool& operator=(const Pool&) = delete;

    unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }
    // Rethrows the first exception a body threw. `block`: indices handed out at a time (0: small
    // blocks sized to n and the threads).
    void run(std::int64_t n, const std::function<void(unsigned, std::int64_t)>& body,
             std::int64_t block = 0);

  private:
    void work(unsigned thread);
    void stop();
    void drain(unsigned thread);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::uint64_t generation_ = 0;
    unsigned busy_ = 0;
    bool stop_ = false;
    const std::function<void(unsigned, std::int64_t)>* body_ = nullptr;
    std::int64_t n_ = 0, block_ = 1;
    std::atomic<std::int64_t> next_{0};
    std::exception_ptr error_;
};

} // namespace culture::study
