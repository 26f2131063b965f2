// The real-time loop's logic on an injected clock: watchdogs, the stall/silence
// distinction, the degraded-link rule, clamps, signals -- every figure exact, no wall
// time involved. And the real-time path's hygiene: no allocation, lock or unexpected
// system call in 10,000 cycles.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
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
constexpr double kPi = 3.14159265358979323846;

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
  bool receive(HandState& out, std::int64_t now) noexcept override {
    if (!deliver) return false;
    out = next;
    // A hand whose clock runs with ours (unless frozen) and that applies every command.
    if (!freeze_clock) out.hand_time_ns = now - next.age_ns;
    if (echo) out.command_seq = sends;
    ++c_.received;
    ++c_.accepted;
    return true;
  }
  void send(const HandCommand& c, std::int64_t now) noexcept override {
    ++sends;
    if (fail_sends) ++failures;
    if (sent.size() < sent.capacity()) {
      sent.push_back(c);
      sent_at.push_back(now);
    }
  }
  const wire::LinkCounters& counters() const noexcept override { return c_; }
  const char* name() const noexcept override { return "scripted"; }
  bool faulted() const noexcept override { return fault; }
  std::uint64_t send_failures() const noexcept override { return failures; }
  bool fault = false;
  bool echo = true, freeze_clock = false, fail_sends = false;
  std::uint32_t sends = 0;
  std::uint64_t failures = 0;

 private:
  wire::LinkCounters c_{};
};

Setpoint setpoint(std::uint64_t seq, double q1 = 0.4) {
  Setpoint sp;
  sp.seq = seq;
  for (auto& q : sp.q) q = {0.0, q1, 0.3, 0.3};
  sp.lift_mm = 1.0;
  return sp;
}

RtSettings settings() {
  RtSettings s;  // the defaults of [driver]: 1 ms, 20 ms link timeout, 250-cycle window at 0.8
  for (std::size_t f = 0; f < 4; ++f) {
    s.q_min[f] = {-0.5, -0.2, 0.0, 0.0};
    s.q_max[f] = {0.5, 1.0, 1.6, 1.4};
    s.q_open[f] = {0.0, 0.1, 0.2, 0.2};
    s.q_stop_min[f] = {-0.6, -0.3, -0.1, -0.1};
    s.q_stop_max[f] = {0.6, 1.1, 1.7, 1.5};
  }
  s.safe_linger_cycles = 5;
  return s;
}

/// Runs cycles, posting the same set-point, until the loop stops or `max` cycles pass; returns the count.
int run_until_stop(RealTimeLoop& loop, int max, std::uint64_t& seq, double q1 = 0.4) {
  int n = 0;
  while (loop.stop_reason() == StopReason::None && n < max) {
    loop.post(setpoint(++seq, q1));
    loop.cycle();
    ++n;
  }
  return n;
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
  EXPECT_LE(to_safe, 21 * kMs);  // the link timeout plus one cycle
  EXPECT_GE(to_safe, 20 * kMs);  // and not before the timeout
  EXPECT_EQ(d.sent[first_safe - 1].mode, wire::Mode::Run);
  EXPECT_EQ(loop.silence_at_stop_ns(), 20 * kMs);
  // Hold: the last set-points sent, so the hand keeps its grip.
  for (std::size_t f = 0; f < 4; ++f)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(d.sent[first_safe].q[f][j], d.sent[first_safe - 1].q[f][j]);
}

RtSettings tolerant(RtSettings s) {
  // The wall-clock budget (--tolerate-host-stalls): stalls of up to a second, 63 a second.
  s.overrun_max_stall_ns = 1000 * kMs;
  s.overrun_max_late = 63;
  return s;
}

