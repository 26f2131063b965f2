#include "driver/controller.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <future>
#include <memory>
#include <sstream>
#include <thread>

#include "core/errors.h"
#include "driver/camera_link.h"
#include "driver/clock.h"
#include "driver/event_log.h"
#include "driver/rt_hand_io.h"
#include "driver/session.h"
#include "driver/sim_driver.h"
#include "driver/udp_driver.h"
#include "sim/trial.h"

namespace vgrasp {

namespace {

// ---- signals: the handler touches only these static atomics (async-signal-safe, and
// valid whatever the loop's lifetime). The loop polls g_stop and mirrors its cycle count.
std::atomic<bool> g_stop{false};
std::atomic<std::uint64_t> g_cycle{0};
std::atomic<std::uint64_t> g_signal_cycle{0};
std::atomic<bool> g_running{false};  ///< one controller per process at a time

extern "C" void on_stop_signal(int) {
  if (!g_stop.exchange(true)) g_signal_cycle.store(g_cycle.load());  // the stop first, then the cycle it came in
}

/// Installs the stop handlers for the controller's run (when asked) and restores the
/// previous ones after; refuses a second controller in the same process.
class RunGuard {
 public:
  explicit RunGuard(bool signals) : signals_(signals) {
    if (g_running.exchange(true)) throw Error("controller: another controller is running in this process");
    g_stop.store(false);
    g_cycle.store(0);
    g_signal_cycle.store(0);
    if (!signals_) return;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sa.sa_flags = SA_RESTART;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~RunGuard() {
    if (signals_) {
      sigaction(SIGINT, &old_int_, nullptr);
      sigaction(SIGTERM, &old_term_, nullptr);
    }
    g_running.store(false);
  }
  RunGuard(const RunGuard&) = delete;
  RunGuard& operator=(const RunGuard&) = delete;

 private:
  bool signals_;
  struct sigaction old_int_ {
  }, old_term_{};
};

/// mlockall for the run, undone after it -- unless memory was locked before it began
/// (the host program's own locks are left alone).
class MemoryLock {
 public:
  bool lock(std::string& error) {
    locked_before_ = vm_locked_kb() > 0;
    locked_ = lock_memory(error);
    return locked_;
  }
  ~MemoryLock() {
    if (locked_ && !locked_before_) munlockall();
  }

