#include "driver/emulator.h"

#include <arpa/inet.h>
#include <signal.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "core/errors.h"
#include "driver/camera_link.h"
#include "driver/event_log.h"
#include "driver/protocol.h"
#include "driver/udp.h"

namespace vgrasp {

namespace {

constexpr std::int64_t kNsPerS = 1'000'000'000;
constexpr double kPi = 3.14159265358979323846;
constexpr int kMaxDrainPerStep = 4096;              ///< datagrams read per step at most (a flood cannot starve physics)
constexpr std::int64_t kCameraPollNs = 20'000'000;  ///< camera thread's wait for a request
constexpr std::int64_t kCameraFaultPollNs = 1'000'000;  ///< ... when its faults may hold chunks back
constexpr std::int64_t kStallSliceNs = 5'000'000;       ///< an injected stall sleeps in slices (to see `stop`)
constexpr std::uint64_t kCommandSeedSalt = 0x5A17C0DE5EEDULL;
constexpr std::uint64_t kCameraSeedSalt = 0xCA3E5A5EEDULL;

std::int64_t seconds_to_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// --- JSON lines -------------------------------------------------------------------------

const char* mode_name(wire::Mode m) {
  static const char* const kNames[] = {"unknown", "run", "hold", "open"};  // by the Mode's wire value
  const auto i = static_cast<std::size_t>(m);
  return i < std::size(kNames) ? kNames[i] : "unknown";
}

std::string faults_json(const FaultCounters& c) {
  return JsonObject()
      .add("offered", c.offered)
      .add("sent", c.sent)
      .add("dropped", c.dropped)
      .add("delayed", c.delayed)
      .add("duplicated", c.duplicated)
      .add("reordered", c.reordered)
      .add("corrupted", c.corrupted)
      .str();
}

std::string rates_json(const FaultRates& r) {
  return JsonObject()
      .add("loss", r.loss)
      .add("delay", r.delay)
      .add("delay_ms", r.delay_ms)
      .add("duplicate", r.duplicate)
      .add("reorder", r.reorder)
      .add("corrupt", r.corrupt)
      .str();
}

wire::LinkCounters operator+(const wire::LinkCounters& a, const wire::LinkCounters& b) {
  wire::LinkCounters c;
  c.received = a.received + b.received;
  c.accepted = a.accepted + b.accepted;
  c.corrupt = a.corrupt + b.corrupt;
  c.bad_version = a.bad_version + b.bad_version;
  c.wrong_type = a.wrong_type + b.wrong_type;
  c.duplicate = a.duplicate + b.duplicate;
  c.reordered = a.reordered + b.reordered;
  c.late = a.late + b.late;
  c.unauthenticated = a.unauthenticated + b.unauthenticated;
  c.seq_jump = a.seq_jump + b.seq_jump;
  c.off_clock = a.off_clock + b.off_clock;
  c.clock_steps = a.clock_steps + b.clock_steps;
  return c;
}

bool same_sender(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

std::string address_text(const sockaddr_in& a) {
  char b[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a.sin_addr, b, sizeof b);
  return std::string(b) + ":" + std::to_string(ntohs(a.sin_port));
}

}  // namespace

// --- options ----------------------------------------------------------------------------

void EmulatorOptions::validate() const {
  auto bad = [](const std::string& what) { throw InputError("emulator: " + what); };
  if (host.empty()) bad("the host is empty; give an IPv4 address such as 127.0.0.1");
  if (port < 0 || port > 65534)
    bad("the port must be 0 (any) or 1..65534 (the camera takes port + 1), got " + std::to_string(port));
  if (!(command_timeout_s > 0 && command_timeout_s <= 60))
    bad("the command timeout must be in (0, 60] s, got " + num(command_timeout_s));
  if (!(command_max_age_s >= 0 && command_max_age_s <= 60))
    bad("the command age limit must be in [0, 60] s (0: off), got " + num(command_max_age_s));
  faults.validate();
  if (!std::isfinite(stall_at_s)) bad("the stall time must be finite");
  if (!(stall_s >= 0 && stall_s <= 600)) bad("the stall must last 0..600 s, got " + num(stall_s));
  if (stall_at_s >= 0 && !(stall_s > 0)) bad("a stall needs a positive length (--stall-ms)");
  if (!std::isfinite(die_at_s)) bad("the time to die must be finite");
  if (!(duration_s >= 0 && std::isfinite(duration_s)))
    bad("the duration must be >= 0 s (0: until stopped), got " + num(duration_s));
  if (max_catchup_steps < 0 || max_catchup_steps > 1'000'000)
    bad("the catch-up bound must be 0..1000000 steps, got " + std::to_string(max_catchup_steps));
}

// --- stats ------------------------------------------------------------------------------

namespace {

/// The stats' fields, added to a JsonLine (the "stats" event) or a JsonObject.
template <class J>
void stats_fields(J& j, const EmulatorStats& s) {
  const double steps = static_cast<double>(std::max<std::uint64_t>(s.steps, 1));
  j.add("steps", s.steps)
      .add("late_steps", s.late_steps)
      .add("late_share", static_cast<double>(s.late_steps) / steps)
      .add("skipped_steps", s.skipped_steps)
      .add("late_wakeups", s.late_wakeups)
      .add("stalls", s.stalls)
      .add("worst_wake_late_ms", static_cast<double>(s.worst_wake_late_ns) * 1e-6)
      .add("step_us_mean", static_cast<double>(s.step_ns_total) * 1e-3 / steps)
      .add("step_us_max", static_cast<double>(s.step_ns_max) * 1e-3)
      .add("tick_us_mean", static_cast<double>(s.tick_ns_total) * 1e-3 / steps)
      .add("tick_us_max", static_cast<double>(s.tick_ns_max) * 1e-3)
      .add("states_sent", s.states_sent)
      .add("watchdog_holds", s.watchdog_holds)
      .add("mode_changes", s.mode_changes)
      .add("controller_changes", s.controller_changes)
      .add("sessions", s.sessions)
      .add("hellos_answered", s.hellos_answered)
      .add("hellos_ignored", s.hellos_ignored)
      .add("foreign", s.foreign)
      .raw("commands", link_counters_json(s.commands))
      .raw("state_faults", faults_json(s.state_faults))
      .raw("command_faults", faults_json(s.command_faults))
      .raw("camera_faults", faults_json(s.camera_faults))
      .add("frame_requests", s.frame_requests)
      .add("frames_sent", s.frames_sent)
      .add("frames_dropped", s.frames_dropped)
      .add("frame_requests_ignored", s.frame_requests_ignored)
      .add("died", s.died)
      .add("unstable", s.unstable)
      .add("hand_time_s", s.hand_time_s)
      .add("object_z_mm", s.object_z_mm);
}

}  // namespace

std::string emulator_stats_json(const EmulatorStats& s) {
  JsonObject j;
  stats_fields(j, s);
  return j.str();
}

// --- the emulator -----------------------------------------------------------------------

namespace {
/// The event log's path checked first, so an unwritable path is bad input (exit 2).
const std::string& open_log(const std::string& path) {
  if (!path.empty() && path != "-") {
    std::FILE* f = std::fopen(path.c_str(), "a");
    if (!f) throw InputError("emulator: cannot write the log " + path + ": " + std::strerror(errno));
    std::fclose(f);
  }
  return path;
}
}  // namespace

struct HandEmulator::Impl {
  /// What the camera thread needs of the scene: plain data, copied under snap_m.
  struct Snapshot {
    std::int64_t hand_time_ns = 0;
    ObjectPose pose;
    std::array<Eigen::Vector3d, 4> tips{};
  };

