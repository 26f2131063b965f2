// The real-time loop's logic on an injected clock: watchdogs, the stall/silence
// distinction, the degraded-link rule, clamps, signals -- every figure exact, no wall
// time involved. And the real-time path's hygiene: no allocation, lock or unexpected
// system call in 10,000 cycles.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "core/config.h"
#include "driver/clock.h"
#include "driver/rt_loop.h"
#include "driver/sim_driver.h"
#include "driver/udp.h"
#include "driver/udp_driver.h"
#include "rt_guard.h"
#include "sim/trial.h"
#include "wire_support.h"

namespace vgrasp {
namespace {

constexpr std::int64_t kMs = 1'000'000;

/// A hand the test scripts cycle by cycle: whether a state arrives, and what it reads.
class ScriptedDriver final : public HandDriver {
 public:
  bool deliver = true;
  HandState next;
  std::vector<HandCommand> sent;
  std::vector<std::int64_t> sent_at;

  ScriptedDriver() {
    sent.reserve(100000);
    sent_at.reserve(100000);
    for (auto& q : next.q) q = {0.0, 0.3, 0.3, 0.3};
  }
  bool receive(HandState& out, std::int64_t) noexcept override {
    if (!deliver) return false;
    out = next;
    ++c_.received;
    ++c_.accepted;
    return true;
  }
  void send(const HandCommand& c, std::int64_t now) noexcept override {
    if (sent.size() < sent.capacity()) {
      sent.push_back(c);
      sent_at.push_back(now);
    }
  }
  const wire::LinkCounters& counters() const noexcept override { return c_; }
  const char* name() const noexcept override { return "scripted"; }
  bool faulted() const noexcept override { return fault; }
  bool fault = false;

 private:
  wire::LinkCounters c_{};
};

RtSettings settings() {
  RtSettings s;  // the defaults of [driver]: 1 ms, 20 ms link timeout, 250-cycle window at 0.8
  for (std::size_t f = 0; f < 4; ++f) {
    s.q_min[f] = {-0.5, -0.2, 0.0, 0.0};
    s.q_max[f] = {0.5, 1.0, 1.6, 1.4};
    s.q_open[f] = {0.0, 0.1, 0.2, 0.2};
  }
  s.safe_linger_cycles = 5;
  return s;
}

Setpoint setpoint(std::uint64_t seq, double q1 = 0.4) {
  Setpoint sp;
  sp.seq = seq;
  for (auto& q : sp.q) q = {0.0, q1, 0.3, 0.3};
  sp.lift_mm = 1.0;
  return sp;
}

bool is_safe(const HandCommand& c) { return c.mode == wire::Mode::Hold || c.mode == wire::Mode::Open; }

TEST(RtLoop, LinkTimeoutSafeWithinTimeoutPlusOneCycle) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  for (int i = 0; i < 100; ++i) {
    loop.post(setpoint(++seq));
    ASSERT_TRUE(loop.cycle());
  }
  const std::int64_t last_valid = d.sent_at.back();
  ASSERT_EQ(d.sent.back().mode, wire::Mode::Run);
  d.deliver = false;  // the hand falls silent; the loop keeps waking on time
  std::size_t first_safe = 0;
  for (int i = 0; i < 40 && loop.cycle(); ++i) {
    loop.post(setpoint(++seq));
    if (!first_safe && is_safe(d.sent.back())) first_safe = d.sent.size() - 1;
  }
  ASSERT_NE(first_safe, 0u);
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  const std::int64_t to_safe = d.sent_at[first_safe] - last_valid;
  EXPECT_LE(to_safe, 21 * kMs);   // the link timeout plus one cycle
  EXPECT_GE(to_safe, 20 * kMs);   // and not before the timeout
  EXPECT_EQ(d.sent[first_safe - 1].mode, wire::Mode::Run);
  EXPECT_EQ(loop.silence_at_stop_ns(), 20 * kMs);
  // Hold: the last set-points sent, so the hand keeps its grip.
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(d.sent[first_safe].q[f][j], d.sent[first_safe - 1].q[f][j]);
}

TEST(RtLoop, OwnStallIsReportedNotTakenForASilentHand) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  for (int i = 0; i < 300; ++i) {
    loop.post(setpoint(++seq));
    loop.cycle();
  }
  // The host takes the processor away for 100 ms; the hand's states were waiting.
  clock.wake_late_once(100 * kMs);
  loop.post(setpoint(++seq));
  ASSERT_TRUE(loop.cycle());
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  EXPECT_EQ(loop.timing().stalls(), 1u);
  EXPECT_EQ(loop.timing().misses(), 100u);
  RtEvent e;
  bool stall_event = false;
  while (loop.next_event(e))
    if (e.kind == RtEvent::Stall) stall_event = std::abs(e.a - 100.0) < 1e-9;
  EXPECT_TRUE(stall_event);