 private:
  static long vm_locked_kb() {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (f == nullptr) return 0;
    char line[256];
    long kb = 0;
    while (std::fgets(line, sizeof line, f) != nullptr)
      if (std::sscanf(line, "VmLck: %ld kB", &kb) == 1) break;
    std::fclose(f);
    return kb;
  }
  bool locked_ = false, locked_before_ = false;
};

}  // namespace

void add_timing(JsonObject& j, const TimingSummary& t) {
  j.add("cycles", static_cast<long long>(t.cycles))
      .add("deadline_misses", static_cast<long long>(t.deadline_misses))
      .add("stalls", static_cast<long long>(t.stalls))
      .add("late_p50_us", t.late_p50_us)
      .add("late_p99_us", t.late_p99_us)
      .add("late_p999_us", t.late_p999_us)
      .add("late_worst_us", t.late_worst_us)
      .add("jitter_p50_us", t.jitter_p50_us)
      .add("jitter_p99_us", t.jitter_p99_us)
      .add("jitter_p999_us", t.jitter_p999_us)
      .add("jitter_worst_us", t.jitter_worst_us)
      .add("worst_cycle", static_cast<long long>(t.worst_cycle))
      .add("compute_p50_us", t.compute_p50_us)
      .add("compute_p99_us", t.compute_p99_us);
  // [[upper edge us (null: beyond the last), cycles], ...]
  std::string h = "[";
  for (std::size_t i = 0; i < t.jitter_histogram.size(); ++i) {
    char edge[32] = "null";
    if (i < CycleTiming::kBinEdgesUs.size()) std::snprintf(edge, sizeof edge, "%g", CycleTiming::kBinEdgesUs[i]);
    h += std::string(i ? ", [" : "[") + edge + ", " + std::to_string(t.jitter_histogram[i]) + "]";
  }
  j.raw("jitter_histogram_us", h + "]");
}

namespace {

std::string timing_json(const TimingSummary& t) {
  JsonObject j;
  add_timing(j, t);
  return j.str();
}

RtSettings settings_of(const Config& cfg, const HandKinematics& kin) {
  const DriverConfig& d = cfg.driver;
  RtSettings s;
  auto ns = [](double ms) { return static_cast<std::int64_t>(std::llround(ms * 1e6)); };
  s.period_ns = ns(d.period_ms);
  s.link_timeout_ns = ns(d.link_timeout_ms);
  s.degraded_window_cycles = std::max(1, static_cast<int>(std::lround(d.degraded_window_ms / d.period_ms)));
  s.degraded_min_share = d.degraded_min_share;
  s.vision_timeout_ns = ns(d.vision_timeout_ms);
  s.force_limit_n = d.force_limit_n;
  s.force_clamp_n = d.force_clamp_n;
  s.stall_threshold_ns = ns(d.stall_threshold_ms);
  s.safe_linger_cycles = static_cast<int>(std::lround(d.safe_linger_ms / d.period_ms));
  s.safe_mode = d.safe_state == "open" ? wire::Mode::Open : wire::Mode::Hold;
  s.stop_flag = &g_stop;
  s.cycle_mirror = &g_cycle;
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double margin = d.joint_margin_deg * kDeg;
  const double tolerance = d.joint_stop_tolerance_deg * kDeg;
  // The safety layer (docs/driver.md): command limits, monitors, the safe state.
  s.joint_speed_max = d.joint_speed_max_rad_s;
  s.joint_accel_max = d.joint_accel_max_rad_s2;
  s.joint_jerk_max = d.joint_jerk_max_rad_s3;
  s.lift_min_mm = d.lift_min_mm;
  s.lift_max_mm = d.lift_max_mm;
  s.lift_speed_max = d.lift_speed_max_mm_s;
  s.lift_accel_max = d.lift_accel_max_mm_s2;
  s.joint_speed_stop = d.joint_speed_stop_rad_s;
  s.max_state_age_ns = ns(d.max_state_age_ms);
  s.overrun_max_stall_ns = ns(d.overrun_max_stall_ms);
  s.overrun_window_ns = ns(d.overrun_window_ms);
  s.overrun_max_late = d.overrun_max_late;
  s.force_filter_n = d.force_filter_n;
  s.force_filter_m = d.force_filter_m;
  s.tactile_negative_n = d.tactile_negative_n;
  s.stuck_zero_n = d.tactile_stuck_n;
  s.press_error_rad = d.press_error_deg * kDeg;
  s.stuck_cycles = std::max(1, static_cast<int>(std::lround(d.tactile_stuck_ms / d.period_ms)));
  s.send_fail_cycles = d.send_fail_cycles;
  s.holding_n = d.holding_n;
  s.open_releases_object = d.open_releases_object;
  s.safe_lower = d.safe_lift == "lower";
  s.safe_lower_speed = d.safe_lower_speed_mm_s;
  s.backoff_speed = d.backoff_speed_rad_s;
  // Braking from full speed, backing off or lowering: the safe state's motion gets the
  // time it needs (lowering from the top at the configured speed), plus a second.
  s.safe_settle_max_cycles =
      static_cast<int>(std::lround((1000.0 + 1000.0 * d.lift_max_mm / d.safe_lower_speed_mm_s) / d.period_ms));
  for (int f = 0; f < 4; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    const FingerGeometry& g = kin.finger(f).geometry();
    for (std::size_t j = 0; j < 4; ++j) {
      s.q_min[fi][j] = g.q_min[j] + margin;
      s.q_max[fi][j] = std::max(s.q_min[fi][j], g.q_max[j] - margin);
      s.q_stop_min[fi][j] = g.q_min[j] - tolerance;
      s.q_stop_max[fi][j] = g.q_max[j] + tolerance;
    }
    JointVec q = g.q_comfort;
    if (!kin.finger(f).inverse(g.start_mm, q))
      throw Error("controller: the " + g.name + "'s start is out of its reach");
    s.q_open[fi] = q;
  }
  return s;
}

}  // namespace

TimingSummary summarize(const CycleTiming& t) {
  TimingSummary s;
  s.cycles = t.cycles();
  s.deadline_misses = t.misses();
  s.stalls = t.stalls();
  s.worst_cycle = t.worst_cycle();
  s.jitter_histogram = t.jitter_histogram();
  s.late_p50_us = percentile(t.lateness_us(), 50);
  s.late_p99_us = percentile(t.lateness_us(), 99);
  s.late_p999_us = percentile(t.lateness_us(), 99.9);
  s.late_worst_us = t.worst_lateness_us();
  s.jitter_p50_us = percentile(t.jitter_us(), 50);
  s.jitter_p99_us = percentile(t.jitter_us(), 99);
  s.jitter_p999_us = percentile(t.jitter_us(), 99.9);
  s.jitter_worst_us = t.worst_jitter_us();
  s.compute_p50_us = percentile(t.compute_us(), 50);
  s.compute_p99_us = percentile(t.compute_us(), 99);
  return s;
}

BareLoopResult run_bare_loop(double period_ms, double seconds, bool fifo, int priority) {
  if (!(period_ms >= 0.1 && period_ms <= 100)) throw InputError("bare loop: the period must be 0.1..100 ms");
  if (!(seconds > 0 && seconds <= 3600)) throw InputError("bare loop: the duration must be 0 < seconds <= 3600");
  if (priority < 1 || priority > 99) throw InputError("bare loop: the SCHED_FIFO priority must be 1..99");
  // The same grants as the controller's real-time thread, undone afterwards.
  RealtimeGrant g;
  MemoryLock memory;
  int old_policy = SCHED_OTHER;
  sched_param old_param{};
  pthread_getschedparam(pthread_self(), &old_policy, &old_param);
  if (fifo) {
    g.mlockall = memory.lock(g.mlock_error);
    g.sched_fifo = set_fifo(priority, g.sched_error);
  }
  prefault_stack();
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_ms * 1e6));
  const auto cycles = static_cast<std::uint64_t>(seconds * 1e3 / period_ms);
  BareLoopResult r;
  r.timing = summarize(bare_sleep_loop(period_ns, cycles, 2'000'000));
  if (g.sched_fifo) pthread_setschedparam(pthread_self(), old_policy, &old_param);
  r.sched_fifo = g.sched_fifo;
  r.mlockall = g.mlockall;
  return r;
}