  Impl(const Config& c, const TrialSpec& s, const EmulatorOptions& o, Clock* clk)
      : cfg(c), spec(s), opt(o), log(open_log(o.log_path)) {
    clock = clk ? clk : &own_clock;
  }

  Config cfg;
  TrialSpec spec;
  EmulatorOptions opt;
  MonotonicClock own_clock;
  Clock* clock = nullptr;
  SimWorld world;
  std::int64_t period_ns = 1'000'000;

  UdpSocket ctl;
  std::unique_ptr<CameraServer> cam;
  std::unique_ptr<FaultyLink> state_link, command_link, camera_link;
  wire::SequenceFilter filter;
  wire::LinkCounters filter_base{};  ///< counters of earlier controllers (before a reset)
  EventLog log;
  std::int64_t t0_ns = 0;  ///< run()'s start on the clock

  // scene snapshot for the camera thread
  std::vector<Eigen::Vector3d> outline_local;  ///< the object's bottom face in its own frame
  double tip_radius_mm = 6.0;
  std::mutex snap_m;
  Snapshot snap;

  // physics thread's counters, published under stats_m every step
  EmulatorStats st;
  mutable std::mutex stats_m;
  EmulatorStats published;
  // camera thread's counters (under cam_m)
  mutable std::mutex cam_m;
  std::uint64_t frame_requests = 0, frames_sent = 0, frames_dropped = 0;
  FaultCounters camera_fault_counters{};

