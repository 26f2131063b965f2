// The real-time loop: once per period it wakes at an absolute deadline, takes the newest
// hand state, checks the safety rules and the plausibility monitors, and sends the next
// command -- the vision/servo thread's latest set-point, clamped, through the command
// limiter (command_limiter.h) -- or, once a rule has tripped, the safe state's command
// (through the limiter too). docs/driver.md has the fault table.
//
// Nothing in cycle() allocates, locks, throws or makes a system call other than the
// driver's I/O and the sleep (tests/cpp/driver/test_rt_loop.cpp counts them). The
// vision/servo thread hands set-points in and gets states out through lock-free SPSC
// hand-offs; events (stalls, clamps, the stop) go out the same way, for a non-real-time
// thread to log.
//
// Time is the injected Clock's. A state's age is measured against the loop's now (the
// driver's HandState::age_ns at the receive); the link's silence is the age of the
// newest valid state. After a wake-up later than the stall threshold (the controller's
// own stall) the silence rule waits stall_grace_cycles on-time cycles for the hand's
// states to come in before it judges the link; the overrun budget bounds how often and
// how long the controller itself may stall.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <vector>

#include "driver/clock.h"
#include "driver/command_limiter.h"
#include "driver/hand_driver.h"
#include "driver/spsc.h"

namespace vgrasp {

enum class StopReason : std::uint8_t {
  None = 0,
  Finished,         ///< the vision/servo thread said it is done
  LinkTimeout,      ///< no valid state for link_timeout
  DegradedLink,     ///< valid-state share under the minimum over the window
  VisionStall,      ///< no set-point from the vision/servo thread for vision_timeout
  ForceLimit,       ///< a tactile reading above the absolute limit
  Signal,           ///< SIGINT / SIGTERM (or request_stop)
  HandFault,        ///< the driver reported the hand unusable (simulation diverged)
  Internal,         ///< the vision/servo thread failed (an internal error): stop the hand
  CommandLost,      ///< the hand says it holds on its own watchdog, or its echo stopped following our commands
  Overrun,          ///< the controller itself stalled beyond its budget
  JointLimit,       ///< a measured joint beyond its limit (plus tolerance)
  JointSpeed,       ///< a measured joint velocity beyond its stop limit
  HandClockFrozen,  ///< states keep coming but the hand's clock does not advance
  SensorFault,      ///< an implausible tactile reading (negative, non-finite, stuck at zero while pressing)
  SendFailure,      ///< commands could not be sent, cycle after cycle
};
const char* stop_reason_name(StopReason r) noexcept;
/// A stop for safety (exit code 5) rather than the normal end.
inline bool is_safety_stop(StopReason r) noexcept { return r != StopReason::None && r != StopReason::Finished; }

struct RtSettings {
  std::int64_t period_ns = 1'000'000;
  std::int64_t link_timeout_ns = 20'000'000;
  std::int64_t first_state_timeout_ns = 2'000'000'000;  ///< silence allowed before the first valid state
  int degraded_window_cycles = 250;
  double degraded_min_share = 0.8;
  std::int64_t vision_timeout_ns = 500'000'000;
  double force_limit_n = 8.0;
  double force_clamp_n = 4.0;
  double force_release_share = 0.9;  ///< a clamped finger is released below this share of the clamp
  std::int64_t stall_threshold_ns = 2'000'000;
  int safe_linger_cycles = 100;
  wire::Mode safe_mode = wire::Mode::Hold;
  std::array<JointVec, 4> q_min{}, q_max{};  ///< set-points are clamped into these
  std::array<JointVec, 4> q_open{};          ///< the open posture (safe_mode Open)

  // ---- command limits (command_limiter.h); q_min/q_max above are the position limits
  bool limiter = true;              ///< false: benchmarks only (bench_rt.py's comparison)
  double joint_speed_max = 8.0;     ///< rad/s, every joint
  double joint_accel_max = 400.0;   ///< rad/s^2
  double joint_jerk_max = 40000.0;  ///< rad/s^3
  double lift_min_mm = 0, lift_max_mm = 150;
  double lift_speed_max = 100.0;   ///< mm/s
  double lift_accel_max = 2000.0;  ///< mm/s^2