  // Stalled and silent together: the stall adds one period of silence, not 100 ms; only
  // on-time silent cycles bring the timeout.
  d.deliver = false;
  clock.wake_late_once(100 * kMs);
  loop.post(setpoint(++seq));
  ASSERT_TRUE(loop.cycle());
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  int more = 0;
  while (loop.stop_reason() == StopReason::None && more < 100) {
    loop.post(setpoint(++seq));
    loop.cycle();
    ++more;
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  EXPECT_EQ(more, 19);  // 1 (stalled) + 19 on time = 20 ms of silence
}

TEST(RtLoop, DegradedLinkTripsAtHalfTheStatesNotAtFivePercentLoss) {
  for (int drop_every : {2, 20}) {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    int cycles = 0;
    for (; cycles < 3000 && loop.stop_reason() == StopReason::None; ++cycles) {
      d.deliver = cycles % drop_every != 0;
      loop.post(setpoint(++seq));
      loop.cycle();
    }
    if (drop_every == 2) {
      EXPECT_EQ(loop.stop_reason(), StopReason::DegradedLink);
      EXPECT_EQ(cycles, 251);  // as soon as the window is full: 250 cycles from the first state (cycle 2)
      EXPECT_NEAR(loop.share_at_stop(), 0.5, 1e-12);
    } else {
      EXPECT_EQ(loop.stop_reason(), StopReason::None) << stop_reason_name(loop.stop_reason());
      EXPECT_NEAR(loop.current_share(), 0.95, 0.01);
    }
  }
}

TEST(RtLoop, VisionThreadStallTripsOnlyOnceArmed) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  for (int i = 0; i < 1000; ++i) loop.cycle();  // no set-point yet: the hand is held, no trip
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  EXPECT_EQ(d.sent.back().mode, wire::Mode::Hold);
  loop.post(setpoint(1));
  int n = 0;
  while (loop.stop_reason() == StopReason::None && n < 1000) {
    loop.cycle();
    ++n;
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::VisionStall);
  EXPECT_EQ(n, 501);  // the set-point's cycle, then 500 ms without one
}

TEST(RtLoop, ForceLimitTripsInTheCycleItIsRead) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  for (int i = 0; i < 10; ++i) {
    loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
    loop.cycle();
  }
  d.next.touch_n = {1.0, 8.5, 0.5, 0.5};  // over the 8 N limit
  d.next.q[1] = {0.02, 0.33, 0.31, 0.3};
  loop.post(setpoint(11, 0.7));
  loop.cycle();
  EXPECT_EQ(loop.stop_reason(), StopReason::ForceLimit);
  // Holding the last set-points would keep squeezing: the set-points become the measured
  // joints, so the fingers relax where they are.
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(d.sent.back().q[f][j], d.next.q[f][j]);
}