  std::atomic<bool> cam_stop{false};
  bool ran = false;

  // --- physics thread state ---
  std::array<JointVec, 4> setpoints{};
  std::array<JointVec, 4> hold_q{};
  double lift_sp = 0;
  bool have_mode = false;
  wire::Mode mode = wire::Mode::Hold;
  bool have_command = false;
  bool wd_hold = false;
  std::int64_t first_cmd_ns = 0;
  std::int64_t last_accept_ns = 0;  ///< clock time of the last accepted command
  // The watchdog's time: the emulator's own time awake. Each wake-up adds the time since
  // the previous one, but at most two periods, so a stall of the emulator itself (the
  // host took its processor; the controller was most likely frozen too) does not count
  // against the controller.
  std::int64_t awake_ns = 0;
  std::int64_t prev_wake_ns = 0;
  std::int64_t last_accept_awake_ns = 0;  ///< awake_ns at the last accepted command
  bool have_peer = false;                 ///< a session is pinned
  sockaddr_in peer{};                     ///< the pinned controller
  wire::MacKey session_key{};
  bool have_pending = false;  ///< a HelloAck went out; its sender's first valid command pins it
  sockaddr_in pending_peer{};
  wire::MacKey pending_key{};
  static constexpr std::size_t kNonceMemory = 256;  ///< nonces of authentic Hellos seen (replays are ignored)
  std::array<wire::Nonce, kNonceMemory> nonces{};
  std::size_t nonce_count = 0, nonce_next = 0;
  std::uint64_t version_errors_logged = 0;
  std::uint32_t last_cmd_seq = 0;
  std::uint32_t state_seq = 0;
  bool stall_done = false;
  std::array<std::uint8_t, 2048> rx{};
  std::array<std::uint8_t, wire::kStateBytes> tx{};

  /// An event of the physics thread (EventLog adds the wall time "t").
  JsonLine event(const char* name) const {
    JsonLine j(name);
    j.add("hand_time_s", world.plant->time_s());
    return j;
  }

  /// An event of the camera thread: it may not read the plant, so its time is the snapshot's.
  JsonLine camera_event(const char* name) {
    std::int64_t hand_ns = 0;
    {
      std::lock_guard<std::mutex> lock(snap_m);
      hand_ns = snap.hand_time_ns;
    }
    JsonLine j(name);
    j.add("hand_time_s", static_cast<double>(hand_ns) * 1e-9);
    return j;
  }

  void bind_channels() {
    // Control first; the camera on the control port + 1. With port 0 the kernel picks the
    // control port, and a busy port + 1 means trying another.
    // The ports tried stay bound until the end, so the kernel does not offer them again.
    const int attempts = opt.port == 0 ? 32 : 1;
    std::vector<UdpSocket> tried;
    for (int a = 0; a < attempts; ++a) {
      UdpSocket s;
      s.bind(opt.host, opt.port);
      const int p = s.local_port();
      if (p + 1 > 65535) {
        if (opt.port != 0) throw InputError("emulator: port " + std::to_string(p) + " leaves no port for the camera");
        tried.push_back(std::move(s));
        continue;
      }
      try {
        cam = std::make_unique<CameraServer>(opt.host, p + 1);
      } catch (const InputError&) {
        throw;
      } catch (const Error& e) {
        if (a + 1 == attempts)
          throw Error("emulator: cannot bind the camera channel on port " + std::to_string(p + 1) + ": " + e.what());
        tried.push_back(std::move(s));
        continue;
      }
      ctl = std::move(s);
      return;
    }
    throw Error("emulator: found no pair of free UDP ports (control, control + 1)");
  }

