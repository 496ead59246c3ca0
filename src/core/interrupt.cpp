#include "turboflutter/core/interrupt.hpp"

#include <atomic>
#include <chrono>

namespace turboflutter {

namespace {

std::atomic<bool> g_requested{false};
std::atomic<InterruptHook> g_hook{nullptr};
thread_local bool t_worker = false;
thread_local std::chrono::steady_clock::time_point t_last_poll{};
constexpr std::chrono::milliseconds kHookPeriod{20};

}  // namespace

void set_interrupt_hook(InterruptHook hook) noexcept { g_hook.store(hook); }

void request_interrupt() noexcept { g_requested.store(true, std::memory_order_relaxed); }

void clear_interrupt() noexcept { g_requested.store(false, std::memory_order_relaxed); }

bool interrupt_requested() noexcept { return g_requested.load(std::memory_order_relaxed); }

void check_interrupt() {
    if (g_requested.load(std::memory_order_relaxed)) throw Interrupted();
    if (t_worker) return;
    const InterruptHook hook = g_hook.load(std::memory_order_relaxed);
    if (hook == nullptr) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - t_last_poll < kHookPeriod) return;
    t_last_poll = now;
    if (hook()) {
        request_interrupt();
        throw Interrupted();
    }
}

namespace detail {

WorkerThreadScope::WorkerThreadScope() noexcept : previous_(t_worker) { t_worker = true; }

WorkerThreadScope::~WorkerThreadScope() { t_worker = previous_; }

}  // namespace detail
}  // namespace turboflutter