TEST(RtLoop, LateButNotStalledCyclesCountTheirWholeTime) {
  // Every other wake-up 1.5 ms late (under the 2 ms stall threshold) with the hand
  // silent: the silence is counted in wall time, so the stop comes 20 ms after the last
  // valid state however the wake-ups fall.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  for (int i = 0; i < 10; ++i) {
    loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
    loop.cycle();
  }
  const std::int64_t last_valid = d.sent_at.back();
  d.deliver = false;
  int n = 0;
  while (loop.stop_reason() == StopReason::None && n < 100) {
    if (n % 2 == 0) clock.wake_late_once(1'500'000);
    loop.post(setpoint(static_cast<std::uint64_t>(100 + n)));
    loop.cycle();
    ++n;
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  EXPECT_EQ(loop.timing().stalls(), 0u);
  EXPECT_GE(d.sent_at.back() - last_valid, 20 * kMs);
  EXPECT_LE(d.sent_at.back() - last_valid, 21 * kMs + 500'000);  // the cycle that trips may itself be 1.5 ms late
}

TEST(RtLoop, BeforeTheFirstStateTheStartupTimeoutApplies) {
  ScriptedDriver d;
  d.deliver = false;
  ManualClock clock;
  RtSettings s = settings();
  s.first_state_timeout_ns = 500 * kMs;
  RealTimeLoop loop(d, clock, s);
  loop.start(0);
  int n = 0;
  while (loop.stop_reason() == StopReason::None && n < 1000) {
    loop.cycle();
    ++n;
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  EXPECT_EQ(n, 500);
}

TEST(RtLoop, HandHoldingOnItsOwnWatchdogMeansOurCommandsAreLost) {
  // States keep coming, but they say the hand's command watchdog holds it: our commands
  // do not reach it. A blip (after a stall of ours) is tolerated; 20 ms of it is a stop.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  for (int i = 0; i < 10; ++i) {
    loop.post(setpoint(++seq));
    loop.cycle();
  }
  d.next.status = wire::kStatusWatchdogHold;
  for (int i = 0; i < 5; ++i) {
    loop.post(setpoint(++seq));
    loop.cycle();
  }
  d.next.status = wire::kStatusRunning;
  loop.post(setpoint(++seq));
  loop.cycle();
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  d.next.status = wire::kStatusWatchdogHold;
  int n = 0;
  while (loop.stop_reason() == StopReason::None && n < 100) {
    loop.post(setpoint(++seq));
    loop.cycle();
    ++n;
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::CommandLost);
  EXPECT_EQ(n, 20);
}

TEST(RtLoop, DriverFaultAndInternalFailureStopTheHand) {
  {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    loop.post(setpoint(1));
    loop.cycle();
    d.fault = true;
    loop.cycle();
    EXPECT_EQ(loop.stop_reason(), StopReason::HandFault);
    EXPECT_TRUE(is_safe(d.sent.back()));
  }
  {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    loop.post(setpoint(1));
    loop.cycle();
    loop.abort_internal();
    loop.cycle();
    EXPECT_EQ(loop.stop_reason(), StopReason::Internal);
    EXPECT_TRUE(is_safe(d.sent.back()));
  }
}

TEST(RtLoop, ForceClampHoldsOnlyThePressingFinger) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  d.next.touch_n = {0.5, 5.0, 0.5, 0.5};  // index over the 4 N clamp, under the limit
  d.next.q[1] = {0.01, 0.35, 0.31, 0.32};
  loop.post(setpoint(1, 0.6));
  loop.cycle();
  const HandCommand& c = d.sent.back();
  EXPECT_EQ(c.mode, wire::Mode::Run);
  for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(c.q[1][j], d.next.q[1][j]);  // held where it is
  EXPECT_EQ(c.q[0][1], 0.6);                                                // the others track
  EXPECT_EQ(loop.force_clamps(), 1u);
  d.next.touch_n = {0.5, 3.8, 0.5, 0.5};  // under the clamp, above the release level (3.6 N)
  loop.post(setpoint(2, 0.6));
  loop.cycle();
  EXPECT_EQ(d.sent.back().q[1][1], d.next.q[1][1]);  // still held: no flapping at the edge
  d.next.touch_n = {0.5, 1.0, 0.5, 0.5};
  loop.post(setpoint(3, 0.6));
  loop.cycle();
  EXPECT_EQ(d.sent.back().q[1][1], 0.6);  // released
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
}