std::string BareLoopResult::to_json() const {
  JsonLine j("bare_loop");
  j.add("sched_fifo", sched_fifo).add("mlockall", mlockall);
  add_timing(j, timing);
  return j.str();
}

std::string result_json(const ControllerResult& r) {
  JsonObject j;
  j.add("exit_code", r.exit_code)
      .add("outcome", r.outcome)
      .add("reason", r.reason)
      .add("stop", stop_reason_name(r.stop))
      .add("stop_cycle", static_cast<long long>(r.stop_cycle))
      .add("silence_at_stop_ms", r.silence_at_stop_ms)
      .add("since_last_valid_ms", r.since_last_valid_ms)
      .add("share_at_stop", r.share_at_stop)
      .add("signal_cycle", static_cast<long long>(r.signal_cycle))
      .add("wall_s", r.wall_s)
      .add("events_dropped", static_cast<long long>(r.events_dropped))
      .add("limited_cycles", static_cast<long long>(r.limited_cycles))
      .add("stale_states", static_cast<long long>(r.stale_states));
  JsonObject rt;
  rt.add("sched_fifo", r.realtime.sched_fifo)
      .add("mlockall", r.realtime.mlockall)
      .add("stack_prefaulted", r.realtime.stack_prefaulted)
      .add("priority", r.realtime.priority);
  j.raw("realtime", rt.str());
  j.raw("link", link_counters_json(r.link));
  j.raw("timing", timing_json(r.timing));
  if (r.report) {
    const ExecutionReport& e = *r.report;
    std::string phases = "[";
    for (std::size_t i = 0; i < e.phases.size(); ++i) {
      const PhaseReport& p = e.phases[i];
      JsonObject pj;
      pj.add("name", p.name).add("ok", p.ok).add("start_s", p.start_s).add("end_s", p.end_s).add("message", p.message);
      phases += (i ? ", " : "") + pj.str();
    }
    phases += "]";
    JsonObject ej;
    ej.add("strategy", strategy_name(e.strategy))
        .add("grasped", e.grasped)
        .add("manipulated", e.manipulated)
        .add("failed_phase", e.failed_phase)
        .add("failure", e.failure)
        .add("frames", e.frames)
        .add("dropped_frames", e.dropped_frames)
        .add("grip_n", e.grip_n)
        .raw("phases", phases);
    j.raw("execution", ej.str());
  }
  return j.str();
}

