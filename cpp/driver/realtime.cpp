#include "driver/realtime.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

#include "driver/clock.h"

namespace vgrasp {

std::string RealtimeGrant::missing() const {
  std::string m;
  auto add = [&](const std::string& s) { m += (m.empty() ? "" : ", ") + s; };
  if (!sched_fifo) add("SCHED_FIFO (" + (sched_error.empty() ? std::string("not tried") : sched_error) + ")");
  if (!mlockall) add("mlockall (" + (mlock_error.empty() ? std::string("not tried") : mlock_error) + ")");
  if (!stack_prefaulted) add("a prefaulted stack");
  return m;
}

bool lock_memory(std::string& error) {
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) return true;
  error = std::strerror(errno);
  return false;
}

bool set_fifo(int priority, std::string& error) {
  sched_param p{};
  p.sched_priority = priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
  if (rc == 0) return true;
  error = std::strerror(rc);
  return false;
}

__attribute__((noinline)) void prefault_stack(std::size_t bytes) {
  // A buffer on this frame, just below the caller's, written page by page from the top
  // down (the order the stack grows in), so the pages the cycle will use are resident.
  constexpr std::size_t kMax = 256 * 1024;
  unsigned char buf[kMax];
  const std::size_t n = bytes < kMax ? bytes : kMax;
  for (std::size_t i = 0; i < n; i += 4096) buf[kMax - 1 - i] = 1;
  buf[kMax - n] = 1;
  asm volatile("" : : "r"(buf) : "memory");  // the stores must happen
}

CycleTiming bare_sleep_loop(std::int64_t period_ns, std::uint64_t cycles, std::int64_t stall_threshold_ns) {
  MonotonicClock clock;
  CycleTiming t(cycles);
  std::int64_t deadline = clock.now_ns(), prev = deadline;
  for (std::uint64_t i = 0; i < cycles; ++i) {
    deadline += period_ns;
    clock.sleep_until_ns(deadline);
    const std::int64_t now = clock.now_ns();
    const std::int64_t late = now - deadline;
    t.record(late, now - prev, period_ns);
    prev = now;
    if (late > stall_threshold_ns) t.count_stall();
    if (late >= period_ns) {
      t.count_miss(static_cast<std::uint64_t>(late / period_ns));
      deadline += (late / period_ns) * period_ns;
    }
  }
  return t;
}

}  // namespace vgrasp