TEST(RtLoop, JointLimitsClampSetPointsAndNonFiniteOnesAreRefused) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  Setpoint sp = setpoint(1);
  sp.q[2] = {2.0, -3.0, 5.0, 0.7};
  loop.post(sp);
  loop.cycle();
  const HandCommand& c = d.sent.back();
  EXPECT_EQ(c.q[2][0], 0.5);
  EXPECT_EQ(c.q[2][1], -0.2);
  EXPECT_EQ(c.q[2][2], 1.6);
  EXPECT_EQ(c.q[2][3], 0.7);
  EXPECT_EQ(loop.joint_clamps(), 3u);
  Setpoint bad = setpoint(2, 0.9);
  bad.q[0][1] = std::nan("");
  loop.post(bad);
  loop.cycle();
  EXPECT_EQ(d.sent.back().q[0][1], 0.4);  // still the last good set-point
}

TEST(RtLoop, StopRequestIsSafeInTheNextCycleThenLingersAndEnds) {
  for (const char* mode : {"hold", "open"}) {
    ScriptedDriver d;
    ManualClock clock;
    RtSettings s = settings();
    s.safe_mode = std::string(mode) == "open" ? wire::Mode::Open : wire::Mode::Hold;
    RealTimeLoop loop(d, clock, s);
    loop.start(0);
    for (int i = 0; i < 50; ++i) {
      loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
      loop.cycle();
    }
    const std::uint64_t at = loop.cycles();
    loop.request_stop();  // what the SIGTERM handler does
    loop.cycle();
    EXPECT_EQ(loop.stop_reason(), StopReason::Signal);
    EXPECT_EQ(loop.stop_cycle(), at + 1);
    EXPECT_EQ(d.sent.back().mode, s.safe_mode);
    if (s.safe_mode == wire::Mode::Open) {
      EXPECT_EQ(d.sent.back().q[3], s.q_open[3]);
    }
    int lingered = 0;
    while (loop.cycle()) ++lingered;
    EXPECT_EQ(lingered, s.safe_linger_cycles - 1);
    for (std::size_t i = d.sent.size() - static_cast<std::size_t>(s.safe_linger_cycles); i < d.sent.size(); ++i)
      EXPECT_TRUE(is_safe(d.sent[i]));
    EXPECT_FALSE(loop.running());
    EXPECT_FALSE(loop.cycle());
  }
}

TEST(RtLoop, TimingStatisticsOnInjectedLateness) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings(), 1000);
  loop.start(0);
  for (int i = 0; i < 1000; ++i) {
    if (i % 100 == 50) clock.wake_late_once(300'000);  // 0.3 ms late, ten times
    loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
    loop.cycle();
  }
  EXPECT_EQ(loop.timing().cycles(), 1000u);
  EXPECT_EQ(loop.timing().misses(), 0u);
  EXPECT_EQ(loop.timing().stalls(), 0u);
  EXPECT_NEAR(loop.timing().worst_lateness_us(), 300.0, 1e-6);
  EXPECT_NEAR(percentile(loop.timing().lateness_us(), 50), 0.0, 1e-9);
  EXPECT_NEAR(percentile(loop.timing().lateness_us(), 99.5), 300.0, 1e-3);
  EXPECT_NEAR(loop.timing().worst_jitter_us(), 300.0, 1e-6);  // late wake, then the short period after it
  EXPECT_EQ(loop.timing().worst_cycle(), 51u);
  // Histogram: 980 exact periods in the first bin, 20 off by 300 us (the late wake and the
  // short period after it) in the (200, 500] bin.
  const auto& h = loop.timing().jitter_histogram();
  EXPECT_EQ(h[0], 980u);
  EXPECT_EQ(h[8], 20u);
}