TEST(RtLoop, OwnStallIsReportedNotTakenForASilentHand) {
  // With a budget that tolerates it: the host takes the processor away for 100 ms; the
  // hand's states were waiting. A stall, 100 misses, no trip.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, tolerant(settings()));
  loop.start(0);
  std::uint64_t seq = 0;
  for (int i = 0; i < 300; ++i) {
    loop.post(setpoint(++seq));
    loop.cycle();
  }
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

  // Stalled and silent together: the stall's time is silence too (the hand had 100 ms to
  // send), judged once the loop has been on time for stall_grace_cycles (2): the stop
  // comes 102 ms after the last valid state, not after 20 more on-time cycles.
  const std::int64_t last_valid = d.sent_at.back();
  d.deliver = false;
  clock.wake_late_once(100 * kMs);
  loop.post(setpoint(++seq));
  ASSERT_TRUE(loop.cycle());
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  const int more = run_until_stop(loop, 100, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  EXPECT_EQ(more, 2);
  EXPECT_EQ(d.sent_at.back() - last_valid, 103 * kMs);  // 1 + 100 (stalled) + 2 periods
}

TEST(RtLoop, OneStallLongerThanTheBoundIsAnOverrunStop) {
  // The defaults (a real-time machine): one wake-up more than 10 ms late is a safety stop,
  // in the cycle that woke; 9 ms is a stall, not a stop.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 200, seq);
  clock.wake_late_once(9 * kMs);
  run_until_stop(loop, 1, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  clock.wake_late_once(100 * kMs);
  run_until_stop(loop, 1, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::Overrun);
  EXPECT_EQ(loop.stop_cycle(), 202u);
  EXPECT_TRUE(is_safe(d.sent.back()));
}

TEST(RtLoop, RepeatedStallsStopWithinTheOverrunBudget) {
  // 100 ms stalls every 50 cycles, each tolerated alone (a bound of a second): the sixth
  // within the 1 s window exceeds the budget of 5 -- the stop comes at the sixth stall.
  ScriptedDriver d;
  ManualClock clock;
  RtSettings s = settings();
  s.overrun_max_stall_ns = 1000 * kMs;
  RealTimeLoop loop(d, clock, s);
  loop.start(0);
  std::uint64_t seq = 0;
  int stalls = 0;
  for (int i = 0; i < 2000 && loop.stop_reason() == StopReason::None; ++i) {
    if (i % 50 == 49) {
      clock.wake_late_once(100 * kMs);
      ++stalls;
    }
    run_until_stop(loop, 1, seq);
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::Overrun);
  EXPECT_EQ(stalls, 6);
  EXPECT_EQ(loop.timing().stalls(), 6u);
}

TEST(RtLoop, RepeatedStallsNoLongerStretchTheLinkTimeout) {
  // A silent hand and 100 ms stalls every 5 cycles, under the wall-clock budget: the link
  // stop comes within the link timeout plus one stall plus the grace, not seconds later.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, tolerant(settings()));
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 50, seq);
  const std::int64_t last_valid = d.sent_at.back();
  d.deliver = false;
  for (int i = 0; i < 2000 && loop.stop_reason() == StopReason::None; ++i) {
    if (i % 5 == 0) clock.wake_late_once(100 * kMs);
    run_until_stop(loop, 1, seq);
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
  EXPECT_LE(loop.stop_time_ns() - last_valid, (20 + 101 + 3) * kMs);
}

TEST(RtLoop, NoCommandIsComputedFromAStaleState) {
  // States keep coming but 15 ms old (over the 10 ms age limit): they are refused. What
  // they say (a force that would clamp the index, other joints) changes no command, and
  // the link times out 20 ms after the last fresh state.
  {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    run_until_stop(loop, 200, seq);
    const HandCommand before = d.sent.back();
    d.next.age_ns = 15 * kMs;
    d.next.touch_n = {0.5, 5.0, 0.5, 0.5};
    d.next.q[1] = {0.1, 0.9, 0.9, 0.9};
    EXPECT_EQ(run_until_stop(loop, 100, seq), 20);
    EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
    EXPECT_EQ(loop.force_clamps(), 0u);
    EXPECT_GE(loop.stale_states(), 19u);
    for (std::size_t i = d.sent.size() - 20; i < d.sent.size(); ++i) EXPECT_EQ(d.sent[i].q, before.q);
  }
  {
    // New set-points while the newest state ages: followed while it is at most 10 ms
    // old; from then on the command only comes to rest.
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    run_until_stop(loop, 200, seq);
    d.next.age_ns = 15 * kMs;
    const std::size_t from = d.sent.size();
    run_until_stop(loop, 100, seq, 0.9);
    EXPECT_EQ(loop.stop_reason(), StopReason::LinkTimeout);
    EXPECT_GT(d.sent[from + 9].q[0][1], 0.4);  // followed while fresh
    for (std::size_t i = from + 11; i < d.sent.size(); ++i)
      EXPECT_LE(d.sent[i].q[0][1] - d.sent[i - 1].q[0][1], d.sent[i - 1].q[0][1] - d.sent[i - 2].q[0][1] + 1e-15);
    EXPECT_LT(d.sent.back().q[0][1], 0.9);
  }
  {
    // The age is judged at now: 9 ms old is used.
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    d.next.age_ns = 9 * kMs;
    run_until_stop(loop, 200, seq, 0.5);
    EXPECT_EQ(loop.stop_reason(), StopReason::None);
    EXPECT_NEAR(d.sent.back().q[0][1], 0.5, 1e-12);
  }
}
TEST(RtLoop, AFrozenHandClockIsAStopWithinTheLinkTimeout) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 50, seq);
  d.freeze_clock = true;  // states keep coming, their time stands still
  d.next.hand_time_ns = 49 * kMs;
  const int n = run_until_stop(loop, 100, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::HandClockFrozen);
  EXPECT_EQ(n, 20);
}

