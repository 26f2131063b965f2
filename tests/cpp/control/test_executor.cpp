// The grasp executor on the simulated hand: calibration against the camera's true
// projection, visual servo convergence, contact detection, force control, whole grasps,
// the tactile baseline, faults and determinism. Suites named *Slow run whole trials of
// every object; `ctest -E Slow` leaves them out.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/profiles.h"
#include "sim/trial.h"

namespace vgrasp {
namespace {

/// The exact world (realism profile "ideal"): these regression tests check the executor
/// against today's exact plant; tests/cpp/sim/test_realism.cpp runs it under "realistic".
Config ideal() {
  Config c;
  apply_profile(c, "ideal");
  return c;
}

/// The true image Jacobian of finger f's LED at its start: the derivative of the camera's
/// projection of the LED (the tip sphere's lowest point) with respect to the fingertip's
/// position in the tip plane. The test may read the truth; the controller never does.
Eigen::Matrix2d true_jacobian(const CameraModel& cam, const HandGeometry& g, const Vec2& tip_mm) {
  const double z = g.tip_plane_height_mm - g.tip_radius_mm;
  auto proj = [&](const Vec2& p) { return *cam.project(Eigen::Vector3d(p.x(), p.y(), z)); };
  const double h = 0.01;
  Eigen::Matrix2d J;
  J.col(0) = (proj(tip_mm + Vec2(h, 0)) - proj(tip_mm - Vec2(h, 0))) / (2 * h);
  J.col(1) = (proj(tip_mm + Vec2(0, h)) - proj(tip_mm - Vec2(0, h))) / (2 * h);
  return J;
}

const TrialOutcome& hexagon_trial() {
  static const TrialOutcome out = run_trial(random_trial("hexagon", Strategy::Vision, 7), ideal());
  return out;
}

TEST(Execution, CalibratedJacobianMatchesTrueProjection) {
  const TrialOutcome& o = hexagon_trial();
  const HandGeometry g = default_hand_geometry();
  for (int f = 0; f < 4; ++f) {
    const Eigen::Matrix2d Jt = true_jacobian(o.camera, g, g.fingers[static_cast<std::size_t>(f)].start_mm);
    const Eigen::Matrix2d& J = o.report.fingers[static_cast<std::size_t>(f)].jacobian;
    const double rel = (J - Jt).norm() / Jt.norm();
    EXPECT_LT(rel, 0.05) << "finger " << f << "\nmeasured\n" << J << "\ntrue\n" << Jt;
  }
}

TEST(Execution, VisualServoConvergesWithinTwoPixels) {
  const TrialOutcome& o = hexagon_trial();
  ASSERT_TRUE(o.report.plan.has_value()) << o.report.failure;
  for (const FingerReport& f : o.report.fingers) {
    EXPECT_GT(f.servo_iterations, 0);
    EXPECT_LT(f.final_image_error_px, 2.0);
  }
}

TEST(Execution, ContactDetectedAndForcesWithinTolerance) {
  const TrialOutcome& o = hexagon_trial();
  const ExecutionConfig e;
  // The force phase servos the grip's scale (the sum of the readings over the sum of the
  // targets) to 1 within force_tolerance; the ratios between the fingers are the object's
  // equilibrium's, which the plan's are when the contacts lie where they were planned
  // (docs/execution.md), so each finger is held to 30 %, as in the realistic trials.
  double sum_measured = 0, sum_target = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    const FingerReport& r = o.report.fingers[f];
    EXPECT_TRUE(r.contact) << "finger " << f;
    ASSERT_GT(r.target_force_n, 0.0);
    sum_measured += r.measured_force_n;
    sum_target += r.target_force_n;
    EXPECT_NEAR(r.measured_force_n, r.target_force_n, 0.3 * r.target_force_n + 0.05) << "finger " << f;
    // The tactile reading is what the controller servoed; the true contact force agrees
    // with it (the touch sensor's noise and the 1/cos(psi) effect aside).
    EXPECT_GT(o.contact_force_n[f], 0.5 * r.target_force_n) << "finger " << f;
  }
  EXPECT_NEAR(sum_measured / sum_target, 1.0, e.force_tolerance + 0.01 / sum_target);
}

TEST(Execution, HexagonPickedUpAndHeld) {
  const TrialOutcome& o = hexagon_trial();
  EXPECT_TRUE(o.picked_up) << o.report.failed_phase << ": " << o.report.failure;
  EXPECT_TRUE(o.held) << o.report.failed_phase << ": " << o.report.failure;
  EXPECT_TRUE(o.report.failure.empty()) << o.report.failure;
  EXPECT_GT(o.lift_height_mm, 0.8 * ExecutionConfig{}.lift_mm);
  ASSERT_FALSE(o.report.phases.empty());
  for (const PhaseReport& p : o.report.phases) EXPECT_TRUE(p.ok) << p.name << ": " << p.message;
}

TEST(Execution, SameSpecSameResult) {
  const TrialSpec s = random_trial("triangle", Strategy::Vision, 3);
  const TrialOutcome a = run_trial(s, ideal()), b = run_trial(s, ideal());
  EXPECT_EQ(a.report.failure, b.report.failure);
  EXPECT_EQ(a.lift_height_mm, b.lift_height_mm);
  EXPECT_EQ(a.final_height_mm, b.final_height_mm);
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_EQ(a.report.fingers[f].servo_iterations, b.report.fingers[f].servo_iterations);
    EXPECT_EQ(a.report.fingers[f].measured_force_n, b.report.fingers[f].measured_force_n);
  }
}