namespace {

// ---- the steps of run_controller, in the order it takes them -------------------------------

/// The driver, the camera and the clock: the in-process simulated world (lockstep,
/// simulated time) or the UDP link to a hand controller and its camera (wall clock).
/// Neither copied nor moved: `frames` refers to the camera it owns.
class DriverSide {
 public:
  DriverSide(const Config& cfg, double period_s, EventLog& log) {
    if (cfg.driver.driver == "sim")
      open_sim(cfg, period_s);
    else
      open_udp(cfg, log);
  }
  DriverSide(const DriverSide&) = delete;
  DriverSide& operator=(const DriverSide&) = delete;

  HandDriver* driver = nullptr;
  FrameSource frames;
  std::unique_ptr<Clock> clock;

 private:
  void open_sim(const Config& cfg, double period_s) {
    world_ = std::make_unique<SimWorld>(make_world(scene_trial(cfg.scene), cfg));
    const double steps = period_s / cfg.simulation.timestep_s;
    const int n = static_cast<int>(std::lround(steps));
    if (n < 1 || std::abs(steps - n) > 1e-6)
      throw ConfigError(
          "driver.period_ms: with the sim driver the period must be a whole number of "
          "simulation.timestep_s steps, got " +
          std::to_string(cfg.driver.period_ms) + " ms");
    sim_driver_ = std::make_unique<SimDriver>(*world_->plant, n);
    sim_io_ = std::make_unique<SimulatedHandIO>(*world_->plant, *world_->camera, 1);
    driver = sim_driver_.get();
    SimulatedHandIO* io = sim_io_.get();
    frames = [io]() { return io->capture(); };
    clock = std::make_unique<ManualClock>();
  }
  void open_udp(const Config& cfg, EventLog& log) {
    const DriverConfig& d = cfg.driver;
    const UdpEndpoint ep = parse_udp_url(d.driver);
    const wire::MacKey key = resolve_link_key(d.key_file, d.insecure, "driver");
    if (d.insecure)
      log.write(JsonLine("warning").add("message",
                                        "INSECURE: driver.insecure uses the all-zero key everyone knows; "
                                        "any local process can impersonate the hand. Lab debugging only."));
    udp_driver_ = std::make_unique<UdpDriver>(ep.host, ep.port, static_cast<std::int64_t>(d.max_packet_age_ms * 1e6),
                                              key, static_cast<std::int64_t>(d.handshake_timeout_ms * 1e6));
    if (!udp_driver_->handshake_failure().empty())
      log.write(JsonLine("handshake_failed").add("message", udp_driver_->handshake_failure()));
    camera_ = std::make_unique<CameraClient>(ep.host, ep.port + 1, udp_driver_->session_key(), cfg.camera.width,
                                             cfg.camera.height);
    driver = udp_driver_.get();
    const auto timeout_ns = static_cast<std::int64_t>(d.camera_timeout_ms * 1e6);
    CameraClient* camera = camera_.get();
    frames = [camera, timeout_ns]() { return camera->capture(timeout_ns); };
    clock = std::make_unique<MonotonicClock>();
  }

