// core/interrupt.hpp: requests, the hook (calling thread only, rate-limited), parallel_for.
#include <catch2/catch.hpp>

#include "turboflutter/core/interrupt.hpp"
#include "core/parallel.hpp"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace {
std::atomic<int> g_hook_calls{0};
std::atomic<bool> g_hook_fires{false};
std::atomic<std::thread::id> g_hook_thread{};
bool counting_hook() {
    ++g_hook_calls;
    g_hook_thread = std::this_thread::get_id();
    return g_hook_fires.load();
}
}  // namespace

TEST_CASE("interrupt requests: thrown by check_interrupt until cleared", "[core][interrupt]") {
    turboflutter::clear_interrupt();
    CHECK_FALSE(turboflutter::interrupt_requested());
    CHECK_NOTHROW(turboflutter::check_interrupt());
    turboflutter::request_interrupt();
    CHECK(turboflutter::interrupt_requested());
    CHECK_THROWS_AS(turboflutter::check_interrupt(), turboflutter::Interrupted);
    CHECK_THROWS_AS(turboflutter::check_interrupt(), turboflutter::Interrupted);  // stays set
    turboflutter::clear_interrupt();
    CHECK_NOTHROW(turboflutter::check_interrupt());
}

TEST_CASE("parallel_for: an interruption stops the hand-out of tasks and is rethrown after the join",
          "[core][interrupt]") {
    turboflutter::clear_interrupt();
    for (int threads : {1, 3}) {
        std::atomic<int> done{0};
        const std::size_t n = 100000;
        bool interrupted = false;
        try {
            turboflutter::detail::parallel_for(n, threads, [&](std::size_t t) {
                if (t == 10) turboflutter::request_interrupt();
                std::this_thread::sleep_for(std::chrono::microseconds(50));
                ++done;
            });
        } catch (const turboflutter::Interrupted&) {
            interrupted = true;
        }
        CHECK(interrupted);
        // only the tasks already handed out when the request came ran (one per thread at most)
        CHECK(done.load() <= 10 + 1 + threads);
        turboflutter::clear_interrupt();
        // a solver error (std::exception) from a task still wins as before
        CHECK_THROWS_AS(turboflutter::detail::parallel_for(10, threads, [](std::size_t t) {
                            if (t == 3) throw std::runtime_error("task failed");
                        }),
                        std::runtime_error);
    }
}

TEST_CASE("the interrupt hook runs on the calling thread only, at most every 20 ms, and its true stops the workers",
          "[core][interrupt]") {
    turboflutter::clear_interrupt();
    g_hook_calls = 0;
    g_hook_fires = false;
    turboflutter::set_interrupt_hook(&counting_hook);
    const std::thread::id caller = std::this_thread::get_id();
    // 300 ms of work on 2 worker threads, hook false: the caller polls it while it waits
    const auto t0 = std::chrono::steady_clock::now();
    turboflutter::detail::parallel_for(60, 2, [](std::size_t) { std::this_thread::sleep_for(std::chrono::milliseconds(10)); });
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    CHECK(g_hook_calls.load() >= 1);
    CHECK(g_hook_calls.load() <= 1 + static_cast<int>(ms / 20.0) + 1);  // rate-limited
    CHECK(g_hook_thread.load() == caller);
    // the hook says stop: the workers stop at their next task, Interrupted after the join
    g_hook_fires = true;
    std::atomic<int> done{0};
    bool interrupted = false;
    try {
        turboflutter::detail::parallel_for(100000, 2, [&](std::size_t) {
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            ++done;
        });
    } catch (const turboflutter::Interrupted&) {
        interrupted = true;
    }
    turboflutter::set_interrupt_hook(nullptr);
    CHECK(interrupted);
    CHECK(done.load() < 1000);  // stopped within ~20 ms of polling, not after 100000 tasks
    CHECK(turboflutter::interrupt_requested());  // the hook's true set the request for the workers
    turboflutter::clear_interrupt();
}