TEST(RtLoop, CommandsNotAppliedAreAStop) {
  // The hand's echo of our command sequence stops following: for the link timeout's worth
  // of states (20), a stop. A blip of 5 does not.
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 50, seq);
  d.echo = false;
  d.next.command_seq = d.sends - 1;  // the echo stands still at the last it gave
  run_until_stop(loop, 5, seq);
  d.echo = true;
  run_until_stop(loop, 5, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  d.echo = false;
  d.next.command_seq = d.sends - 1;
  const int n = run_until_stop(loop, 100, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::CommandLost);
  EXPECT_EQ(n, 20);
}

TEST(RtLoop, RepeatedSendFailuresAreAStop) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 20, seq);
  d.fail_sends = true;
  run_until_stop(loop, 5, seq);
  d.fail_sends = false;
  run_until_stop(loop, 5, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  d.fail_sends = true;
  const int n = run_until_stop(loop, 100, seq);
  EXPECT_EQ(loop.stop_reason(), StopReason::SendFailure);
  EXPECT_EQ(n, 11);  // ten failed sends, judged in the next cycle
}

TEST(RtLoop, MeasuredJointsBeyondTheirLimitsOrTooFastAreAStop) {
  {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    run_until_stop(loop, 20, seq);
    d.next.q[2][2] = 1.72;  // over 1.6 + the tolerance (1.7)
    run_until_stop(loop, 1, seq);
    EXPECT_EQ(loop.stop_reason(), StopReason::JointLimit);
  }
  {
    // 0.5 rad in 10 ms (50 rad/s over the baseline) is a stop; realistic noise is not:
    // 0.1 deg of reading noise and 0.5 deg of backlash switching every 7 states.
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0, 0.1 * kPi / 180);
    for (int i = 0; i < 5000 && loop.stop_reason() == StopReason::None; ++i) {
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t j = 0; j < 4; ++j) d.next.q[f][j] = 0.3 + noise(rng) + ((i / 7) % 2 ? 0.5 : 0.0) * kPi / 180;
      run_until_stop(loop, 1, seq, 0.3);
    }
    EXPECT_EQ(loop.stop_reason(), StopReason::None) << stop_reason_name(loop.stop_reason());
    for (int i = 0; i < 20 && loop.stop_reason() == StopReason::None; ++i) {
      d.next.q[3][1] += 0.05;
      run_until_stop(loop, 1, seq, 0.3);
    }
    EXPECT_EQ(loop.stop_reason(), StopReason::JointSpeed);
  }
}

TEST(RtLoop, TactilePlausibility) {
  // Realistic readings do not trip: noise 0.01 N, a 0.02 N dead zone, 15 % gain error, a
  // slow drift, a finger pressing at 1-3 N while its set-point leads by 0.1 rad.
  auto realistic = [](ScriptedDriver& d, std::mt19937& rng, int i) {
    std::normal_distribution<double> noise(0, 0.01);
    for (std::size_t f = 0; f < 4; ++f) {
      const double truth = f == 0 ? 0.0 : 2.0 + std::sin(1e-3 * i);
      double r = (truth * 1.15 + noise(rng) + 0.02 * std::sin(1e-4 * i));
      if (std::abs(r) < 0.02) r = 0;
      d.next.touch_n[f] = r;
    }
  };
  {
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    std::mt19937 rng(5);
    for (int i = 0; i < 5000 && loop.stop_reason() == StopReason::None; ++i) {
      realistic(d, rng, i);
      run_until_stop(loop, 1, seq, 0.4);
    }
    EXPECT_EQ(loop.stop_reason(), StopReason::None) << stop_reason_name(loop.stop_reason());
  }
  {
    // Negative: one reading is a spike, three of five are a sensor fault.
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    run_until_stop(loop, 20, seq);
    d.next.touch_n[2] = -1.0;
    run_until_stop(loop, 1, seq);
    d.next.touch_n[2] = 0.1;
    run_until_stop(loop, 10, seq);
    EXPECT_EQ(loop.stop_reason(), StopReason::None);
    d.next.touch_n[2] = -1.0;
    EXPECT_EQ(run_until_stop(loop, 10, seq), 3);
    EXPECT_EQ(loop.stop_reason(), StopReason::SensorFault);
  }
  {
    // Stuck at zero while pressing: the index's joints trail its set-point by 0.4 rad and
    // it reads 0 N: a sensor fault after tactile_stuck (150 states).
    ScriptedDriver d;
    ManualClock clock;
    RealTimeLoop loop(d, clock, settings());
    loop.start(0);
    std::uint64_t seq = 0;
    d.next.touch_n = {0.5, 0.5, 0.5, 0.5};
    run_until_stop(loop, 100, seq, 0.7);  // every finger reaches 0.7 (the measured stays 0.3)
    EXPECT_EQ(loop.stop_reason(), StopReason::None);
    d.next.touch_n = {0.5, 0.0, 0.5, 0.5};
    const int n = run_until_stop(loop, 400, seq, 0.7);
    EXPECT_EQ(loop.stop_reason(), StopReason::SensorFault);
    EXPECT_EQ(n, 150);
  }
}