  std::unique_ptr<SimWorld> world_;
  std::unique_ptr<SimulatedHandIO> sim_io_;  // only for rendering the simulated camera
  std::unique_ptr<SimDriver> sim_driver_;
  std::unique_ptr<UdpDriver> udp_driver_;
  std::unique_ptr<CameraClient> camera_;
};

/// One of the loop's events as a line of the event log.
void log_loop_event(EventLog& log, const RealTimeLoop& loop, const DriverConfig& d, const RtEvent& e) {
  switch (e.kind) {
    case RtEvent::Stall:
      log.write(JsonLine("stall").add("cycle", static_cast<long long>(e.cycle)).add("late_ms", e.a));
      break;
    case RtEvent::Deadline:
      log.write(JsonLine("deadline_miss").add("cycle", static_cast<long long>(e.cycle)).add("overrun_ms", e.a));
      break;
    case RtEvent::ForceClamp:
      log.write(JsonLine("force_clamp")
                    .add("cycle", static_cast<long long>(e.cycle))
                    .add("finger", kFingerNames[static_cast<std::size_t>(e.a)])
                    .add("force_n", e.b));
      break;
    case RtEvent::SafeState:
      log.write(JsonLine("safe_state")
                    .add("cycle", static_cast<long long>(e.cycle))
                    .add("reason", stop_reason_name(static_cast<StopReason>(static_cast<int>(e.a))))
                    .add("silence_ms", e.b)
                    .add("mode", d.safe_state)
                    .add("lift", d.safe_lift)
                    .add("holding", loop.holding_at_stop()));
      break;
    case RtEvent::Stopped:
      log.write(JsonLine("loop_stopped").add("cycle", static_cast<long long>(e.cycle)));
      break;
    case RtEvent::BadSetpoint:
      log.write(JsonLine("bad_setpoint").add("cycle", static_cast<long long>(e.cycle)));
      break;
    case RtEvent::StaleState:
      log.write(JsonLine("stale_state").add("cycle", static_cast<long long>(e.cycle)).add("age_ms", e.a));
      break;
    case RtEvent::StopDetail: {
      JsonLine j("stop_detail");
      j.add("cycle", static_cast<long long>(e.cycle)).add("value", e.b);
      const StopReason r = loop.stop_reason();
      const auto what = static_cast<std::size_t>(e.a);
      if (r == StopReason::JointLimit || r == StopReason::JointSpeed)
        j.add("finger", kFingerNames[what / 4 % 4]).add("joint", static_cast<int>(what % 4));
      else if (what < 4)
        j.add("finger", kFingerNames[what]);
      log.write(j);
      break;
    }
  }
}

/// The logger thread: drains the loop's events into the event log every 5 ms while the
/// run lasts, and once more when it is stopped (stop(), or leaving the scope).
class EventDrain {
 public:
  EventDrain(EventLog& log, RealTimeLoop& loop, const DriverConfig& d) {
    thread_ = std::thread([this, &log, &loop, &d]() {
      auto drain = [&]() {
        RtEvent e;
        while (loop.next_event(e)) log_loop_event(log, loop, d, e);
      };
      while (running_.load()) {
        drain();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      drain();
    });
  }
  ~EventDrain() { stop(); }
  EventDrain(const EventDrain&) = delete;
  EventDrain& operator=(const EventDrain&) = delete;
  void stop() {
    running_.store(false);
    if (thread_.joinable()) thread_.join();
  }

 private:
  std::atomic<bool> running_{true};
  std::thread thread_;
};

/// The real-time thread of a UDP run: SCHED_FIFO and locked memory as granted, then the
/// loop's cycles once told to go. Whatever happens on the caller's thread, leaving the
/// scope stops it and joins it (and then undoes the memory lock).
class RtThread {
 public:
  RtThread(RealTimeLoop& loop, Clock& clock) : loop_(loop), clock_(clock) {}
  ~RtThread() {
    if (!thread_.joinable()) return;
    if (go_.load() == 0) go_.store(-1);
    loop_.abort_internal();
    thread_.join();
  }
  RtThread(const RtThread&) = delete;
  RtThread& operator=(const RtThread&) = delete;