  void publish_snapshot() {
    const Plant& plant = *world.plant;
    Snapshot s;
    s.hand_time_ns = seconds_to_ns(plant.time_s());
    s.pose = plant.object_pose();
    for (int f = 0; f < 4; ++f) s.tips[static_cast<std::size_t>(f)] = plant.fingertip_world_mm(f);
    std::lock_guard<std::mutex> lock(snap_m);
    snap = s;
  }

  void publish_stats() {
    st.commands = filter_base + filter.counters();
    st.state_faults = state_link->counters();
    if (command_link) st.command_faults = command_link->counters();
    st.hand_time_s = world.plant->time_s();
    st.object_z_mm = world.plant->object_pose().position_mm.z();
    std::lock_guard<std::mutex> lock(stats_m);
    published = st;
  }

  // --- camera thread ---
  void camera_loop() {
    const std::int64_t poll = camera_link ? kCameraFaultPollNs : kCameraPollNs;
    while (!cam_stop.load(std::memory_order_relaxed)) {
      std::uint32_t id = 0;
      sockaddr_in from{};
      bool got = false;
      try {
        got = cam->wait_request(poll, id, from);
      } catch (const std::exception& e) {
        log.write(camera_event("camera_error").add("message", e.what()));
        continue;
      }
      if (camera_link) {
        camera_link->flush(monotonic_ns());
        std::lock_guard<std::mutex> lock(cam_m);
        camera_fault_counters = camera_link->counters();
      }
      if (!got) continue;
      Snapshot s;
      {
        std::lock_guard<std::mutex> lock(snap_m);
        s = snap;
      }
      CameraScene scene;
      scene.object_bottom.reserve(outline_local.size());
      for (const Eigen::Vector3d& p : outline_local)
        scene.object_bottom.push_back(s.pose.position_mm + s.pose.rotation * p);
      scene.fingertips = s.tips;
      scene.tip_radius_mm = tip_radius_mm;
      bool sent = false, dropped = false;
      try {
        const std::optional<cv::Mat> img = world.camera->render(scene);
        if (img) {
          cam->send_frame(*img, id, s.hand_time_ns, from, camera_link.get(), monotonic_ns());
          sent = true;
        } else {
          dropped = true;
        }
      } catch (const std::exception& e) {
        log.write(camera_event("camera_error").add("message", e.what()));
      }
      std::lock_guard<std::mutex> lock(cam_m);
      ++frame_requests;
      if (sent) ++frames_sent;
      if (dropped) ++frames_dropped;
      if (camera_link) camera_fault_counters = camera_link->counters();
    }
  }

  // --- physics thread ---
  void apply_setpoints() {
    Plant& plant = *world.plant;
    for (int f = 0; f < 4; ++f) plant.set_joint_targets(f, setpoints[static_cast<std::size_t>(f)]);
    plant.set_lift_mm(lift_sp);
  }

  void capture_measured(std::array<JointVec, 4>& q) const {
    for (int f = 0; f < 4; ++f) q[static_cast<std::size_t>(f)] = world.plant->joint_positions(f);
  }

  bool nonce_seen(const wire::Nonce& n) const {
    for (std::size_t i = 0; i < nonce_count; ++i)
      if (nonces[i] == n) return true;
    return false;
  }

  void remember_nonce(const wire::Nonce& n) {
    nonces[nonce_next] = n;
    nonce_next = (nonce_next + 1) % kNonceMemory;
    nonce_count = std::min(nonce_count + 1, kNonceMemory);
  }

  /// A session is alive while its controller's commands keep the watchdog quiet.
  bool session_alive() const { return have_peer && !wd_hold; }

