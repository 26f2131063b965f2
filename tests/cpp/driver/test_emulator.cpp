// The emulated hand controller (driver/emulator.h): run in a thread in-process, driven by
// a client socket on loopback. Wall-clock tests only assert what survives host stalls of
// tens of milliseconds (eventual states, generous bounds); the catch-up and skip logic is
// tested on an injected clock, exactly.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../test_support.h"
#include "control/leds.h"
#include "core/errors.h"
#include "core/profiles.h"
#include "driver/camera_link.h"
#include "driver/clock.h"
#include "driver/emulator.h"
#include "driver/link.h"
#include "driver/protocol.h"
#include "driver/udp.h"
#include "hand/kinematics.h"
#include "sim/trial.h"
#include "wire_support.h"

namespace vgrasp {
namespace {

/// The exact world (realism profile "ideal"): a joint reading then is the true angle, with
/// no zero offset, play or lag between command and reading.
vgrasp::Config ideal_world() {
  vgrasp::Config c;
  vgrasp::apply_profile(c, "ideal");
  return c;
}

using Joints16 = std::array<double, 16>;
const wire::MacKey kKey = wiretest::test_key();

std::string read_text(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The fingers' start postures, finger-major (what the plant starts at).
Joints16 start_posture() {
  const HandKinematics kin(default_hand_geometry());
  Joints16 q{};
  for (int f = 0; f < 4; ++f) {
    JointVec j{};
    EXPECT_TRUE(kin.finger(f).inverse(kin.geometry().fingers[static_cast<std::size_t>(f)].start_mm, j));
    for (std::size_t k = 0; k < 4; ++k) q[4 * static_cast<std::size_t>(f) + k] = j[k];
  }
  return q;
}

/// The emulator running in a thread; stopped and joined on destruction.
struct Running {
  explicit Running(const EmulatorOptions& opt, const Config& cfg = {}, const TrialSpec& scene = {})
      : emu(cfg, scene, opt) {
    thread = std::thread([this] {
      try {
        emu.run(stop);
      } catch (const std::exception& e) {
        error = e.what();
      }
    });
  }
  ~Running() { finish(); }
  void finish() {
    stop.store(true);
    if (thread.joinable()) thread.join();
  }
  std::atomic<bool> stop{false};
  HandEmulator emu;
  std::string error;
  std::thread thread;
};

/// The controller's side of the control channel (after the session handshake, unless told not to).
struct Client {
  explicit Client(int port, bool handshake = true) {
    sock.connect("127.0.0.1", port);
    sock.set_receive_buffer(1 << 20);
    if (handshake) session = wiretest::client_handshake(sock, kKey);
  }
  void send(wire::Mode mode, const Joints16& q, double lift_mm = 0) {
    wire::Command c;
    c.h.seq = ++seq;
    c.h.stamp_ns = monotonic_ns();
    c.mode = mode;
    c.heartbeat = seq;
    c.joints = q;
    c.lift_mm = lift_mm;
    const std::size_t n = wire::encode(c, session, last_command.data());
    sock.send(last_command.data(), n);
  }
  /// Reads every pending datagram through the filter; calls `on` for each accepted state.
  void receive(const std::function<void(const wire::State&)>& on = {}) {
    std::uint8_t buf[512];
    for (;;) {
      const long n = sock.receive(buf, sizeof buf);
      if (n < 0) return;
      ++datagrams;
      wire::State s;
      const wire::DecodeError e = wire::decode(buf, static_cast<std::size_t>(n), session, s);
      if (e != wire::DecodeError::Ok) {
        filter.count_decode_error(e);
        continue;
      }
      if (filter.check(s.h.seq, s.h.stamp_ns, monotonic_ns()) != wire::Verdict::Accepted) continue;
      if (have_last) {
        EXPECT_GT(s.h.seq, last.h.seq);
        EXPECT_GE(s.hand_time_ns, last.hand_time_ns);
      }
      last = s;
      have_last = true;
      if (on) on(s);
    }
  }
  /// For `seconds`: sends `mode`/`q` every ~2 ms (when `send_commands`) and receives;
  /// stops early when `until` returns true for an accepted state. Returns whether it did.
  bool drive(double seconds, bool send_commands, wire::Mode mode, const Joints16& q,
             const std::function<bool(const wire::State&)>& until = {}) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    bool met = false;
    while (!met && std::chrono::steady_clock::now() < end) {
      if (send_commands) send(mode, q);
      sock.wait_readable(2'000'000);
      receive([&](const wire::State& s) {
        if (until && until(s)) met = true;
      });
    }
    return met;
  }

  UdpSocket sock;
  wire::MacKey session{};
  std::array<std::uint8_t, wire::kCommandBytes> last_command{};
  std::uint32_t seq = 0;
  wire::SequenceFilter filter;
  wire::State last;
  bool have_last = false;
  std::uint64_t datagrams = 0;
};

EmulatorOptions quiet_options() {
  EmulatorOptions o;
  o.die_exits_process = false;
  o.key = kKey;
  return o;
}

/// A controller whose session is pinned (it has had a state back), for the camera.
std::unique_ptr<Client> pinned_client(int port) {
  auto c = std::make_unique<Client>(port);
  const Joints16 q = start_posture();
  EXPECT_TRUE(c->drive(2.0, true, wire::Mode::Hold, q, [](const wire::State&) { return true; }));
  return c;
}

TEST(Emulator, RunCommandsAreTrackedAndStatesDecode) {
  Running r(quiet_options(), ideal_world());  // exact joints: the readings track the commands
  ASSERT_GT(r.emu.control_port(), 0);
  EXPECT_EQ(r.emu.camera_port(), r.emu.control_port() + 1);
  Client c(r.emu.control_port());

  // Nothing is sent before the first command.
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_FALSE(c.sock.wait_readable(20'000'000));

  Joints16 q = start_posture();
  ASSERT_TRUE(
      c.drive(2.0, true, wire::Mode::Run, q, [](const wire::State& s) { return s.hand_time_ns > 100'000'000; }));
  EXPECT_TRUE(c.last.status & wire::kStatusRunning);
  EXPECT_GE(c.last.command_seq, 1u);
  EXPECT_LE(c.last.command_seq, c.seq);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(c.last.joints[i], q[i], 0.03) << "joint " << i;

  // A move of the index finger's first flexion joint is followed.
  q[5] += 0.15;
  const bool moved = c.drive(2.0, true, wire::Mode::Run, q, [&](const wire::State& s) {
    return std::abs(s.joints[5] - q[5]) < 0.02 && std::abs(s.joints[1] - q[1]) < 0.03;
  });
  EXPECT_TRUE(moved) << "index joint 1 at " << c.last.joints[5] << ", commanded " << q[5];
  EXPECT_EQ(c.filter.counters().corrupt, 0u);
  EXPECT_EQ(c.filter.counters().duplicate, 0u);
  EXPECT_EQ(c.filter.counters().reordered, 0u);

  r.finish();
  EXPECT_TRUE(r.error.empty()) << r.error;
  const EmulatorStats st = r.emu.stats();
  EXPECT_GT(st.steps, 100u);
  EXPECT_GE(st.commands.accepted, 1u);
  EXPECT_EQ(st.commands.corrupt, 0u);
  EXPECT_GE(st.states_sent, c.filter.counters().accepted);
  EXPECT_GT(st.hand_time_s, 0.1);
}

TEST(Emulator, WatchdogHoldsWithoutCommandsAndClearsOnTheNext) {
  EmulatorOptions o = quiet_options();
  o.command_timeout_s = 0.05;
  Running r(o, ideal_world());  // exact joints: the hold keeps the commanded angles
  Client c(r.emu.control_port());
  const Joints16 q = start_posture();
  ASSERT_TRUE(c.drive(2.0, true, wire::Mode::Run, q, [](const wire::State& s) { return s.hand_time_ns > 50'000'000; }));

  // Silence: the emulator holds on its own (and keeps sending states).
  const bool held = c.drive(2.0, false, wire::Mode::Run, q,
                            [](const wire::State& s) { return (s.status & wire::kStatusWatchdogHold) != 0; });
  ASSERT_TRUE(held);
  EXPECT_FALSE(c.last.status & wire::kStatusRunning);
  for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(c.last.joints[i], q[i], 0.03) << "joint " << i;

  // Commands again: cleared, running.
  const bool resumed = c.drive(2.0, true, wire::Mode::Run, q, [](const wire::State& s) {
    return !(s.status & wire::kStatusWatchdogHold) && (s.status & wire::kStatusRunning);
  });
  EXPECT_TRUE(resumed);
  r.finish();
  EXPECT_GE(r.emu.stats().watchdog_holds, 1u);
}

TEST(Emulator, HoldKeepsTheJointsWhereTheyWereWhileRunWouldMoveThem) {
  Running r(quiet_options());
  Client c(r.emu.control_port());
  const Joints16 q0 = start_posture();
  ASSERT_TRUE(
      c.drive(2.0, true, wire::Mode::Run, q0, [](const wire::State& s) { return s.hand_time_ns > 50'000'000; }));
  const wire::State before = c.last;

  // Hold with set-points elsewhere: the set-points are ignored, the joints stay. (Opening
  // moves, the index's MCP and the middle's PIP: the fingertips rise, clear of the table.)
  Joints16 q1 = q0;
  q1[5] -= 0.25;
  q1[10] -= 0.25;
  ASSERT_TRUE(c.drive(2.0, true, wire::Mode::Hold, q1, [&](const wire::State& s) {
    return (s.status & wire::kStatusSafeHold) && s.hand_time_ns > before.hand_time_ns + 300'000'000;
  }));
  EXPECT_FALSE(c.last.status & wire::kStatusRunning);
  EXPECT_NEAR(c.last.joints[5], before.joints[5], 0.02);
  EXPECT_NEAR(c.last.joints[10], before.joints[10], 0.02);

  // The same set-points in Run move the joints.
  const bool moved = c.drive(2.0, true, wire::Mode::Run, q1, [&](const wire::State& s) {
    return std::abs(s.joints[5] - q1[5]) < 0.03 && std::abs(s.joints[10] - q1[10]) < 0.03;
  });
  EXPECT_TRUE(moved) << c.last.joints[5] << " vs " << q1[5];
  EXPECT_TRUE(c.last.status & wire::kStatusRunning);
  r.finish();
  EXPECT_GE(r.emu.stats().mode_changes, 2u);
}

TEST(Emulator, OpenTracksTheOpenPostureItCarries) {
  Running r(quiet_options());
  Client c(r.emu.control_port());
  Joints16 q = start_posture();
  q[2] -= 0.1;  // the thumb's PIP a little more open (its MCP starts near its limit)
  const bool opened = c.drive(2.0, true, wire::Mode::Open, q, [&](const wire::State& s) {
    return (s.status & wire::kStatusSafeOpen) && std::abs(s.joints[2] - q[2]) < 0.02;
  });
  EXPECT_TRUE(opened) << c.last.joints[2] << " vs " << q[2];
}

/// Commands the start posture for 0.6 s, stops the emulator and reads what is still pending.
void hold_start_posture_and_stop(Running& r, Client& c) {
  c.drive(0.6, true, wire::Mode::Run, start_posture());
  r.finish();
  c.receive();
}

TEST(Emulator, StateLossOfHalfLosesAboutHalf) {
  EmulatorOptions o = quiet_options();
  o.faults.loss = 0.5;
  o.faults_both_ways = false;
  Running r(o);
  Client c(r.emu.control_port());
  hold_start_posture_and_stop(r, c);
  const EmulatorStats st = r.emu.stats();
  ASSERT_GT(st.state_faults.offered, 200u);
  const double share = static_cast<double>(c.filter.counters().accepted) / static_cast<double>(st.state_faults.offered);
  EXPECT_GT(share, 0.35);
  EXPECT_LT(share, 0.65);
  EXPECT_EQ(st.state_faults.dropped + st.state_faults.sent, st.state_faults.offered);
  EXPECT_EQ(c.datagrams, st.state_faults.sent);
  EXPECT_EQ(st.command_faults.offered, 0u);  // one way only
}

TEST(Emulator, LossBothWaysDropsCommandsToo) {
  EmulatorOptions o = quiet_options();
  o.faults.loss = 0.5;
  Running r(o);
  Client c(r.emu.control_port());
  const Joints16 q = start_posture();
  c.drive(0.4, true, wire::Mode::Run, q);
  r.finish();
  const EmulatorStats st = r.emu.stats();
  ASSERT_GT(c.seq, 50u);
  // Commands lost on the way in never reach the filter.
  const double in_share = static_cast<double>(st.commands.received) / static_cast<double>(c.seq);
  EXPECT_GT(in_share, 0.3);
  EXPECT_LT(in_share, 0.7);
  // (The handshake's Hellos pass the same faults; they are counted apart from commands.)
  EXPECT_EQ(st.command_faults.dropped + st.commands.received + st.hellos_answered + st.hellos_ignored,
            st.command_faults.offered);
}

TEST(Emulator, CorruptAndDuplicatedStatesAreCountedNotAccepted) {
  EmulatorOptions o = quiet_options();
  o.faults.corrupt = 0.3;
  o.faults.duplicate = 0.3;
  o.faults_both_ways = false;
  Running r(o);
  Client c(r.emu.control_port());
  hold_start_posture_and_stop(r, c);
  const wire::LinkCounters& k = c.filter.counters();
  ASSERT_GT(k.received, 200u);
  const double n = static_cast<double>(k.received);
  // A flipped bit in the version or type byte reads as another version or type; past
  // them, the MAC fails.
  const double bad = static_cast<double>(k.corrupt + k.bad_version + k.wrong_type + k.unauthenticated);
  EXPECT_GT(bad / n, 0.1);
  EXPECT_LT(bad / n, 0.5);
  EXPECT_GT(static_cast<double>(k.duplicate) / n, 0.05);
  EXPECT_EQ(k.received, k.accepted + k.corrupt + k.bad_version + k.wrong_type + k.duplicate + k.reordered + k.late +
                            k.unauthenticated + k.seq_jump + k.off_clock);
  const EmulatorStats st = r.emu.stats();
  EXPECT_GT(st.state_faults.corrupted, 0u);
  EXPECT_GT(st.state_faults.duplicated, 0u);
  EXPECT_EQ(st.commands.corrupt, 0u);
}

TEST(Emulator, CameraAnswersWithAWholeFrameShowingTheLeds) {
  Running r(quiet_options());
  const auto ctl = pinned_client(r.emu.control_port());
  CameraClient cam("127.0.0.1", r.emu.camera_port(), ctl->session, 640, 480);
  std::optional<cv::Mat> frame;
  for (int attempt = 0; attempt < 5 && !frame; ++attempt) frame = cam.capture(1'000'000'000);
  ASSERT_TRUE(frame.has_value());
  const Config cfg;
  EXPECT_EQ(frame->cols, cfg.camera.width);
  EXPECT_EQ(frame->rows, cfg.camera.height);
  EXPECT_EQ(frame->type(), CV_8UC1);
  EXPECT_EQ(detect_leds(*frame).size(), 4u);
  // The object's footprint is dark on the lit table.
  double lo = 0, hi = 0;
  cv::minMaxLoc(*frame, &lo, &hi);
  EXPECT_LT(lo, 100);
  EXPECT_GT(hi, 230);
  EXPECT_GE(cam.last_hand_time_ns(), 0);
  r.finish();
  EXPECT_GE(r.emu.stats().frames_sent, 1u);
}

TEST(Emulator, CameraFaultsLoseChunksAndSoWholeFrames) {
  EmulatorOptions o = quiet_options();
  o.faults.loss = 0.05;  // per chunk: a 38-chunk frame comes whole about one time in seven
  o.camera_faults = true;
  Running r(o);
  const auto ctl = pinned_client(r.emu.control_port());
  CameraClient cam("127.0.0.1", r.emu.camera_port(), ctl->session, 640, 480);
  int whole = 0;
  for (int i = 0; i < 12; ++i)
    if (cam.capture(100'000'000)) ++whole;
  r.finish();
  const EmulatorStats st = r.emu.stats();
  EXPECT_LT(whole, 12);
  EXPECT_GT(st.camera_faults.dropped, 0u);
  EXPECT_GE(cam.counters().incomplete + cam.counters().timeouts, 1u);
}

TEST(Emulator, ThePeerIsPinnedAndANewControllerMustHandshakeOnceTheSessionLapses) {
  EmulatorOptions o = quiet_options();
  o.command_timeout_s = 0.05;
  Running r(o);
  Client a(r.emu.control_port());
  const Joints16 q = start_posture();
  ASSERT_TRUE(a.drive(2.0, true, wire::Mode::Run, q, [](const wire::State& s) { return s.hand_time_ns > 20'000'000; }));
  // Another local port replays a's command, sends one under the long-term key, and asks
  // for a session while a's is alive: nothing changes, nothing comes back.
  Client b(r.emu.control_port(), false);
  std::uint8_t buf[wire::kHelloBytes];
  for (int i = 0; i < 20; ++i) {
    a.send(wire::Mode::Run, q);
    b.sock.send(a.last_command.data(), a.last_command.size());
    wire::Command forged;
    forged.h.seq = 1'000'000 + static_cast<std::uint32_t>(i);
    forged.mode = wire::Mode::Open;
    std::uint8_t fb[wire::kCommandBytes];
    b.sock.send(fb, wire::encode(forged, kKey, fb));
    wire::Hello hello;
    wire::random_nonce(hello.client_nonce);
    b.sock.send(buf, wire::encode(hello, kKey, buf));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    a.receive();
  }
  EXPECT_FALSE(b.sock.wait_readable(50'000'000));  // not one byte for b
  ASSERT_TRUE(a.drive(1.0, true, wire::Mode::Run, q,
                      [](const wire::State& s) { return (s.status & wire::kStatusRunning) != 0; }));
  EmulatorStats st = r.emu.stats();
  EXPECT_EQ(st.controller_changes, 0u);
  EXPECT_GE(st.foreign, 40u);
  EXPECT_GE(st.hellos_ignored, 20u);
  EXPECT_EQ(st.hellos_answered, 1u);
  // a falls silent; once its session lapsed (the watchdog holds), b may handshake.
  ASSERT_TRUE(a.drive(2.0, false, wire::Mode::Run, q,
                      [](const wire::State& s) { return (s.status & wire::kStatusWatchdogHold) != 0; }));
  Client c(r.emu.control_port());
  ASSERT_TRUE(c.drive(2.0, true, wire::Mode::Hold, q,
                      [](const wire::State& s) { return (s.status & wire::kStatusSafeHold) != 0; }));
  EXPECT_LE(c.last.command_seq, c.seq);
  // a's commands no longer count (it must handshake again), and its states stopped.
  a.receive();
  const std::uint64_t a_before = a.datagrams;
  for (int i = 0; i < 10; ++i) a.send(wire::Mode::Run, q);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  a.receive();
  EXPECT_EQ(a.datagrams, a_before);
  r.finish();
  st = r.emu.stats();
  EXPECT_EQ(st.controller_changes, 1u);
  EXPECT_EQ(st.sessions, 2u);
}

TEST(Emulator, AVersionOnePeerIsCountedAndLoggedAndGetsNoAnswer) {
  EmulatorOptions o = quiet_options();
  o.log_path = ::testing::TempDir() + "/emu_v1.jsonl";
  std::remove(o.log_path.c_str());
  Running r(o);
  Client v1(r.emu.control_port(), false);
  std::vector<std::uint8_t> cmd(164, 0);  // a version-1 Command
  cmd[0] = 'V';
  cmd[1] = 'G';
  cmd[2] = 1;
  cmd[3] = 2;
  for (int i = 0; i < 5; ++i) v1.sock.send(cmd.data(), cmd.size());
  EXPECT_FALSE(v1.sock.wait_readable(100'000'000));
  r.finish();
  EXPECT_EQ(r.emu.stats().commands.bad_version, 5u);
  const std::string log = read_text(o.log_path);
  EXPECT_NE(log.find("speaks protocol version 1; this hand controller speaks version 2"), std::string::npos) << log;
}

TEST(Emulator, UnstablePlantEndsRunWithAnError) {
  Config cfg;
  cfg.simulation.timestep_s = 0.01;
  cfg.simulation.servo_kp = 100;
  cfg.simulation.joint_damping = 0;
  cfg.simulation.contact_timeconst_s = 0.02;
  EmulatorOptions o = quiet_options();
  o.duration_s = 2;
  HandEmulator emu(cfg, TrialSpec{}, o);
  std::atomic<bool> stop{false};
  VG_EXPECT_THROW_MSG(emu.run(stop), Error, "unstable");
  EXPECT_TRUE(emu.stats().unstable);
}

/// Wakes on time, except on chosen sleeps (counted from 1), which come late by a number of periods.
class LateClock final : public Clock {
 public:
  struct Late {
    int sleep;
    double periods;
  };
  LateClock(std::int64_t period_ns, std::vector<Late> late) : period_(period_ns), late_(std::move(late)) {}
  std::int64_t now_ns() noexcept override { return now_; }
  void sleep_until_ns(std::int64_t t) noexcept override {
    ++sleeps_;
    if (t > now_) now_ = t;
    for (const Late& l : late_)
      if (l.sleep == sleeps_) now_ += static_cast<std::int64_t>(l.periods * static_cast<double>(period_));
  }

 private:
  std::int64_t period_;
  std::vector<Late> late_;
  std::int64_t now_ = 1'000'000'000;
  int sleeps_ = 0;
};

TEST(Emulator, LateWakeUpsAreCaughtUpThenSkippedBeyondTheBound) {
  // One wake-up 5.5 periods late: 5 late steps run back to back. One 80.3 periods late
  // with a bound of 50: 30 skipped, 50 late steps and one on time.
  LateClock clock(1'000'000, {{100, 5.5}, {200, 80.3}});
  EmulatorOptions o = quiet_options();
  o.duration_s = 0.5;
  o.max_catchup_steps = 50;
  HandEmulator emu(Config{}, TrialSpec{}, o, &clock);
  std::atomic<bool> stop{false};
  emu.run(stop);
  const EmulatorStats st = emu.stats();
  EXPECT_EQ(st.late_wakeups, 2u);
  EXPECT_EQ(st.late_steps, 55u);
  EXPECT_EQ(st.skipped_steps, 30u);
  // Every due step of the half second was run or skipped.
  EXPECT_EQ(st.steps + st.skipped_steps, 499u);
  EXPECT_NEAR(st.hand_time_s, static_cast<double>(st.steps) * 1e-3, 1e-9);
  EXPECT_EQ(st.worst_wake_late_ns, 80'300'000);
}

TEST(Emulator, StallStopsTheHandAndItsTimeBaseMoves) {
  EmulatorOptions o = quiet_options();
  o.stall_at_s = 0.1;
  o.stall_s = 0.2;
  Running r(o);
  Client c(r.emu.control_port());
  const Joints16 q = start_posture();
  const auto wall0 = std::chrono::steady_clock::now();
  std::int64_t first_hand_ns = -1;
  c.drive(0.6, true, wire::Mode::Run, q, [&](const wire::State& s) {
    if (first_hand_ns < 0) first_hand_ns = s.hand_time_ns;
    return false;
  });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  ASSERT_TRUE(c.have_last);
  // The stall is not caught up: hand time lags the wall clock by at least the stall.
  const double hand = static_cast<double>(c.last.hand_time_ns - first_hand_ns) * 1e-9;
  EXPECT_LT(hand, wall - 0.18);
  r.finish();
  EXPECT_EQ(r.emu.stats().stalls, 1u);
}

TEST(Emulator, DyingEndsRunAndTheStatesStop) {
  EmulatorOptions o = quiet_options();
  o.die_at_s = 0.1;
  Running r(o);
  Client c(r.emu.control_port());
  const Joints16 q = start_posture();
  for (int i = 0; i < 300 && !r.emu.stats().died; ++i) c.drive(0.01, true, wire::Mode::Run, q);
  ASSERT_TRUE(r.emu.stats().died);
  r.thread.join();
  c.receive();
  EXPECT_FALSE(c.sock.wait_readable(50'000'000));  // nothing more comes
}

TEST(Emulator, RejectsBadOptionsAndScenes) {
  auto make = [](const EmulatorOptions& o, const TrialSpec& s = {}) { HandEmulator e(Config{}, s, o); };
  EmulatorOptions o = quiet_options();
  o.faults.loss = 1.5;
  EXPECT_THROW(make(o), InputError);
  o = quiet_options();
  o.faults.corrupt = -0.1;
  EXPECT_THROW(make(o), InputError);
  o = quiet_options();
  o.port = 70000;
  VG_EXPECT_THROW_MSG(make(o), InputError, "port");
  o = quiet_options();
  o.command_timeout_s = 0;
  VG_EXPECT_THROW_MSG(make(o), InputError, "timeout");
  o = quiet_options();
  o.stall_at_s = 1;
  VG_EXPECT_THROW_MSG(make(o), InputError, "stall");
  o = quiet_options();
  o.max_catchup_steps = -1;
  VG_EXPECT_THROW_MSG(make(o), InputError, "catch-up");
  o = quiet_options();
  o.host = "not an address";
  EXPECT_THROW(make(o), InputError);
  TrialSpec s;
  s.object = "no such object";
  EXPECT_THROW(make(quiet_options(), s), InputError);
  s = TrialSpec{};
  s.position_mm = default_hand_geometry().fingers[1].start_mm;  // over the index's start
  EXPECT_THROW(make(quiet_options(), s), InputError);
}

TEST(Emulator, SceneTrialMapsTheSceneSection) {
  SceneConfig sc;
  sc.object = "triangle";
  sc.x_mm = 3;
  sc.y_mm = -2;
  sc.yaw_deg = 90;
  sc.camera_seed = 7;
  sc.noise_seed = 9;
  const TrialSpec t = scene_trial(sc);
  EXPECT_EQ(t.object, "triangle");
  EXPECT_DOUBLE_EQ(t.position_mm.x(), 3);
  EXPECT_DOUBLE_EQ(t.position_mm.y(), -2);
  EXPECT_NEAR(t.yaw_rad, test::kPi / 2, 1e-12);
  EXPECT_EQ(t.camera_seed, 7u);
  EXPECT_EQ(t.noise_seed, 9u);
  EXPECT_FALSE(t.outline_mm.has_value());
}

TEST(Emulator, StatsJsonNamesTheCounters) {
  EmulatorStats s;
  s.steps = 10;
  s.late_steps = 2;
  s.commands.corrupt = 3;
  const std::string j = emulator_stats_json(s);
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.back(), '}');
  EXPECT_NE(j.find("\"steps\": 10"), std::string::npos) << j;
  EXPECT_NE(j.find("\"late_share\": 0.2"), std::string::npos) << j;
  EXPECT_NE(j.find("\"corrupt\": 3"), std::string::npos) << j;
}

}  // namespace
}  // namespace vgrasp