TEST(RtLoop, HoldingAnObjectIsNotReleasedAndTheLiftLowersOnlyIfConfigured) {
  for (const bool release : {false, true}) {
    ScriptedDriver d;
    ManualClock clock;
    RtSettings s = settings();
    s.safe_mode = wire::Mode::Open;
    s.open_releases_object = release;
    s.safe_lower = true;
    s.safe_lower_speed = 5.0;
    RealTimeLoop loop(d, clock, s);
    loop.start(0);
    d.next.touch_n = {1.0, 1.0, 1.0, 0.0};  // three fingers hold something
    d.next.lift_mm = 0;
    std::uint64_t seq = 0;
    run_until_stop(loop, 200, seq);  // lifted to 1 mm
    loop.request_stop();
    run_until_stop(loop, 1, seq);
    EXPECT_TRUE(loop.holding_at_stop());
    while (loop.cycle()) {
    }
    const HandCommand& last = d.sent.back();
    if (release) {
      EXPECT_EQ(last.mode, wire::Mode::Open);
      EXPECT_EQ(last.q[1], s.q_open[1]);
    } else {
      EXPECT_EQ(last.mode, wire::Mode::Hold);
      EXPECT_NEAR(last.q[1][1], 0.4, 1e-9);  // the grip stays
    }
    EXPECT_NEAR(last.lift_mm, 0.0, 1e-9);  // lowered from 1 mm at 5 mm/s
    for (std::size_t i = 1; i < d.sent.size(); ++i)
      EXPECT_LE(std::abs(d.sent[i].lift_mm - d.sent[i - 1].lift_mm), s.lift_speed_max * 1e-3 + 1e-12);
  }
}