  /// A Hello: answered when authentic, new, and from the pinned controller or while no
  /// session is alive. Nothing else is ever sent to a sender without a session.
  void on_hello(std::size_t len, const sockaddr_in& from) {
    wire::Hello hello;
    const wire::DecodeError e = wire::decode(rx.data(), len, opt.key, hello);
    if (e != wire::DecodeError::Ok) {
      filter.count_decode_error(e);
      return;
    }
    if (nonce_seen(hello.client_nonce) || (session_alive() && !same_sender(from, peer))) {
      ++st.hellos_ignored;
      remember_nonce(hello.client_nonce);
      return;
    }
    remember_nonce(hello.client_nonce);
    wire::HelloAck ack;
    ack.h.seq = 0;
    ack.h.stamp_ns = clock->now_ns();
    ack.client_nonce = hello.client_nonce;
    wire::random_nonce(ack.server_nonce);
    pending_key = wire::derive_session_key(opt.key, ack.client_nonce, ack.server_nonce);
    pending_peer = from;
    have_pending = true;
    std::array<std::uint8_t, wire::kHelloAckBytes> out{};
    const std::size_t n = wire::encode(ack, opt.key, out.data());
    (void)ctl.send_to(out.data(), n, from);
    ++st.hellos_answered;
    log.write(event("hello").add("from", address_text(from)));
  }

  /// Reads every pending datagram; returns true and the newest accepted command in `cmd`.
  bool drain(std::int64_t now, wire::Command& cmd) {
    bool got = false;
    for (int i = 0; i < kMaxDrainPerStep; ++i) {
      sockaddr_in from{};
      const long n = ctl.receive(rx.data(), rx.size(), &from);
      if (n < 0) break;
      if (static_cast<std::size_t>(n) > rx.size()) {
        filter.count_decode_error(wire::DecodeError::WrongSize);
        continue;
      }
      const auto len = static_cast<std::size_t>(n);
      if (command_link && !command_link->filter_received(rx.data(), len)) continue;  // lost on the way in
      const std::uint8_t version = wire::peek_version(rx.data(), len);
      if (version != 0 && version != wire::kVersion) {
        filter.count_decode_error(wire::DecodeError::BadVersion);
        if (version_errors_logged++ < 10)
          log.write(event("bad_version")
                        .add("from", address_text(from))
                        .add("version", static_cast<long long>(version))
                        .add("message", "a peer speaks protocol version " + std::to_string(version) +
                                            "; this hand controller speaks version " + std::to_string(wire::kVersion) +
                                            " (docs/protocol.md)"));
        continue;
      }
      if (wire::peek_type(rx.data(), len) == static_cast<std::uint8_t>(wire::Type::Hello)) {
        on_hello(len, from);
        continue;
      }
      const bool pinned = have_peer && same_sender(from, peer);
      const bool pending = !pinned && have_pending && same_sender(from, pending_peer);
      if (!pinned && !pending) {
        ++st.foreign;  // no session with this sender: nothing changes, no answer
        continue;
      }
      wire::Command c;
      const wire::DecodeError e = wire::decode(rx.data(), len, pinned ? session_key : pending_key, c);
      if (e != wire::DecodeError::Ok) {
        filter.count_decode_error(e);
        continue;
      }
      if (pending) {
        // The pending session proved itself: pin its sender. Its sequence numbers start
        // afresh, so the filter does too (its counts are kept).
        if (have_peer) {
          ++st.controller_changes;
          log.write(event("controller_changed").add("from", address_text(peer)).add("to", address_text(from)));
        }
        filter_base = filter_base + filter.counters();
        filter.reset();
        peer = from;
        session_key = pending_key;
        have_peer = true;
        have_pending = false;
        ++st.sessions;
        cam->set_session(session_key, peer);
        log.write(event("session").add("controller", address_text(peer)));
      }
      if (filter.check(c.h.seq, c.h.stamp_ns, now) != wire::Verdict::Accepted) continue;
      cmd = c;
      got = true;
    }
    return got;
  }