TEST(RtLoop, SpscHandOffAcrossThreads) {
  // A producer posting 20,000 increasing set-points while the loop runs on another
  // thread: the loop only ever moves forward, and ends with the newest.
  ScriptedDriver d;
  ManualClock clock;
  RtSettings s = settings();
  s.vision_timeout_ns = std::int64_t{1} << 60;  // simulated time runs far ahead of the producer here
  RealTimeLoop loop(d, clock, s);
  loop.start(0);
  std::atomic<bool> done{false};
  std::thread producer([&]() {
    for (std::uint64_t i = 1; i <= 20000; ++i)
      while (!loop.post(setpoint(i, 0.3 + 1e-7 * static_cast<double>(i)))) std::this_thread::yield();
    done = true;
  });
  double last = 0;
  bool monotone = true;
  while (true) {
    const bool finished = done.load();
    ASSERT_TRUE(loop.cycle());
    const double q = d.sent.back().q[0][1];
    monotone = monotone && q >= last;
    last = q;
    d.sent.clear();
    if (finished) break;  // the cycle after the producer's last post took it
  }
  producer.join();
  EXPECT_TRUE(monotone);
  EXPECT_NEAR(last, 0.3 + 1e-7 * 20000, 1e-12);
}

// ---- the real-time path's hygiene

/// Runs `cycles` loop cycles on a thread of its own, counting allocations, locks and
/// system calls outside the allowed list on that thread only.
/// At cycle `stop_at` a stop is requested, so the trip and the safe state's linger run
/// inside the count too.
testing::RtCounts count_cycles(RealTimeLoop& loop, int cycles, bool trap_syscalls, bool& trapped, int stop_at) {
  testing::RtCounts counts;
  std::thread t([&]() {
    trapped = trap_syscalls && testing::trap_unexpected_syscalls();
    testing::count_begin();
    for (int i = 0; i < cycles; ++i) {
      if (i == stop_at) loop.request_stop();
      loop.cycle();
    }
    counts = testing::count_end();
  });
  t.join();
  return counts;
}