TEST(RtLoop, SafetyEventsAlwaysReachTheLogAndDropsAreCounted) {
  // Nobody drains the events; 400 stalls overflow the 256 lesser ones. The stop, its
  // detail and the end are still there, and the drops are counted.
  ScriptedDriver d;
  ManualClock clock;
  RtSettings s = tolerant(settings());
  s.overrun_window_ns = 0;  // every stall tolerated
  RealTimeLoop loop(d, clock, s);
  loop.start(0);
  std::uint64_t seq = 0;
  for (int i = 0; i < 400; ++i) {
    clock.wake_late_once(3 * kMs);
    run_until_stop(loop, 1, seq);
  }
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  d.next.q[0][0] = 0.9;  // beyond its limit: a stop with a detail
  run_until_stop(loop, 1, seq);
  while (loop.cycle()) {
  }
  EXPECT_EQ(loop.events_dropped(), 400u - 255u);  // the ring holds 255
  RtEvent e;
  int safe = 0, detail = 0, stopped = 0;
  while (loop.next_event(e)) {
    safe += e.kind == RtEvent::SafeState;
    detail += e.kind == RtEvent::StopDetail && e.a == 0 && e.b == 0.9;
    stopped += e.kind == RtEvent::Stopped;
  }
  EXPECT_EQ(safe, 1);
  EXPECT_EQ(detail, 1);
  EXPECT_EQ(stopped, 1);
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

TEST(RtLoop, ForceLimitNeedsNOfMStatesAndBacksOffOnlyTheOffendingFinger) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  run_until_stop(loop, 100, seq, 0.7);
  // One spike over the 8 N limit (and another four states later): no stop.
  d.next.touch_n = {1.0, 8.5, 0.5, 0.5};
  run_until_stop(loop, 1, seq, 0.7);
  d.next.touch_n = {1.0, 1.0, 0.5, 0.5};
  run_until_stop(loop, 3, seq, 0.7);
  d.next.touch_n = {1.0, 8.5, 0.5, 0.5};
  run_until_stop(loop, 1, seq, 0.7);
  d.next.touch_n = {1.0, 1.0, 0.5, 0.5};
  run_until_stop(loop, 5, seq, 0.7);
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
  // Sustained: the third state over the limit (2 periods after the first) stops.
  const HandCommand before = d.sent.back();
  d.next.touch_n = {1.0, 8.5, 0.5, 0.5};
  d.next.q[1] = {0.02, 0.33, 0.31, 0.3};
  EXPECT_EQ(run_until_stop(loop, 10, seq, 0.7), 3);
  EXPECT_EQ(loop.stop_reason(), StopReason::ForceLimit);
  // Still pressing: the index backs off, from its measured joints toward the open
  // posture; the others hold where they were, and so does the lift.
  for (int i = 0; i < 150; ++i) loop.cycle();  // braking from 0.7, then backing off at 0.5 rad/s
  const HandCommand& c = d.sent.back();
  EXPECT_LT(c.q[1][1], 0.33);
  EXPECT_GT(c.q[1][1], 0.1);
  for (std::size_t f : {0u, 2u, 3u}) EXPECT_EQ(c.q[f], before.q[f]);
  EXPECT_EQ(c.lift_mm, before.lift_mm);
  // Below the limit's clamp level: the backing off ends, the hand holds.
  d.next.touch_n = {1.0, 3.0, 0.5, 0.5};
  while (loop.cycle()) {
  }
  EXPECT_EQ(d.sent.back().mode, wire::Mode::Hold);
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

/// From the trip on (the last command sent), the commands only slow down, and the loop
/// ends in the safe mode within the braking time (v_max / a_max = 20 ms) plus the linger.
void expect_brakes_then_safe(RealTimeLoop& loop, ScriptedDriver& d) {
  const std::size_t trip = d.sent.size() - 1;
  int n = 0;
  while (loop.cycle()) ++n;
  EXPECT_LE(n, 20 + 5 + 1);
  EXPECT_TRUE(is_safe(d.sent.back()));
  for (std::size_t i = trip + 1; i < d.sent.size(); ++i)
    for (std::size_t f = 0; f < 4; ++f)
      for (std::size_t j = 0; j < 4; ++j)
        EXPECT_LE(std::abs(d.sent[i].q[f][j] - d.sent[i - 1].q[f][j]),
                  std::abs(d.sent[i - 1].q[f][j] - d.sent[i - 2].q[f][j]) + 1e-15);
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
    expect_brakes_then_safe(loop, d);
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
    expect_brakes_then_safe(loop, d);
  }
}

