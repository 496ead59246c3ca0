#pragma once
/// \file parallel.hpp
/// The library's one worker-thread loop (internal).

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "turboflutter/core/interrupt.hpp"

namespace turboflutter::detail {

/// Run f(0) .. f(n-1) on up to `threads` threads (dynamic scheduling, one index at a time); each
/// task writes its own result slot, so the results do not depend on the thread count.  The first
/// exception thrown by a task stops the hand-out of further tasks and is rethrown after all
/// threads have joined.  Before each task the loop checks for an interruption
/// (core/interrupt.hpp): an interrupted loop hands out no further task and rethrows
/// turboflutter::Interrupted after the join; the spawned threads are marked as worker threads.
template <class F>
void parallel_for(std::size_t n, int threads, F&& f) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex mu;
    auto worker = [&]() {
        for (;;) {
            const std::size_t t = next.fetch_add(1);
            if (t >= n) return;
            try {
                check_interrupt();
                f(t);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mu);
                if (!error) error = std::current_exception();
                next.store(n);
            }
        }
    };
    const int nt = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), n));
    if (nt <= 1) {
        worker();
    } else {
        // the calling thread waits, polling for an interruption (the hook runs on it only)
        std::mutex done_mu;
        std::condition_variable done_cv;
        int done = 0;
        std::vector<std::thread> pool;
        for (int t = 0; t < nt; ++t)
            pool.emplace_back([&]() {
                {
                    const WorkerThreadScope scope;
                    worker();
                }
                std::lock_guard<std::mutex> lock(done_mu);
                ++done;
                done_cv.notify_one();
            });
        {
            std::unique_lock<std::mutex> lock(done_mu);
            while (!done_cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done == nt; })) {
                lock.unlock();
                try {
                    check_interrupt();
                } catch (...) {
                    std::lock_guard<std::mutex> elock(mu);
                    if (!error) error = std::current_exception();
                    next.store(n);
                }
                lock.lock();
            }
        }
        for (auto& th : pool) th.join();
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace turboflutter::detail