TEST(RtHygiene, SimDriverTenThousandCyclesNoAllocationNoLock) {
  Config cfg;
  SimWorld w = make_world(scene_trial(cfg.scene), cfg);
  SimDriver d(*w.plant, 1);
  ManualClock clock;
  RtSettings s = settings();
  s.vision_timeout_ns = std::int64_t{1} << 60;  // simulated time runs far ahead of the producer here
  s.safe_linger_cycles = 100;
  RealTimeLoop loop(d, clock, s, 10000);
  loop.start(0);
  // A live set-point stream from another thread while the counted thread cycles; the
  // stop, the safe state and its linger run inside the count (the UDP test below runs the
  // force clamp's path too).
  for (int i = 0; i < 20; ++i) {
    loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
    loop.cycle();
  }
  bool trapped = false;
  std::atomic<bool> stop{false};
  std::thread producer([&]() {
    std::uint64_t i = 100;
    while (!stop.load()) {
      ++i;
      loop.post(setpoint(i, 0.3 + 0.1 * std::sin(1e-3 * static_cast<double>(i))));
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
  });
  const testing::RtCounts c = count_cycles(loop, 10000, false, trapped, 9850);
  stop = true;
  producer.join();
  EXPECT_EQ(loop.stop_reason(), StopReason::Signal) << stop_reason_name(loop.stop_reason());
  EXPECT_FALSE(loop.running());                      // tripped, lingered and ended inside the count
  EXPECT_EQ(loop.timing().cycles(), 20u + 9850u + 101u);
  if (testing::malloc_interposed()) {
    EXPECT_EQ(c.allocations, 0u);
  }
  if (testing::malloc_interposed()) {
    EXPECT_EQ(c.locks, 0u);
  }
}

TEST(RtHygiene, UdpDriverTenThousandCyclesOnlyIoAndSleepSystemCalls) {
  // A peer playing the hand controller: answers every command with a state.
  UdpSocket hand;
  hand.bind("127.0.0.1", 0);
  const wire::MacKey key = wiretest::test_key();
  wiretest::HandshakeAnswer answer(hand, key);
  UdpDriver d("127.0.0.1", hand.local_port(), 0, key);
  const wire::MacKey session = answer.session();
  std::atomic<bool> stop{false};
  std::thread peer([&]() {
    std::uint8_t buf[512], out[wire::kStateBytes];
    wire::State s;
    for (std::size_t i = 0; i < 16; ++i) s.joints[i] = 0.3;
    sockaddr_in from{};
    while (!stop.load()) {
      if (!hand.wait_readable(2'000'000)) continue;
      while (hand.receive(buf, sizeof buf, &from) > 0) {
        ++s.h.seq;
        s.h.stamp_ns = s.h.seq;
        s.touch_n[1] = (s.h.seq / 500) % 2 == 1 ? 5.0 : 0.5;  // over the clamp now and then
        s.hand_time_ns = static_cast<std::int64_t>(s.h.seq) * kMs;
        const std::size_t n = wire::encode(s, session, out);  // the MAC is in the cycle's receive path
        hand.send_to(out, n, from);
      }
    }
  });
  // A real clock: the cycle's sleep is the real clock_nanosleep. 10,000 cycles at 0.1 ms.
  MonotonicClock clock;
  RtSettings s = settings();
  s.period_ns = 100'000;
  s.link_timeout_ns = 60'000 * kMs;  // wall-clock stalls of this machine must not end the count early
  s.degraded_min_share = 0;
  s.vision_timeout_ns = 60'000 * kMs;
  RealTimeLoop loop(d, clock, s, 10000);
  loop.start(clock.now_ns());
  loop.post(setpoint(1));
  bool trapped = false;
  const testing::RtCounts c = count_cycles(loop, 10000, true, trapped, 9800);
  stop = true;
  peer.join();
  EXPECT_EQ(loop.stop_reason(), StopReason::Signal) << stop_reason_name(loop.stop_reason());
  EXPECT_GT(loop.force_clamps(), 0u);  // the clamp's path ran too
  EXPECT_GT(d.counters().accepted, 1000u);  // the states came and were taken
  if (testing::malloc_interposed()) {
    EXPECT_EQ(c.allocations, 0u);
  }
  if (testing::malloc_interposed()) {
    EXPECT_EQ(c.locks, 0u);
  }
  if (trapped) {
    EXPECT_EQ(c.syscalls, 0u) << "first trapped system call: " << (c.trapped_seen == 0 ? -1 : c.syscall_numbers[0]);
  } else {
    GTEST_LOG_(WARNING) << "seccomp unavailable: system calls not checked";
  }
}

TEST(RtHygiene, TheInstrumentsSeeWhatTheyShould) {
  // The counters are not blind: an allocation, a lock and a stray system call on a
  // counted thread are all seen.
  testing::RtCounts c;
  bool trapped = false;
  std::thread t([&]() {
    trapped = testing::trap_unexpected_syscalls();
    testing::count_begin();
    auto* v = new std::vector<int>(100);
    std::mutex m;
    m.lock();
    m.unlock();
    (void)getppid();  // not on the allowed list
    delete v;
    c = testing::count_end();
  });
  t.join();
  if (testing::malloc_interposed()) {
    EXPECT_GE(c.allocations, 1u);
  }
  if (testing::malloc_interposed()) {
    EXPECT_EQ(c.locks, 1u);
  }
  if (trapped) {
    EXPECT_EQ(c.syscalls, 1u);
  }
}

}  // namespace
}  // namespace vgrasp