TEST(RtLoop, ForceClampHoldsOnlyThePressingFinger) {
  ScriptedDriver d;
  ManualClock clock;
  RealTimeLoop loop(d, clock, settings());
  loop.start(0);
  std::uint64_t seq = 0;
  d.next.touch_n = {0.5, 0.5, 0.5, 0.5};
  run_until_stop(loop, 100, seq, 0.6);
  d.next.touch_n = {0.5, 5.0, 0.5, 0.5};  // index over the 4 N clamp, under the limit
  d.next.q[1] = {0.01, 0.35, 0.31, 0.32};
  run_until_stop(loop, 100, seq, 0.6);
  const HandCommand& c = d.sent.back();
  EXPECT_EQ(c.mode, wire::Mode::Run);
  for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(c.q[1][j], d.next.q[1][j], 1e-12);  // held where it is
  EXPECT_NEAR(c.q[0][1], 0.6, 1e-12);                                                 // the others track
  EXPECT_EQ(loop.force_clamps(), 1u);
  d.next.touch_n = {0.5, 3.8, 0.5, 0.5};  // under the clamp, above the release level (3.6 N)
  run_until_stop(loop, 10, seq, 0.6);
  EXPECT_NEAR(d.sent.back().q[1][1], d.next.q[1][1], 1e-12);  // still held: no flapping at the edge
  d.next.touch_n = {0.5, 1.0, 0.5, 0.5};
  run_until_stop(loop, 1, seq, 0.6);
  EXPECT_LT(d.sent.back().q[1][1], 0.36);  // released, and the limiter takes it back smoothly
  run_until_stop(loop, 100, seq, 0.6);
  EXPECT_NEAR(d.sent.back().q[1][1], 0.6, 1e-12);
  EXPECT_EQ(loop.stop_reason(), StopReason::None);
}
TEST(RtLoop, OutOfRangeSetPointsAreApproachedWithinTheLimitsNotJumpedTo) {
  // A set-point far outside the joint range is clamped into it, and the command gets
  // there at the velocity and acceleration limits -- never in one cycle.
  ScriptedDriver d;
  ManualClock clock;
  const RtSettings s = settings();
  RealTimeLoop loop(d, clock, s);
  loop.start(0);
  Setpoint sp = setpoint(1);
  sp.q[2] = {2.0, -3.0, 5.0, 0.7};
  loop.post(sp);
  loop.cycle();
  EXPECT_EQ(loop.joint_clamps(), 3u);
  const double dt = 1e-3;
  EXPECT_LE(std::abs(d.sent.back().q[2][2] - 0.3), s.joint_accel_max * dt * dt + 1e-12);  // from rest
  for (int i = 0; i < 1000; ++i) {
    ++sp.seq;
    loop.post(sp);
    loop.cycle();
  }
  const HandCommand& c = d.sent.back();
  EXPECT_NEAR(c.q[2][0], 0.5, 1e-12);
  EXPECT_NEAR(c.q[2][1], -0.2, 1e-12);
  EXPECT_NEAR(c.q[2][2], 1.6, 1e-12);
  EXPECT_NEAR(c.q[2][3], 0.7, 1e-12);
  for (std::size_t i = 1; i < d.sent.size(); ++i)
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_LE(std::abs(d.sent[i].q[2][j] - d.sent[i - 1].q[2][j]), s.joint_speed_max * dt + 1e-12);
      EXPECT_LE(d.sent[i].q[2][j], s.q_max[2][j]);
      EXPECT_GE(d.sent[i].q[2][j], s.q_min[2][j]);
    }
  Setpoint bad = setpoint(5000, 0.9);
  bad.q[0][1] = std::nan("");
  loop.post(bad);
  for (int i = 0; i < 200; ++i) loop.cycle();
  EXPECT_NEAR(d.sent.back().q[0][1], 0.4, 1e-12);  // still the last good set-point
}
TEST(RtLoop, StopRequestIsSafeInTheNextCycleThenLingersAndEnds) {
  for (const char* mode : {"hold", "open"}) {
    ScriptedDriver d;
    ManualClock clock;
    RtSettings s = settings();
    s.safe_mode = std::string(mode) == "open" ? wire::Mode::Open : wire::Mode::Hold;
    RealTimeLoop loop(d, clock, s);
    loop.start(0);
    for (int i = 0; i < 100; ++i) {
      loop.post(setpoint(static_cast<std::uint64_t>(i + 1)));
      loop.cycle();
    }
    const std::uint64_t at = loop.cycles();
    loop.request_stop();  // what the SIGTERM handler does
    loop.cycle();
    EXPECT_EQ(loop.stop_reason(), StopReason::Signal);
    EXPECT_EQ(loop.stop_cycle(), at + 1);
    // Hold: at rest already, the safe mode at once. Open: the move to the open posture
    // goes through the limiter (Run), then the safe mode.
    if (s.safe_mode == wire::Mode::Hold) {
      EXPECT_EQ(d.sent.back().mode, wire::Mode::Hold);
    }
    int lingered = 0;
    while (loop.cycle()) ++lingered;
    EXPECT_GE(lingered, s.safe_linger_cycles - 1);
    EXPECT_EQ(d.sent.back().mode, s.safe_mode);
    if (s.safe_mode == wire::Mode::Open) {
      EXPECT_EQ(d.sent.back().q[3], s.q_open[3]);
    }
    // Once in the safe mode, it stays.
    std::size_t safe_from = d.sent.size() - 1;
    while (safe_from > 0 && is_safe(d.sent[safe_from - 1])) --safe_from;
    EXPECT_GE(safe_from, 100u);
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
  for (auto& q : d.next.q) q[1] = 0.3;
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
  int after = 0;
  while (after < 200) {  // until well after the producer's last post
    if (done.load()) ++after;
    ASSERT_TRUE(loop.cycle());
    const double q = d.sent.back().q[0][1];
    monotone = monotone && q >= last;
    last = q;
    d.sent.clear();
  }
  producer.join();
  EXPECT_TRUE(monotone);
  EXPECT_NEAR(last, 0.3 + 1e-7 * 20000, 1e-12);
}

TEST(RtLoop, PropertyNoCommandedStepExceedsTheLimits) {
  // 10^5 cycles over episodes: random set-points (anywhere, out of range too), random
  // measured poses and tactile readings (clamps engage and release), random faults (a
  // signal, silence, stale states, a sustained force, a frozen clock, a driver fault, a
  // joint beyond its limit) and the safe state after each. Every commanded step from the
  // first Run command on: positions within the limits, |velocity| <= v_max,
  // |acceleration| <= a_max, and the lift's likewise.
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> u(0, 1);
  const RtSettings s = settings();
  const double dt = 1e-3;
  long cycles = 0, episodes = 0, clamps = 0, violations = 0;
  double worst_v = 0, worst_a = 0, worst_lv = 0, worst_la = 0;
  while (cycles < 100000) {
    ScriptedDriver d;
    ManualClock clock;
    RtSettings es = s;
    es.safe_mode = u(rng) < 0.5 ? wire::Mode::Open : wire::Mode::Hold;
    es.safe_lower = u(rng) < 0.3;
    es.safe_lower_speed = 50;
    es.open_releases_object = u(rng) < 0.5;
    RealTimeLoop loop(d, clock, es);
    loop.start(0);
    const int fault_at = 50 + static_cast<int>(u(rng) * 3000);
    const int fault = static_cast<int>(u(rng) * 8);
    std::uint64_t seq = 0;
    Setpoint sp = setpoint(0);
    for (auto& q : d.next.q) q = {0.0, 0.3, 0.3, 0.3};
    HandState start;
    for (int i = 0; i < 20000 && loop.running(); ++i) {
      if (u(rng) < 0.02) {  // a new goal: anywhere, out of range too
        for (auto& q : sp.q)
          for (double& v : q) v = -2.0 + 4.0 * u(rng);
        sp.lift_mm = -50 + 300 * u(rng);
      }
      sp.seq = ++seq;
      if (loop.stop_reason() == StopReason::None) loop.post(sp);
      // The measured pose follows the command loosely, with noise; the index presses now and then.
      const HandCommand& last = d.sent.empty() ? HandCommand{} : d.sent.back();
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t j = 0; j < 4; ++j)
          d.next.q[f][j] += 0.05 * ((d.sent.empty() ? 0.3 : last.q[f][j]) - d.next.q[f][j]) + 1e-3 * (u(rng) - 0.5);
      d.next.touch_n[1] = u(rng) < 0.3 ? 4.0 + 3.0 * u(rng) : 1.0 * u(rng);
      d.next.touch_n[0] = u(rng) < 0.01 ? 9.0 : 0.5;  // single spikes over the limit
      if (i == 0) start = d.next;                     // the first state: where the run starts, at rest
      if (i == fault_at) {
        switch (fault) {
          case 0:
            loop.request_stop();
            break;
          case 1:
            d.deliver = false;
            break;
          case 2:
            d.next.age_ns = 50 * kMs;
            break;
          case 3:
            d.next.touch_n[2] = 9.0;
            break;
          case 4:
            d.freeze_clock = true;
            d.next.hand_time_ns = clock.now_ns();
            break;
          case 5:
            d.fault = true;
            break;
          case 6:
            d.next.q[3][0] = 1.0;
            break;
          default:
            loop.abort_internal();
            break;
        }
      }
      if (i > fault_at && fault == 3) d.next.touch_n[2] = 9.0;
      if (i > fault_at && fault == 6) d.next.q[3][0] = 1.0;
      loop.cycle();
      ++cycles;
    }
    clamps += static_cast<long>(loop.force_clamps());
    ++episodes;
    // Check the commanded motion from the first Run command on.
    std::size_t first = 0;
    while (first < d.sent.size() && d.sent[first].mode != wire::Mode::Run) ++first;
    // Before the first Run command: at rest, at the first state's pose (the Hold commands
    // before it carry that pose).
    HandCommand rest;
    rest.q = start.q;
    rest.lift_mm = start.lift_mm;
    double pv[4][4] = {}, plv = 0;
    for (std::size_t i = first; i < d.sent.size(); ++i) {
      const HandCommand& a = i == first ? rest : d.sent[i - 1];
      const HandCommand& b = d.sent[i];
      for (std::size_t f = 0; f < 4; ++f)
        for (std::size_t j = 0; j < 4; ++j) {
          const double v = (b.q[f][j] - a.q[f][j]) / dt;
          const double acc = (v - pv[f][j]) / dt;
          worst_v = std::max(worst_v, std::abs(v) / s.joint_speed_max);
          worst_a = std::max(worst_a, std::abs(acc) / s.joint_accel_max);
          violations += b.q[f][j] > s.q_max[f][j] + 1e-12 || b.q[f][j] < s.q_min[f][j] - 1e-12;
          pv[f][j] = v;
        }
      const double lv = (b.lift_mm - a.lift_mm) / dt;
      worst_lv = std::max(worst_lv, std::abs(lv) / s.lift_speed_max);
      worst_la = std::max(worst_la, std::abs((lv - plv) / dt) / s.lift_accel_max);
      violations += b.lift_mm > s.lift_max_mm + 1e-12 || b.lift_mm < s.lift_min_mm - 1e-12;
      plv = lv;
    }
  }
  EXPECT_GE(cycles, 100000);
  EXPECT_GT(episodes, 10);
  EXPECT_GT(clamps, 100);  // the clamp engaged and released often
  EXPECT_EQ(violations, 0);
  // Relative to the limit (1 = at it): floating-point rounding only.
  EXPECT_LE(worst_v, 1 + 1e-9);
  EXPECT_LE(worst_a, 1 + 1e-6);
  EXPECT_LE(worst_lv, 1 + 1e-9);
  EXPECT_LE(worst_la, 1 + 1e-6);
  EXPECT_GT(worst_v, 0.99);  // and the limits were reached: the test drove the limiter hard
  EXPECT_GT(worst_a, 0.99);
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

/// The instruments cannot work under AddressSanitizer (it owns malloc and the threads'
/// system calls): a test that relies on them says so instead of passing unchecked.
#define SKIP_WITHOUT_INSTRUMENTS()                                                              \
  if (!testing::malloc_interposed())                                                            \
  GTEST_SKIP() << "built with AddressSanitizer: allocations, locks and system calls cannot be " \
                  "counted (the sanitizer owns malloc and makes system calls of its own); the " \
                  "ordinary build checks them"

TEST(RtHygiene, SimDriverTenThousandCyclesNoAllocationNoLock) {
  SKIP_WITHOUT_INSTRUMENTS();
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
  EXPECT_FALSE(loop.running());  // tripped, lingered and ended inside the count
  EXPECT_EQ(loop.timing().cycles(), 20u + 9850u + 101u);
  EXPECT_EQ(c.allocations, 0u);
  EXPECT_EQ(c.locks, 0u);
}

TEST(RtHygiene, UdpDriverTenThousandCyclesOnlyIoAndSleepSystemCalls) {
  SKIP_WITHOUT_INSTRUMENTS();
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
  s.max_state_age_ns = 60'000 * kMs;
  s.overrun_max_stall_ns = 60'000 * kMs;
  s.overrun_window_ns = 0;  // the overrun budget off: this is a wall-clock count on a virtual machine
  s.joint_speed_stop = 1e9;
  RealTimeLoop loop(d, clock, s, 10000);
  loop.start(clock.now_ns());
  loop.post(setpoint(1));
  bool trapped = false;
  const testing::RtCounts c = count_cycles(loop, 10000, true, trapped, 9800);
  stop = true;
  peer.join();
  EXPECT_EQ(loop.stop_reason(), StopReason::Signal) << stop_reason_name(loop.stop_reason());
  EXPECT_GT(loop.force_clamps(), 0u);       // the clamp's path ran too
  EXPECT_GT(d.counters().accepted, 1000u);  // the states came and were taken
  EXPECT_EQ(c.allocations, 0u);
  EXPECT_EQ(c.locks, 0u);
  if (trapped) {
    EXPECT_EQ(c.syscalls, 0u) << "first trapped system call: " << (c.trapped_seen == 0 ? -1 : c.syscall_numbers[0]);
  } else {
    GTEST_SKIP() << "seccomp unavailable here: allocations and locks were checked, system calls could not be";
  }
}

TEST(RtHygiene, TheInstrumentsSeeWhatTheyShould) {
  SKIP_WITHOUT_INSTRUMENTS();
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
  EXPECT_GE(c.allocations, 1u);
  EXPECT_EQ(c.locks, 1u);
  if (!trapped) GTEST_SKIP() << "seccomp unavailable here: the system-call instrument cannot be shown to work";
  EXPECT_EQ(c.syscalls, 1u);
}

}  // namespace
}  // namespace vgrasp
