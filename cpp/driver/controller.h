// The embedded controller: the whole system against the driver the configuration names.
// Frames from the camera, the plan, the execution (cpp/control/executor.h) on the
// vision/servo thread; the real-time loop (rt_loop.h) on its own thread (udp driver) or
// in lockstep on the same thread (sim driver); events as JSON lines; and an exit code
// from the README's exit-code table that says how it went.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "control/executor.h"
#include "core/config.h"
#include "driver/event_log.h"
#include "driver/link.h"
#include "driver/realtime.h"
#include "driver/rt_loop.h"

namespace vgrasp {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitInput = 2,
  kExitInfeasible = 3,
  kExitExecutionFailed = 4,
  kExitSafetyStop = 5,
  kExitRefusedRealtime = 6,
};

struct ControllerOptions {
  /// > 0: no grasp -- the loop holds the hand for this long (benchmarks of the loop).
  double idle_s = 0;
  /// Cycles whose timing is kept sample by sample (percentiles); all are counted.
  std::size_t timing_samples = 200000;
  /// SIGINT/SIGTERM stop the loop safely while the controller runs (handlers restored after).
  bool handle_signals = true;
  /// Wall-clock time allowed for the hand's first state.
  double first_state_timeout_s = 2.0;
  /// Benchmarks only, with idle_s > 0: the loop without command limits and monitors, to
  /// measure what they cost (bench/bench_rt.py). Refused for a grasp.
  bool bench_without_safety_layer = false;
};

struct TimingSummary {
  std::uint64_t cycles = 0, deadline_misses = 0, stalls = 0, worst_cycle = 0;
  std::array<std::uint64_t, 17> jitter_histogram{};  ///< bins of CycleTiming::kBinEdgesUs
  double late_p50_us = 0, late_p99_us = 0, late_p999_us = 0, late_worst_us = 0;
  double jitter_p50_us = 0, jitter_p99_us = 0, jitter_p999_us = 0, jitter_worst_us = 0;
  double compute_p50_us = 0, compute_p99_us = 0;  ///< wake-up to send
};
TimingSummary summarize(const CycleTiming& t);
/// Adds a summary's fields (counts, percentiles, worst cycle, histogram) to `j`.
void add_timing(JsonObject& j, const TimingSummary& t);

/// What a bare loop measured: the grants it ran with and its cycle timing.
struct BareLoopResult {
  bool sched_fifo = false;  ///< SCHED_FIFO was granted (asked for with `fifo`)
  bool mlockall = false;    ///< memory was locked (asked for with `fifo`)
  TimingSummary timing;
  /// The result as the JSON line vgrasp-controller --bare-loop prints:
  /// {"event": "bare_loop", "sched_fifo", "mlockall", and add_timing's fields}.
  std::string to_json() const;
};

/// A bare clock_nanosleep(TIMER_ABSTIME) loop on the calling thread, with the grants of
/// the real-time thread when `fifo` (SCHED_FIFO at `priority`, mlockall, prefaulted
/// stack; all undone after): the machine's own wake-up latency. Throws InputError for a
/// period outside 0.1..100 ms or a duration outside (0, 3600] s.
BareLoopResult run_bare_loop(double period_ms, double seconds, bool fifo, int priority = 80);

struct ControllerResult {
  int exit_code = kExitInternal;
  std::string outcome;  ///< success | execution failed | no feasible grasp | safety stop | refused
  std::string reason;   ///< the failure or the stop's reason
  StopReason stop = StopReason::None;
  std::uint64_t stop_cycle = 0;
  double silence_at_stop_ms = 0;   ///< watchdog silence (on-time cycles) when the stop was decided
  double since_last_valid_ms = 0;  ///< loop-clock time from the last valid state to the first safe command
  double share_at_stop = 1;        ///< valid-state share of the window then
  std::uint64_t signal_cycle = 0;  ///< the loop's cycle when a signal came (0: none)
  std::optional<ExecutionReport> report;
  RealtimeGrant realtime;
  wire::LinkCounters link;
  TimingSummary timing;
  double wall_s = 0;
  std::uint64_t events_dropped = 0;  ///< lesser events the logger missed (safety events never are)
  std::uint64_t limited_cycles = 0;  ///< cycles in which the command limiter changed the command
  std::uint64_t stale_states = 0;    ///< states refused for being older than driver.max_state_age_ms
};

/// Runs the controller. Throws ConfigError / InputError for bad configuration (exit 2)
/// and Error when the system refuses something it needs (exit 1); every other outcome is
/// in the result's exit code.
ControllerResult run_controller(const Config& cfg, const ControllerOptions& opt = {});

/// The result as one JSON object (what vgrasp-controller prints last).
std::string result_json(const ControllerResult& r);

}  // namespace vgrasp