  // ---- measured-state monitors
  std::array<JointVec, 4> q_stop_min{}, q_stop_max{};  ///< a measured joint outside: JointLimit (all 0: off)
  double joint_speed_stop = 25.0;                      ///< rad/s over speed_baseline_cycles states: JointSpeed
  int speed_baseline_cycles = 10;
  std::int64_t max_state_age_ns = 10'000'000;      ///< older states are never used for a command
  int stall_grace_cycles = 2;                      ///< on-time cycles after an own stall before silence counts
  std::int64_t overrun_max_stall_ns = 10'000'000;  ///< one wake-up later than this: Overrun
  std::int64_t overrun_window_ns = 1'000'000'000;
  int overrun_max_late = 5;  ///< more late wake-ups (> stall_threshold) than this in the window: Overrun
  int force_filter_n = 3, force_filter_m = 5;  ///< force limit (and negative reading): N of the last M states
  double tactile_negative_n = -0.2;            ///< a reading below: implausible
  double stuck_zero_n = 0.05;                  ///< a reading at most this ...
  double press_error_rad = 0.3;                ///< ... while a flexion joint trails its command by this ...
  int stuck_cycles = 150;                      ///< ... for this many states: SensorFault
  int send_fail_cycles = 10;                   ///< consecutive cycles whose send failed: SendFailure

  // ---- the safe state
  double holding_n = 0.3;              ///< two fingers reading this: an object is held
  bool open_releases_object = false;   ///< safe_mode Open opens even while an object is held
  bool safe_lower = false;             ///< the lift lowers slowly in the safe state (else it holds)
  double safe_lower_speed = 5.0;       ///< mm/s
  double backoff_speed = 0.5;          ///< rad/s: a force-limit stop backs the offending finger off
  int safe_settle_max_cycles = 20000;  ///< the safe state's motion gets at most this long before the loop ends
  /// Optional, of static lifetime (signal handlers): a stop is requested when it is set,
  /// and the loop mirrors its cycle count into `cycle_mirror` for them to read.
  const std::atomic<bool>* stop_flag = nullptr;
  std::atomic<std::uint64_t>* cycle_mirror = nullptr;
};

/// From the vision/servo thread to the loop.
struct Setpoint {
  std::uint64_t seq = 0;  ///< increasing; the loop uses the newest
  std::array<JointVec, 4> q{};
  double lift_mm = 0;
  bool finish = false;  ///< the execution is over: hold and stop
};

/// From the loop to the vision/servo thread.
struct StateSample {
  std::uint64_t cycle = 0;
  std::int64_t loop_time_ns = 0;
  bool have_state = false;  ///< a valid state has come at all
  HandState state;
  StopReason stopped = StopReason::None;
};

struct RtEvent {
  enum Kind : std::uint8_t {
    Stall,
    ForceClamp,
    SafeState,
    Stopped,
    BadSetpoint,
    Deadline,
    StaleState,
    StopDetail
  } kind = Stall;
  std::uint64_t cycle = 0;
  std::int64_t time_ns = 0;
  /// Stall: lateness ms; ForceClamp: finger, N; SafeState: reason, silence ms; Deadline:
  /// overrun ms; StaleState: age ms; StopDetail: what (finger * 4 + joint, or finger), value.
  double a = 0, b = 0;
  /// Safety events (SafeState, Stopped, StopDetail) go through their own queue: never dropped.
  bool safety() const noexcept { return kind == SafeState || kind == Stopped || kind == StopDetail; }
};

/// Wake-up latency and period statistics of a loop, recorded without allocation:
/// samples into a buffer reserved beforehand (the first `capacity` cycles), counts and
/// extremes for every cycle.
class CycleTiming {
 public:
  /// Upper edges (µs) of the period-jitter histogram's bins; a last bin takes the rest.
  static constexpr std::array<double, 16> kBinEdgesUs = {1,   2,   5,   10,  20,  50,  100, 200,
                                                         500, 1e3, 2e3, 5e3, 1e4, 2e4, 5e4, 1e5};

  explicit CycleTiming(std::size_t capacity = 0) {
    lateness_us_.reserve(capacity);
    period_us_.reserve(capacity);
    compute_us_.reserve(capacity);
  }
  void record(std::int64_t lateness_ns, std::int64_t period_ns, std::int64_t nominal_ns) noexcept;
  /// The cycle's compute time, wake-up to send (steady clock), in ns.
  void record_compute(std::int64_t ns) noexcept {
    if (compute_us_.size() < compute_us_.capacity())
      compute_us_.push_back(static_cast<float>(static_cast<double>(ns) * 1e-3));
  }
  void count_miss(std::uint64_t n = 1) noexcept { misses_ += n; }
  void count_stall() noexcept { ++stalls_; }
  std::uint64_t cycles() const noexcept { return cycles_; }
  std::uint64_t misses() const noexcept { return misses_; }
  std::uint64_t stalls() const noexcept { return stalls_; }
  double worst_lateness_us() const noexcept { return worst_late_us_; }
  double worst_jitter_us() const noexcept { return worst_jitter_us_; }
  /// The cycle (counted from 1) that woke latest.
  std::uint64_t worst_cycle() const noexcept { return worst_cycle_; }
  /// Period jitter of every cycle, binned by kBinEdgesUs (bin i: up to edge i; last: beyond).
  const std::array<std::uint64_t, 17>& jitter_histogram() const noexcept { return hist_; }
  /// Recorded samples (microseconds): wake-up lateness, and |period - nominal|.
  const std::vector<float>& lateness_us() const noexcept { return lateness_us_; }
  const std::vector<float>& jitter_us() const noexcept { return period_us_; }
  const std::vector<float>& compute_us() const noexcept { return compute_us_; }

