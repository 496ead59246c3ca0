#pragma once
/// \file interrupt.hpp
/// Cooperative interruption of long computations (Ctrl-C in Python).
///
/// Long loops (cascade grids and sweeps, p-k, flutter boundaries, Monte Carlo) call
/// check_interrupt() between units of work (one cascade solve, one p-k eigen-solve, one sample).
/// It throws turboflutter::Interrupted when an interruption has been requested:
///   - by request_interrupt() from any thread (async-signal-safe: one lock-free atomic store), or
///   - by the interrupt hook (set_interrupt_hook), which check_interrupt() calls on the threads
///     that are not the library's own worker threads, at most once every 20 ms; the Python module
///     installs a hook that runs PyErr_CheckSignals() under the GIL.  A hook that returns true
///     also sets the request, so that the worker threads (which poll the request only) stop too.
/// The request stays set until clear_interrupt() (the Python module clears it when it turns the
/// exception into KeyboardInterrupt), so every computation running at that moment stops.
/// Cost: one relaxed atomic load per check on a worker thread; a clock read on the calling thread.
///
/// Interrupted deliberately does not derive from std::exception: the library's handlers of solver
/// errors (which catch std::exception to record a failed root or sweep point and go on) let it pass.

#include <string>

namespace turboflutter {

/// Thrown by check_interrupt() when an interruption was requested (see the file comment).
class Interrupted {
public:
    Interrupted() = default;
    const char* what() const noexcept { return "computation interrupted"; }
};

/// Hook polled by check_interrupt() on non-worker threads: returns true to interrupt.  Must be
/// callable from any thread; nullptr: no hook.
using InterruptHook = bool (*)();

/// Installs (or, with nullptr, removes) the process-wide interrupt hook.
void set_interrupt_hook(InterruptHook hook) noexcept;

/// Requests the interruption of every running computation (thread-safe, async-signal-safe).
void request_interrupt() noexcept;

/// Clears a request (call after catching Interrupted, before new work).
void clear_interrupt() noexcept;

/// True when an interruption was requested and not yet cleared.
bool interrupt_requested() noexcept;

/// Throws Interrupted when an interruption was requested (polling the hook first on a
/// non-worker thread, at most every 20 ms).
void check_interrupt();

namespace detail {

/// Marks the current thread as one of the library's worker threads for its lifetime (workers
/// poll the request only, never the hook).
class WorkerThreadScope {
public:
    WorkerThreadScope() noexcept;
    ~WorkerThreadScope();
    WorkerThreadScope(const WorkerThreadScope&) = delete;
    WorkerThreadScope& operator=(const WorkerThreadScope&) = delete;

private:
    bool previous_;
};

}  // namespace detail
}  // namespace turboflutter