  void apply_command(const wire::Command& c, std::int64_t now) {
    if (!have_command) {
      have_command = true;
      first_cmd_ns = now;
      log.write(event("first_command")
                    .add("from", address_text(peer))
                    .add("mode", mode_name(c.mode))
                    .add("seq", static_cast<long long>(c.h.seq)));
    }
    if (wd_hold) {
      wd_hold = false;
      log.write(event("watchdog_resume").add("silent_ms", static_cast<double>(now - last_accept_ns) * 1e-6));
    }
    last_accept_ns = now;
    last_accept_awake_ns = awake_ns;
    if (!have_mode || c.mode != mode) {
      if (have_mode) {
        ++st.mode_changes;
        log.write(event("mode").add("from", mode_name(mode)).add("to", mode_name(c.mode)));
      }
      if (c.mode == wire::Mode::Hold) hold_q = setpoints;  // keep the last applied set-points: the grip stays
      have_mode = true;
      mode = c.mode;
    }
    if (c.mode == wire::Mode::Hold) {
      setpoints = hold_q;  // the lift set-point stays
    } else {
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t k = 0; k < 4; ++k) setpoints[f][k] = c.joints[4 * f + k];
      lift_sp = c.lift_mm;
    }
    last_cmd_seq = c.h.seq;
    apply_setpoints();
  }

  void check_watchdog(std::int64_t now) {
    if (!have_command || wd_hold) return;
    if (awake_ns - last_accept_awake_ns <= seconds_to_ns(opt.command_timeout_s)) return;
    wd_hold = true;
    ++st.watchdog_holds;
    if (opt.watchdog_hold == WatchdogHold::Measured && !(have_mode && mode == wire::Mode::Hold)) {
      capture_measured(setpoints);
      apply_setpoints();
    }
    log.write(event("watchdog_hold")
                  .add("silent_ms", static_cast<double>(now - last_accept_ns) * 1e-6)
                  .add("silent_awake_ms", static_cast<double>(awake_ns - last_accept_awake_ns) * 1e-6)
                  .add("holds", opt.watchdog_hold == WatchdogHold::Setpoints ? "setpoints" : "measured"));
  }

  std::uint32_t status(bool late) const {
    std::uint32_t s = 0;
    if (have_mode && mode == wire::Mode::Run && !wd_hold) s |= wire::kStatusRunning;
    if (wd_hold) s |= wire::kStatusWatchdogHold;
    if (late) s |= wire::kStatusStepLate;
    if (have_mode && mode == wire::Mode::Hold) s |= wire::kStatusSafeHold;
    if (have_mode && mode == wire::Mode::Open) s |= wire::kStatusSafeOpen;
    return s;
  }

  /// One step: commands in, watchdog, physics, state out. False when the plant became unstable.
  bool tick(bool late) {
    Plant& plant = *world.plant;
    const std::int64_t t_begin = clock->now_ns();
    wire::Command cmd;
    if (drain(t_begin, cmd))
      apply_command(cmd, t_begin);
    else
      check_watchdog(t_begin);

    const std::int64_t s0 = clock->now_ns();
    plant.step();
    const std::int64_t s1 = clock->now_ns();
    st.step_ns_total += s1 - s0;
    st.step_ns_max = std::max(st.step_ns_max, s1 - s0);
    ++st.steps;
    if (late) ++st.late_steps;
    if (plant.unstable()) return false;
    publish_snapshot();

    if (have_peer) {
      wire::State s;
      s.h.seq = ++state_seq;
      s.h.stamp_ns = clock->now_ns();
      s.hand_time_ns = seconds_to_ns(plant.time_s());
      s.status = status(late);
      s.late_steps = static_cast<std::uint32_t>(std::min<std::uint64_t>(st.late_steps, 0xFFFFFFFFu));
      s.command_seq = last_cmd_seq;
      for (int f = 0; f < 4; ++f) {
        const JointVec q = plant.joint_positions(f);
        for (std::size_t k = 0; k < 4; ++k) s.joints[4 * static_cast<std::size_t>(f) + k] = q[k];
      }
      s.touch_n = plant.touch();
      s.lift_mm = plant.lift_mm();
      const std::size_t n = wire::encode(s, session_key, tx.data());
      state_link->send_to(tx.data(), n, peer, s.h.stamp_ns);
      ++st.states_sent;
    }
    const std::int64_t t_end = clock->now_ns();
    state_link->flush(t_end);
    st.tick_ns_total += t_end - t_begin;
    st.tick_ns_max = std::max(st.tick_ns_max, t_end - t_begin);
    publish_stats();
    return true;
  }