TEST(Execution, TactileBaselineTouchesWithAllFingers) {
  const TrialOutcome o = run_trial(random_trial("hexagon", Strategy::Tactile, 5), ideal());
  for (std::size_t f = 0; f < 4; ++f)
    EXPECT_TRUE(o.report.fingers[f].contact) << "finger " << f << ": " << o.report.failure;
  EXPECT_TRUE(o.picked_up) << o.report.failure;
  EXPECT_FALSE(o.report.plan.has_value());
}

// ---- faults: handled, reported, never a crash

TEST(ExecutionFaults, ShortlyHiddenLedIsWaitedOut) {
  TrialSpec s = random_trial("square", Strategy::Vision, 11);
  // The visual servo's frames are the trial's last ones (one per iteration); how many the
  // calibration takes before them depends on how soon the LEDs stand still after each move.
  const TrialOutcome clean = run_trial(s, ideal());
  int servo_frames = 0;
  for (const FingerReport& f : clean.report.fingers) servo_frames = std::max(servo_frames, f.servo_iterations);
  ASSERT_GT(servo_frames, 12) << clean.report.failure;
  s.faults.hide_led_finger = 1;
  s.faults.hide_led_from = clean.report.frames - servo_frames + 4;  // during the visual servo
  s.faults.hide_led_frames = 6;
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_GT(o.report.fingers[1].led_lost_frames, 0);
  EXPECT_TRUE(o.held) << o.report.failed_phase << ": " << o.report.failure;
}

TEST(ExecutionFaults, LedHiddenForGoodFailsWithReason) {
  TrialSpec s = random_trial("square", Strategy::Vision, 11);
  s.faults.hide_led_finger = 2;
  s.faults.hide_led_from = 0;  // never seen: calibration cannot find four LEDs
  s.faults.hide_led_frames = 100000;
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_FALSE(o.picked_up);
  EXPECT_NE(o.report.failure.find("LED lost"), std::string::npos) << o.report.failure;
  EXPECT_FALSE(o.report.failed_phase.empty());
}

TEST(ExecutionFaults, DroppedFramesAreSkipped) {
  TrialSpec s = random_trial("square", Strategy::Vision, 11);
  s.faults.drop_frames = {2, 3, 25, 26, 27, 40};
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_EQ(o.report.dropped_frames, 6);
  EXPECT_TRUE(o.held) << o.report.failed_phase << ": " << o.report.failure;
}