 private:
  std::vector<float> lateness_us_, period_us_, compute_us_;
  std::uint64_t cycles_ = 0, misses_ = 0, stalls_ = 0, worst_cycle_ = 0;
  double worst_late_us_ = 0, worst_jitter_us_ = 0;
  std::array<std::uint64_t, 17> hist_{};
};

/// A percentile (0..100) of samples; NaN when empty. Not for the real-time path.
double percentile(std::vector<float> v, double p);

class RealTimeLoop {
 public:
  RealTimeLoop(HandDriver& driver, Clock& clock, const RtSettings& s, std::size_t timing_samples = 0);

  // ---- the vision/servo thread's side
  /// Queues a set-point; false when the queue is full (the loop is not consuming).
  bool post(const Setpoint& sp) noexcept { return setpoints_.push(sp); }
  /// The newest state the loop published since the last call.
  bool latest(StateSample& out) noexcept { return states_.read(out); }
  /// Asks for a safe stop at the next cycle (it only stores an atomic).
  void request_stop() noexcept { stop_requested_.store(true, std::memory_order_relaxed); }
  /// The vision/servo thread failed: a safe stop at the next cycle, reason Internal.
  void abort_internal() noexcept { internal_.store(true, std::memory_order_relaxed); }

  // ---- the real-time thread's side
  /// Sets the first deadline one period after `t0_ns`.
  void start(std::int64_t t0_ns) noexcept;
  /// One cycle. Returns false once the loop has ended (after a stop, the safe command
  /// has been sent for safe_linger_cycles).
  bool cycle() noexcept;

  // ---- read after the loop ended (or from its own thread)
  StopReason stop_reason() const noexcept { return reason_.load(std::memory_order_acquire); }
  bool running() const noexcept { return !ended_.load(std::memory_order_acquire); }
  std::uint64_t cycles() const noexcept { return cycle_.load(std::memory_order_acquire); }
  /// Cycle in which the stop was decided and the first safe command sent.
  std::uint64_t stop_cycle() const noexcept { return stop_cycle_; }
  std::int64_t stop_time_ns() const noexcept { return stop_time_ns_; }
  /// Watchdog silence (on-time cycles) when the stop was decided, and the last valid state's loop time.
  std::int64_t silence_at_stop_ns() const noexcept { return silence_at_stop_ns_; }
  std::int64_t last_valid_ns() const noexcept { return last_valid_ns_; }
  std::int64_t last_valid_at_stop_ns() const noexcept { return last_valid_at_stop_ns_; }
  double share_at_stop() const noexcept { return share_at_stop_; }
  const CycleTiming& timing() const noexcept { return timing_; }
  const HandCommand& last_command() const noexcept { return cmd_; }
  std::uint64_t force_clamps() const noexcept { return clamp_count_; }
  std::uint64_t joint_clamps() const noexcept { return joint_clamp_count_; }
  /// Cycles in which the command limiter changed the command.
  std::uint64_t limited_cycles() const noexcept { return limiter_.limited_cycles(); }
  const CommandLimiter& limiter() const noexcept { return limiter_; }
  /// States the loop refused for being older than max_state_age_ns.
  std::uint64_t stale_states() const noexcept { return stale_count_; }
  /// An object was held when the stop was decided.
  bool holding_at_stop() const noexcept { return holding_at_stop_; }
  double current_share() const noexcept;
  /// Events for a logger thread: the safety events first (their queue never drops one).
  bool next_event(RtEvent& e) noexcept { return safety_events_.pop(e) || events_.pop(e); }
  /// Lesser events dropped because the logger did not keep up (safety events never are).
  std::uint64_t events_dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }

 private:
  /// A cycle's wake-up: loop time, real time (the compute time's start), lateness, and the
  /// watchdog credit (the time since the last cycle; one period after an own stall).
  struct WakeUp {
    std::int64_t now = 0, woke = 0, lateness = 0, credit = 0;
  };
  // cycle's steps, in order
  WakeUp wake_up() noexcept;
  bool take_state(std::int64_t now, std::int64_t credit) noexcept;
  void take_setpoints(std::int64_t now, std::int64_t credit) noexcept;
  void apply_safety_rules(std::int64_t now, std::int64_t lateness, bool fresh_in) noexcept;
  void build_command(StopReason reason) noexcept;
  void send_and_publish(const WakeUp& w, std::uint64_t cyc, StopReason reason) noexcept;
  bool stop_has_ended(std::int64_t now, StopReason reason) noexcept;
  void trip(StopReason r, std::int64_t now, double what = -1, double value = 0) noexcept;
  void check_monitors(std::int64_t now, bool fresh_state) noexcept;
  void build_run_command() noexcept;
  void build_safe_command() noexcept;
  void emit(RtEvent::Kind k, std::int64_t now, double a, double b) noexcept;

  HandDriver& drv_;
  Clock& clock_;
  RtSettings s_;
  CycleTiming timing_;

  SpscRing<Setpoint, 64> setpoints_;
  TripleBuffer<StateSample> states_;
  SpscRing<RtEvent, 256> events_;
  SpscRing<RtEvent, 16> safety_events_;  ///< at most four per run: the stop, its detail, the end
  std::atomic<std::uint64_t> dropped_{0};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> internal_{false};

  std::int64_t deadline_ = 0, prev_wake_ = 0;
  std::atomic<std::uint64_t> cycle_{0};
  std::atomic<StopReason> reason_{StopReason::None};
  std::atomic<bool> ended_{false};

  HandState state_{};
  bool have_state_ = false;
  bool state_fresh_ = false;         ///< the state's age is within max_state_age_ns
  std::int64_t state_taken_ns_ = 0;  ///< loop time of the newest valid state's readings
  std::int64_t silence_ns_ = 0;      ///< age of the newest valid state (or time since start)
  int since_stall_ = 1 << 30;        ///< on-time cycles since the last own stall
  bool frozen_ = false;              ///< the last state that came did not advance the hand's clock
  std::uint64_t stale_count_ = 0;
  bool was_stale_ = false;
  std::array<std::int64_t, 64> late_times_{};  ///< loop times of the last late wake-ups (ring)
  std::size_t late_pos_ = 0, late_fill_ = 0;
  std::uint32_t last_echo_ = 0;
  int echo_stuck_ = 0;                                     ///< states in a row whose command echo did not advance
  std::array<std::uint32_t, 4> over_hist_{}, neg_hist_{};  ///< per finger: bit i = over the limit i states ago
  std::array<int, 4> stuck_{};
  std::array<std::array<JointVec, 4>, 32> q_hist_{};  ///< measured joints of the last states (ring)
  std::array<std::int64_t, 32> t_hist_{};
  std::size_t hist_pos_ = 0, hist_fill_ = 0;
  std::uint64_t send_fail_before_ = 0;
  int send_fail_run_ = 0;
  CommandLimiter limiter_;
  std::int64_t commands_lost_ns_ = 0;  ///< time the hand has reported its own watchdog hold while we ran
  std::int64_t last_valid_ns_ = 0;
  Setpoint sp_{};
  bool have_sp_ = false;
  std::int64_t vision_silence_ns_ = 0;
  std::vector<std::uint16_t> window_;  ///< valid states per cycle, ring of degraded_window_cycles
  std::size_t window_pos_ = 0, window_fill_ = 0;
  std::uint64_t window_sum_ = 0;
  std::uint64_t accepted_before_ = 0;

  HandCommand cmd_{};
  std::array<bool, 4> clamped_{};
  std::uint64_t clamp_count_ = 0, joint_clamp_count_ = 0;
  std::uint64_t stop_cycle_ = 0;
  std::int64_t stop_time_ns_ = 0, silence_at_stop_ns_ = 0, last_valid_at_stop_ns_ = 0;
  double share_at_stop_ = 1;
  int linger_left_ = 0;
  int settle_left_ = 0;
  std::array<JointVec, 4> safe_q_{};
  double safe_lift_ = 0;
  bool safe_open_ = false, holding_at_stop_ = false, safe_moving_ = false;
  std::array<bool, 4> backoff_{};  ///< fingers backing off after a force-limit stop
};

}  // namespace vgrasp
