// What the operating system grants the real-time thread: SCHED_FIFO at a priority,
// memory locked (mlockall), a prefaulted stack. Each is tried and the outcome recorded
// with the reason it failed, so the controller can warn naming what it could not get,
// or refuse to run (exit code 6) when told to require them.
#pragma once

#include <cstdint>
#include <string>

#include "driver/rt_loop.h"

namespace vgrasp {

struct RealtimeGrant {
  bool sched_fifo = false;
  bool mlockall = false;
  bool stack_prefaulted = false;
  int priority = 0;
  std::string sched_error, mlock_error;  ///< why not, when not
  bool all() const { return sched_fifo && mlockall && stack_prefaulted; }
  /// "SCHED_FIFO (Operation not permitted), mlockall (...)" -- what is missing.
  std::string missing() const;
};

/// Locks current and future memory (mlockall). Process-wide; call before starting threads.
bool lock_memory(std::string& error);
/// Puts the calling thread at SCHED_FIFO `priority`.
bool set_fifo(int priority, std::string& error);
/// Touches `bytes` (at most 256 KiB) of the calling thread's stack below the caller's
/// frame, so the cycle never page-faults on it.
void prefault_stack(std::size_t bytes = 256 * 1024);

/// A bare clock_nanosleep(TIMER_ABSTIME) loop of `cycles` periods on the calling thread,
/// nothing else in it: the wake-up latency the machine gives, to compare loops against.
CycleTiming bare_sleep_loop(std::int64_t period_ns, std::uint64_t cycles, std::int64_t stall_threshold_ns);

}  // namespace vgrasp