  /// Starts the thread, which then waits for go() or cancel(); returns what the system granted.
  RealtimeGrant start(const DriverConfig& d) {
    RealtimeGrant g;
    g.priority = d.rt_priority;
    if (d.sched_fifo)
      g.mlockall = memory_.lock(g.mlock_error);
    else
      g.mlock_error = g.sched_error = "driver.sched_fifo is false";
    std::future<RealtimeGrant> grant = granted_.get_future();
    thread_ = std::thread([this, g, fifo = d.sched_fifo, priority = d.rt_priority]() mutable {
      if (fifo) g.sched_fifo = set_fifo(priority, g.sched_error);
      prefault_stack();
      g.stack_prefaulted = true;
      granted_.set_value(g);
      while (go_.load() == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (go_.load() < 0) return;
      loop_.start(clock_.now_ns());
      while (loop_.cycle()) {
      }
    });
    return grant.get();
  }
  void go() { go_.store(1); }
  /// Leaves without running the loop.
  void cancel() {
    go_.store(-1);
    thread_.join();
  }
  /// Waits for the loop to end.
  void join() { thread_.join(); }

 private:
  RealTimeLoop& loop_;
  Clock& clock_;
  MemoryLock memory_;
  std::promise<RealtimeGrant> granted_;
  std::atomic<int> go_{0};  // 0: wait, 1: run the loop, -1: leave without running it
  std::thread thread_;
};

/// The run's last line in the event log.
void log_end(EventLog& log, const ControllerResult& res) {
  log.write(JsonLine("end")
                .add("exit_code", res.exit_code)
                .add("outcome", res.outcome)
                .add("reason", res.reason)
                .add("stop", stop_reason_name(res.stop))
                .add("stop_cycle", static_cast<long long>(res.stop_cycle))
                .add("silence_at_stop_ms", res.silence_at_stop_ms)
                .add("signal_cycle", static_cast<long long>(res.signal_cycle)));
}

/// Starts the real-time thread and logs what it was granted. False (and `res` the
/// refusal, logged) when real time is required and was not granted.
bool start_realtime(RtThread& rt, const DriverConfig& d, EventLog& log, ControllerResult& res) {
  res.realtime = rt.start(d);
  JsonLine rl("realtime");
  rl.add("mode", "thread")
      .add("sched_fifo", res.realtime.sched_fifo)
      .add("mlockall", res.realtime.mlockall)
      .add("stack_prefaulted", res.realtime.stack_prefaulted)
      .add("priority", d.rt_priority);
  if (!res.realtime.all()) rl.add("warning", "running without " + res.realtime.missing());
  log.write(rl);
  if (!res.realtime.all() && d.require_realtime) {
    rt.cancel();
    res.exit_code = kExitRefusedRealtime;
    res.outcome = "refused";
    res.reason = "driver.require_realtime is set and the system did not grant " + res.realtime.missing();
    log.write(JsonLine("end").add("exit_code", res.exit_code).add("outcome", res.outcome).add("reason", res.reason));
    return false;
  }
  if (!res.realtime.all())
    std::fprintf(stderr, "vgrasp-controller: warning: running without %s\n", res.realtime.missing().c_str());
  rt.go();
  return true;
}

/// What the vision/servo thread's work ended with.
struct WorkOutcome {
  std::optional<ExecutionReport> report;
  std::string hand_stopped;  ///< the hand stopped under the work (HandStopped)
  std::string internal;      ///< the work itself failed (the hand was stopped safely first)
};

/// The vision/servo work, on this thread: the grasp (or holding the hand for opt.idle_s).
WorkOutcome run_work(const Config& cfg, const ControllerOptions& opt, const HandKinematics& kin, RealTimeLoop& loop,
                     RtHandIO& io, EventLog& log, double period_s, bool sim) {
  WorkOutcome w;
  try {
    io.wait_for_hand(opt.first_state_timeout_s + 1.0);
    if (opt.idle_s > 0) {
      const auto n = static_cast<std::uint64_t>(std::llround(opt.idle_s / period_s));
      if (sim) {
        for (std::uint64_t i = 0; i < n && loop.running(); ++i) loop.cycle();
      } else {
        const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.idle_s);
        while (loop.running() && std::chrono::steady_clock::now() < until)
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
    } else {
      GraspExecutor exec(cfg, kin, io);
      exec.set_phase_hook([&](const PhaseReport& p, bool begun) {
        JsonLine j(begun ? "phase_begin" : "phase_end");
        j.add("phase", p.name).add("hand_time_s", begun ? p.start_s : p.end_s);
        if (!begun) j.add("ok", p.ok).add("message", p.message);
        log.write(j);
      });
      w.report = cfg.execution.strategy == "tactile" ? exec.run_tactile() : exec.run_vision();
    }
  } catch (const HandStopped& s) {
    w.hand_stopped = s.what();
    log.write(JsonLine("hand_stopped").add("message", w.hand_stopped));
  } catch (const std::exception& e) {
    // A failure of the vision/servo thread itself: the hand is stopped safely first.
    w.internal = e.what();
    loop.abort_internal();
    log.write(JsonLine("internal_error").add("message", w.internal));
  }
  return w;
}

/// The loop's and the link's account of the run, into `res`.
void collect_loop_account(ControllerResult& res, const RealTimeLoop& loop, const HandDriver& driver) {
  res.stop = loop.stop_reason();
  res.stop_cycle = loop.stop_cycle();
  res.silence_at_stop_ms = static_cast<double>(loop.silence_at_stop_ns()) * 1e-6;
  res.share_at_stop = loop.share_at_stop();
  res.since_last_valid_ms = static_cast<double>(loop.stop_time_ns() - loop.last_valid_at_stop_ns()) * 1e-6;
  res.signal_cycle = g_stop.load() ? g_signal_cycle.load() : 0;
  res.link = driver.counters();
  res.timing = summarize(loop.timing());
  res.events_dropped = loop.events_dropped();
  res.limited_cycles = loop.limited_cycles();
  res.stale_states = loop.stale_states();
}

/// The exit code, outcome and reason (the README's table): an internal failure first,
/// then a safety stop (the loop's, then one the work met), then the execution's failure.
void map_exit_code(ControllerResult& res, const WorkOutcome& w) {
  const std::optional<ExecutionReport>& report = w.report;
  if (!w.internal.empty()) {
    res.exit_code = kExitInternal;
    res.outcome = "internal error";
    res.reason = w.internal;
  } else if (is_safety_stop(res.stop)) {
    res.exit_code = kExitSafetyStop;
    res.outcome = "safety stop";
    res.reason = stop_reason_name(res.stop);
    if (res.stop == StopReason::HandFault)
      res.reason += ": MuJoCo became unstable; lower simulation.servo_kp or simulation.timestep_s";
  } else if (!w.hand_stopped.empty()) {
    res.exit_code = kExitSafetyStop;
    res.outcome = "safety stop";
    res.reason = w.hand_stopped;
  } else if (report && !report->failure.empty()) {
    const bool infeasible =
        (report->plan && !report->plan->feasible) || report->failure.find("no feasible grasp") != std::string::npos;
    res.exit_code = infeasible ? kExitInfeasible : kExitExecutionFailed;
    res.outcome = infeasible ? "no feasible grasp" : "execution failed";
    res.reason = report->failed_phase + ": " + report->failure;
  } else {
    res.exit_code = kExitOk;
    res.outcome = "success";
  }
}

/// The loop's settings for this run (the safety layer left out only for an idle benchmark).
RtSettings run_settings(const Config& cfg, const HandKinematics& kin, const ControllerOptions& opt) {
  RtSettings settings = settings_of(cfg, kin);
  if (opt.bench_without_safety_layer) {
    if (!(opt.idle_s > 0)) throw InputError("controller: the safety layer can only be left out of an idle benchmark");
    settings.limiter = false;
  }
  settings.first_state_timeout_ns = static_cast<std::int64_t>(opt.first_state_timeout_s * 1e9);
  return settings;
}

}  // namespace

ControllerResult run_controller(const Config& cfg_in, const ControllerOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  Config cfg = cfg_in;
  cfg.validate();
  if (cfg.execution.seed == "given")
    throw ConfigError("execution.seed: the controller finds the object in the image itself; use \"auto\"");
  const DriverConfig& d = cfg.driver;
  const bool sim = d.driver == "sim";

  RunGuard guard(opt.handle_signals);
  EventLog log(d.log);
  ControllerResult res;
  const HandKinematics kin(default_hand_geometry());
  const RtSettings settings = run_settings(cfg, kin, opt);
  const double period_s = d.period_ms * 1e-3;
  DriverSide io_side(cfg, period_s, log);

  // Samples for percentiles: at most ten minutes' worth (the histogram and counts cover all).
  const std::size_t samples = std::min<std::size_t>(opt.timing_samples, static_cast<std::size_t>(600.0 / period_s));
  RealTimeLoop loop(*io_side.driver, *io_side.clock, settings, samples);
  log.write(JsonLine("start")
                .add("driver", d.driver)
                .add("period_ms", d.period_ms)
                .add("strategy", cfg.execution.strategy)
                .add("idle_s", opt.idle_s)
                .add("link_timeout_ms", d.link_timeout_ms)
                .add("safe_state", d.safe_state));
  EventDrain logger(log, loop, d);

  // The real-time thread (udp) or lockstep (sim: this thread steps the loop).
  RtThread rt(loop, *io_side.clock);
  if (sim) {
    loop.start(io_side.clock->now_ns());
    log.write(
        JsonLine("realtime").add("mode", "lockstep").add("note", "sim driver: simulated time, no real-time thread"));
  } else if (!start_realtime(rt, d, log, res)) {
    return res;
  }

  RtHandIO io(loop, io_side.frames, period_s, sim);
  const WorkOutcome work = run_work(cfg, opt, kin, loop, io, log, period_s, sim);
  io.finish();
  if (sim) {
    while (loop.cycle()) {
    }
  } else {
    rt.join();
  }
  logger.stop();

  collect_loop_account(res, loop, *io_side.driver);
  res.report = work.report;
  map_exit_code(res, work);
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  log.write(JsonLine("link").raw("counters", link_counters_json(res.link)));
  log.write(JsonLine("timing").raw("summary", timing_json(res.timing)));
  log.write(JsonLine("safety")
                .add("limited_cycles", static_cast<long long>(res.limited_cycles))
                .add("stale_states", static_cast<long long>(res.stale_states))
                .add("events_dropped", static_cast<long long>(res.events_dropped)));
  log_end(log, res);
  return res;
}

}  // namespace vgrasp
