#pragma once
/// \file parallel.hpp
/// The library's one worker-thread loop (internal).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace turboflutter::detail {

/// Run f(0) .. f(n-1) on up to `threads` threads (dynamic scheduling, one index at a time); each
/// task writes its own result slot, so the results do not depend on the thread count.  The first
/// exception thrown by a task stops the hand-out of further tasks and is rethrown after all
/// threads have joined.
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
        std::vector<std::thread> pool;
        for (int t = 0; t < nt; ++t) pool.emplace_back(worker);
        for (auto& th : pool) th.join();
    }
    if (error) std::rethrow_exception(error);
}

}  // namespace turboflutter::detail