  /// Sleeps `ns` on the clock in slices, watching `stop`.
  void stall_for(std::int64_t ns, const std::atomic<bool>& stop) {
    const std::int64_t end = clock->now_ns() + ns;
    for (std::int64_t t = clock->now_ns(); t < end && !stop.load(std::memory_order_relaxed); t = clock->now_ns())
      clock->sleep_until_ns(std::min(end, t + kStallSliceNs));
  }

  void log_stats() {
    publish_stats();
    JsonLine j("stats");
    stats_fields(j, merged());  // its own hand_time_s
    log.write(j);
  }

  EmulatorStats merged() const {
    EmulatorStats s;
    {
      std::lock_guard<std::mutex> lock(stats_m);
      s = published;
    }
    std::lock_guard<std::mutex> lock(cam_m);
    s.frame_requests = frame_requests;
    s.frames_sent = frames_sent;
    s.frames_dropped = frames_dropped;
    s.frame_requests_ignored = cam->counters().ignored;
    s.camera_faults = camera_fault_counters;
    return s;
  }

  void run(const std::atomic<bool>& stop);
};

HandEmulator::HandEmulator(const Config& cfg, const TrialSpec& scene, const EmulatorOptions& opt, Clock* clock) {
  wire::crypto_init();
  opt.validate();
  impl_ = std::make_unique<Impl>(cfg, scene, opt, clock);
  Impl& m = *impl_;
  m.world = make_world(scene, cfg);
  m.period_ns = std::max<std::int64_t>(1, seconds_to_ns(m.world.plant->timestep_s()));
  const Plant& plant = *m.world.plant;
  m.tip_radius_mm = plant.hand().tip_radius_mm;
  {
    const ObjectPose pose = plant.object_pose();
    for (const Eigen::Vector3d& p : plant.object_bottom_world())
      m.outline_local.push_back(pose.rotation.transpose() * (p - pose.position_mm));
  }
  m.capture_measured(m.setpoints);
  m.hold_q = m.setpoints;
  m.lift_sp = 0;

  m.bind_channels();
  m.ctl.set_receive_buffer(1 << 20);
  m.filter = wire::SequenceFilter(seconds_to_ns(opt.command_max_age_s));
  m.state_link = std::make_unique<FaultyLink>(m.ctl, opt.faults, opt.fault_seed);
  if (opt.faults_both_ways && (opt.faults.loss > 0 || opt.faults.corrupt > 0)) {
    FaultRates in;
    in.loss = opt.faults.loss;
    in.corrupt = opt.faults.corrupt;
    m.command_link = std::make_unique<FaultyLink>(m.ctl, in, opt.fault_seed ^ kCommandSeedSalt);
  }
  if (opt.camera_faults && opt.faults.any())
    m.camera_link = std::make_unique<FaultyLink>(m.cam->socket(), opt.faults, opt.fault_seed ^ kCameraSeedSalt);
  m.publish_snapshot();
  m.publish_stats();
}

HandEmulator::~HandEmulator() = default;

int HandEmulator::control_port() const { return impl_->ctl.local_port(); }
int HandEmulator::camera_port() const { return impl_->cam->port(); }

EmulatorStats HandEmulator::stats() const { return impl_->merged(); }

void HandEmulator::run(const std::atomic<bool>& stop) {
  if (impl_->ran) throw Error("emulator: run() may be called once");
  impl_->ran = true;
  impl_->run(stop);
}

void HandEmulator::Impl::run(const std::atomic<bool>& stop) {
  const std::int64_t P = period_ns;
  t0_ns = clock->now_ns();
  {
    JsonObject scene;
    scene.add("object", spec.outline_mm ? std::string("outline") : spec.object)
        .add("x_mm", spec.position_mm.x())
        .add("y_mm", spec.position_mm.y())
        .add("yaw_deg", spec.yaw_rad * 180.0 / kPi)
        .add("camera_seed", spec.camera_seed)
        .add("noise_seed", spec.noise_seed);
    log.write(event("start")
                  .add("host", opt.host)
                  .add("control_port", static_cast<long long>(ctl.local_port()))
                  .add("camera_port", static_cast<long long>(cam->port()))
                  .raw("scene", scene.str())
                  .add("timestep_s", static_cast<double>(P) * 1e-9)
                  .add("command_timeout_ms", opt.command_timeout_s * 1e3)
                  .add("watchdog_hold", opt.watchdog_hold == WatchdogHold::Setpoints ? "setpoints" : "measured")
                  .raw("faults", rates_json(opt.faults))
                  .add("faults_both_ways", opt.faults_both_ways)
                  .add("camera_faults", opt.camera_faults)
                  .add("fault_seed", static_cast<long long>(opt.fault_seed))
                  .add("stall_at_s", opt.stall_at_s)
                  .add("stall_ms", opt.stall_s * 1e3)
                  .add("die_at_s", opt.die_at_s)
                  .add("duration_s", opt.duration_s)
                  .add("max_catchup_steps", opt.max_catchup_steps)
                  .add("protocol_version", static_cast<long long>(wire::kVersion))
                  .add("insecure", opt.insecure));
    if (opt.insecure)
      log.write(event("warning").add("message",
                                     "INSECURE: --insecure uses the all-zero key everyone knows; any local "
                                     "process can drive this hand. For lab debugging only."));
  }

  // The camera thread runs while run() does, however it ends.
  cam_stop.store(false);
  std::thread camera([this] { camera_loop(); });
  struct Join {
    Impl& m;
    std::thread& t;
    ~Join() {
      m.cam_stop.store(true);
      if (t.joinable()) t.join();
    }
  } join{*this, camera};

  const std::int64_t end_ns =
      opt.duration_s > 0 ? t0_ns + seconds_to_ns(opt.duration_s) : std::numeric_limits<std::int64_t>::max();
  const std::int64_t max_catchup = opt.max_catchup_steps;
  std::int64_t due = t0_ns + P;
  prev_wake_ns = t0_ns;
  while (!stop.load(std::memory_order_relaxed)) {
    clock->sleep_until_ns(due);
    const std::int64_t now = clock->now_ns();
    const std::int64_t late = now - due;
    st.worst_wake_late_ns = std::max(st.worst_wake_late_ns, late);
    if (now >= end_ns || stop.load(std::memory_order_relaxed)) break;

    if (have_command && opt.die_at_s >= 0 && now - first_cmd_ns >= seconds_to_ns(opt.die_at_s)) {
      st.died = true;
      log.write(event("dying").add("after_first_command_s", static_cast<double>(now - first_cmd_ns) * 1e-9));
      log_stats();
      if (opt.die_exits_process) {
        std::fflush(stdout);
        raise(SIGKILL);
        std::_Exit(9);
      }
      return;
    }
    if (have_command && !stall_done && opt.stall_at_s >= 0 && now - first_cmd_ns >= seconds_to_ns(opt.stall_at_s)) {
      stall_done = true;
      log.write(event("stall").add("stall_ms", opt.stall_s * 1e3));
      stall_for(seconds_to_ns(opt.stall_s), stop);
      const std::int64_t back = clock->now_ns();
      ++st.stalls;
      prev_wake_ns = back;  // the stall is the emulator's own: not watchdog time
      due = back + P;       // a stall: the time base moves, nothing is caught up
      log.write(event("stall_end").add("stalled_ms", static_cast<double>(back - now) * 1e-6));
      continue;
    }

    std::int64_t behind = late >= 0 ? late / P : 0;  // further steps due besides this one
    if (behind > 0) ++st.late_wakeups;
    awake_ns += std::min(now - prev_wake_ns, 2 * P);
    prev_wake_ns = now;
    if (behind > max_catchup) {
      const std::int64_t skip = behind - max_catchup;
      st.skipped_steps += static_cast<std::uint64_t>(skip);
      due += skip * P;
      behind = max_catchup;
      log.write(event("steps_skipped")
                    .add("skipped", static_cast<long long>(skip))
                    .add("late_ms", static_cast<double>(late) * 1e-6));
    }
    while (due <= now) {
      const bool step_late = now - due >= P;
      if (!tick(step_late)) {
        st.unstable = true;
        const std::string msg =
            "emulator: MuJoCo became unstable at t = " + num(world.plant->time_s()) +
            " s; lower simulation.servo_kp or simulation.timestep_s, or raise simulation.joint_damping";
        log.write(event("error").add("message", msg));
        log_stats();
        throw Error(msg);
      }
      due += P;
    }
  }
  log_stats();
}

}  // namespace vgrasp