TEST(ExecutionFaults, ExtraNoiseIsSurvived) {
  TrialSpec s = random_trial("square", Strategy::Vision, 11);
  s.faults.extra_noise_sigma = 12;
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_TRUE(o.held) << o.report.failed_phase << ": " << o.report.failure;
}

TEST(ExecutionFaults, AnObjectOutOfReachIsNoContactNotACrash) {
  TrialSpec s = random_trial("circle", Strategy::Tactile, 2);
  s.outline_mm = Polygon{Vec2(-3, -3), Vec2(3, -3), Vec2(3, 3), Vec2(-3, 3)};  // too small to be touched by all four
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_FALSE(o.picked_up);
  EXPECT_FALSE(o.report.failure.empty());
}

// ---- every paper object, one randomised vision trial each (slow: ~1 s per object)

class ExecutionSlow : public ::testing::TestWithParam<std::string> {};

// Every trial picks the object up; it is held through manipulation in at least two of
// (up to) three trials. A single held-or-not verdict is not a regression check: even in the
// ideal world the triangle is held in about 9 of 10 random trials (26-28 of 30 measured
// over trials 1-30 with this round's planner and vision defaults and with either reverted),
// so any legitimate change of the plan moves a given trial across the line.
TEST_P(ExecutionSlow, VisionGraspLiftAndManipulate) {
  int held = 0, run = 0;
  for (std::uint64_t seed = 21; seed < 24 && held < 2; ++seed, ++run) {
    const TrialOutcome o = run_trial(random_trial(GetParam(), Strategy::Vision, seed), ideal());
    EXPECT_TRUE(o.picked_up) << "trial " << seed << ": " << o.report.failed_phase << ": " << o.report.failure;
    if (o.held)
      ++held;
    else
      std::printf("trial %llu not held: %s: %s\n", static_cast<unsigned long long>(seed), o.report.failed_phase.c_str(),
                  o.report.failure.c_str());
  }
  EXPECT_GE(held, 2) << "held in " << held << " of " << run << " trials";
}

INSTANTIATE_TEST_SUITE_P(NineObjects, ExecutionSlow,
                         ::testing::Values("cross", "circle", "hexagon", "pentagon", "pie_slice", "square", "star",
                                           "trapezoid", "triangle"));

}  // namespace
}  // namespace vgrasp

