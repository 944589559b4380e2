#include "pool.h"

#include "culture/base/error.h"

#include <algorithm>
#include <fmt/format.h>
#include <system_error>

namespace culture::study {

Pool::Pool(unsigned threads) {
    workers_.reserve(threads);
    for (unsigned t = 1; t < std::max(threads, 1u); ++t) {
        try {
            workers_.emplace_back([this, t] { work(t); });
        } catch (const std::system_error& e) {
            // A destructor does not run for a half-built object: stop what started, or the
            // joinable threads would terminate the process.
            stop();
            throw base::IoError(fmt::format(
                "cannot start {} threads: the system refused the thread {} ({}); give --threads "
                "{} or fewer, or raise the limits (ulimit -u, ulimit -v)",
                threads, t + 1, e.what(), t));
        }
    }
}

void Pool::stop() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) {
        t.join();
    }
    workers_.clear();
}

Pool::~Pool() {
    stop();
}

void Pool::drain(unsigned thread) {
    for (;;) {
        const std::int64_t start = next_.fetch_add(block_, std::memory_order_relaxed);
        if (start >= n_) {
            return;
        }
        const std::int64_t end = std::min(n_, start + block_);
        try {
            for (std::int64_t i = start; i < end; ++i) {
                (*body_)(thread, i);
            }
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) {
                error_ = std::current_exception();
            }
            next_.store(n_);
            return;
        }
    }
}

void Pool::work(unsigned thread) {
    std::uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) {
                return;
            }
            seen = generation_;
        }
        drain(thread);
        {
            std::lock_guard lock(mutex_);
            if (--busy_ == 0) {
                done_.notify_one();
            }
        }
    }
}

void Pool::run(std::int64_t n, const std::function<void(unsigned, std::int64_t)>& body,
               std::int64_t block) {
    if (n <= 0) {
        return;
    }
    body_ = &body;
    n_ = n;
    // Blocks small enough to balance uneven indices, large enough to keep the counter cool.
    block_ = block > 0 ? block : std::max<std::int64_t>(1, n / (std::int64_t{size()} * 16));
    next_.store(0);
    error_ = nullptr;
    if (!workers_.empty()) {
        std::lock_guard lock(mutex_);
        busy_ = static_cast<unsigned>(workers_.size());
        ++generation_;
    }
    wake_.notify_all();
    drain(0);
    if (!workers_.empty()) {
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return busy_ == 0; });
    }
    if (error_) {
        std::rethrow_exception(error_);
    }
}

} // namespace culture::study