namespace vgrasp {
namespace {

// ---- how outcomes are judged, and settings the hand cannot follow

TEST(TrialJudging, AnAbortedManipulationIsAManipulationFailure) {
  Config cfg = ideal();
  cfg.execution.manip_rotation_deg = 90;  // far beyond the fingers' ranges: the grasp breaks
  cfg.execution.manip_translation_mm = 50;
  const TrialOutcome o = run_trial(random_trial("hexagon", Strategy::Vision, 1), cfg);
  EXPECT_TRUE(o.picked_up);
  EXPECT_FALSE(o.held);
  EXPECT_EQ(o.report.failed_phase, "manipulate");
  EXPECT_NE(o.report.failure.find("finger out of range"), std::string::npos) << o.report.failure;
}

TEST(TrialJudging, ADropDuringTheLiftIsNotAPickUp) {
  Config cfg = ideal();
  cfg.execution.tactile_further_mm = 50;  // squeezes the object out from between the fingers
  // (a draw in which the controller notices the drop; the truth judge says not picked in all)
  const TrialOutcome o = run_trial(random_trial("hexagon", Strategy::Tactile, 1000004), cfg);
  EXPECT_EQ(o.report.failed_phase, "lift") << o.report.failure;
  EXPECT_FALSE(o.picked_up);
  EXPECT_FALSE(o.held);
}

TEST(ExecutionLimits, ACalibrationMoveBeyondTheRangeStopsTheTrial) {
  Config cfg = ideal();
  cfg.execution.calibration_move_mm = 10;  // the index starts 8 mm inside its range
  const TrialOutcome o = run_trial(random_trial("hexagon", Strategy::Vision, 1), cfg);
  EXPECT_EQ(o.report.failed_phase, "calibrate");
  EXPECT_NE(o.report.failure.find("cannot move"), std::string::npos) << o.report.failure;
}

TEST(ExecutionLimits, AnUnstableSimulationIsAConfigError) {
  Config cfg = ideal();
  cfg.simulation.servo_kp = 100;
  cfg.simulation.joint_damping = 0;
  EXPECT_THROW(run_trial(random_trial("hexagon", Strategy::Vision, 1), cfg), ConfigError);
}

TEST(ExecutionLimits, AFingertipIsNotTakenForTheObject) {
  TrialSpec s = random_trial("hexagon", Strategy::Vision, 1);
  s.outline_mm = Polygon{Vec2(0, 0), Vec2(3, 0), Vec2(3, 3), Vec2(0, 3)};  // smaller than the vision's smallest region
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_EQ(o.report.failed_phase, "plan");
  EXPECT_NE(o.report.failure.find("no object found"), std::string::npos) << o.report.failure;
}

TEST(ExecutionLimits, NoFramesAtAllIsSaidSo) {
  TrialSpec s = random_trial("hexagon", Strategy::Vision, 1);
  for (int k = 0; k < 3000; ++k) s.faults.drop_frames.push_back(k);
  const TrialOutcome o = run_trial(s, ideal());
  EXPECT_NE(o.report.failure.find("no frame"), std::string::npos) << o.report.failure;
  TrialSpec later = random_trial("hexagon", Strategy::Vision, 1);
  for (int k = 22; k < 3000; ++k) later.faults.drop_frames.push_back(k);
  const TrialOutcome o2 = run_trial(later, ideal());
  EXPECT_NE(o2.report.failure.find("no frame"), std::string::npos) << o2.report.failure;
}

TEST(TrialSpecs, BadPlacementsAndOutlinesAreInputErrors) {
  EXPECT_THROW(random_trial("hexagon", Strategy::Vision, 1, -1.0), InputError);
  EXPECT_THROW(random_trial("hexagon", Strategy::Vision, 1, 1e6), InputError);
  TrialSpec s = random_trial("hexagon", Strategy::Vision, 1);
  s.outline_mm = Polygon{Vec2(0, 0), Vec2(40, 20), Vec2(40, 0), Vec2(0, 30)};  // crosses itself
  EXPECT_THROW(run_trial(s, ideal()), InputError);
  s.outline_mm = Polygon{Vec2(-60, -60), Vec2(60, -60), Vec2(60, 60), Vec2(-60, 60)};  // over the fingertips
  EXPECT_THROW(run_trial(s, ideal()), InputError);
}

}  // namespace
}  // namespace vgrasp

namespace vgrasp {
namespace {

// ---- the options: an online Jacobian, a mirrored camera, the experiment's click

TEST(ExecutionOptions, BroydenMirrorAndGivenSeedEachGraspTheTriangle) {
  Config broyden = ideal(), mirror = ideal(), given = ideal();
  broyden.execution.broyden = true;
  mirror.camera.mirror = true;  // the image Jacobians then have negative determinants
  given.execution.seed = "given";
  for (const Config* cfg : {&broyden, &mirror, &given}) {
    const TrialOutcome o = run_trial(random_trial("triangle", Strategy::Vision, 1000003), *cfg);
    EXPECT_TRUE(o.held) << o.report.failed_phase << ": " << o.report.failure;
    if (cfg == &mirror) {
      for (const FingerReport& f : o.report.fingers) EXPECT_LT(f.jacobian.determinant(), 0.0);
    }
    if (cfg == &given) {
      EXPECT_EQ(o.report.seed_source, "given");
    }
  }
}

}  // namespace
}  // namespace vgrasp
