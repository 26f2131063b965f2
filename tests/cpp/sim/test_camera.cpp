// The simulated camera under the table: the pinhole model (nominal and random), the
// renderer (what the planner and the LED detector get from it), faults, timing.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <limits>
#include <tuple>

#include "../test_support.h"
#include "control/hand_mask.h"
#include "control/leds.h"
#include "core/errors.h"
#include "core/profiles.h"
#include "grasp/planner.h"
#include "sim/camera.h"
#include "sim/objects.h"
#include "sim/plant.h"
#include "sim/trial.h"

using namespace vgrasp;

namespace {

constexpr double kDeg = test::kPi / 180.0;

const std::array<Eigen::Vector3d, 4> kStartTips = test::start_tips();

Polygon project_polygon(const CameraModel& m, const std::vector<Eigen::Vector3d>& pts) {
  Polygon out;
  for (const Eigen::Vector3d& p : pts) out.push_back(*m.project(p));
  return out;
}

// The least distance from any start LED's disc to the image's edge (pixel centres 0 .. w - 1),
// also after the calibration moves of +-d mm in x and y; negative: a disc leaves the image.
double start_led_margin(const CameraModel& m, const CameraConfig& cfg, double d) {
  double worst = 1e9;
  for (const Eigen::Vector3d& tip : kStartTips)
    for (const double dx : {-d, 0.0, d})
      for (const double dy : {-d, 0.0, d}) {
        const Eigen::Vector3d led = led_point(tip + Eigen::Vector3d(dx, dy, 0), 6.0);
        const Vec2 p = *m.project(led);
        const double r = m.fx * cfg.led_radius_mm / (m.R * led + m.t).z();
        worst = std::min(
            {worst, p.x() - r + 0.5, p.y() - r + 0.5, m.width - 0.5 - (p.x() + r), m.height - 0.5 - (p.y() + r)});
      }
  return worst;
}

std::array<Vec2, 4> projected_leds(const CameraModel& m, const CameraScene& s) {
  std::array<Vec2, 4> out;
  for (std::size_t i = 0; i < 4; ++i) out[i] = *m.project(led_point(s.fingertips[i], s.tip_radius_mm));
  return out;
}

/// The part of a polygon inside the axis-aligned box [x0, x1] x [y0, y1] (Sutherland-Hodgman).
Polygon clip_to_box(Polygon poly, double x0, double y0, double x1, double y1) {
  // Each half-plane as (axis, bound, keep_below).
  const std::array<std::tuple<int, double, bool>, 4> planes = {
      std::make_tuple(0, x0, false), std::make_tuple(0, x1, true), std::make_tuple(1, y0, false),
      std::make_tuple(1, y1, true)};
  for (const auto& [axis, bound, below] : planes) {
    const auto inside = [&](const Vec2& p) { return below ? p[axis] <= bound : p[axis] >= bound; };
    Polygon out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      if (inside(a)) out.push_back(a);
      if (inside(a) != inside(b)) out.push_back(a + (b - a) * ((bound - a[axis]) / (b[axis] - a[axis])));
    }
    poly = out;
  }
  return poly;
}

/// Standard deviation of the grey levels in a patch.
double patch_std(const cv::Mat& img, const cv::Rect& r) {
  cv::Scalar mean, sd;
  cv::meanStdDev(img(r), mean, sd);
  return sd[0];
}

}  // namespace

TEST(CameraModel, NominalProjectionExact) {
  CameraConfig cfg;
  cfg.distance_mm = 500;
  cfg.focal_px = 2000;
  const CameraModel m = CameraModel::nominal(cfg);
  EXPECT_EQ(m.width, 640);
  EXPECT_EQ(m.height, 480);
  EXPECT_DOUBLE_EQ(m.cx, 319.5);
  EXPECT_DOUBLE_EQ(m.cy, 239.5);
  EXPECT_TRUE(m.centre_world().isApprox(Eigen::Vector3d(0, 0, -500)));
  for (const Vec2& xy : {Vec2(0, 0), Vec2(10, 0), Vec2(0, -20), Vec2(-33.25, 41.5), Vec2(70, -50)}) {
    const auto p = m.project(Eigen::Vector3d(xy.x(), xy.y(), 0));
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x(), m.cx + 4 * xy.x(), 1e-9);
    EXPECT_NEAR(p->y(), m.cy + 4 * xy.y(), 1e-9);
    // Higher up, farther from the camera: smaller.
    const auto q = m.project(Eigen::Vector3d(xy.x(), xy.y(), 12));
    EXPECT_NEAR(q->x(), m.cx + 2000 * xy.x() / 512, 1e-9);
    EXPECT_NEAR(q->y(), m.cy + 2000 * xy.y() / 512, 1e-9);
    const Eigen::Matrix2d J = *m.plane_jacobian(Eigen::Vector3d(xy.x(), xy.y(), 0));
    EXPECT_TRUE(J.isApprox(4 * Eigen::Matrix2d::Identity(), 1e-12)) << J;
  }
  EXPECT_FALSE(m.project(Eigen::Vector3d(0, 0, -500)));  // in the optical centre's plane
  EXPECT_FALSE(m.project(Eigen::Vector3d(3, 4, -800)));  // behind the camera
  EXPECT_FALSE(m.plane_jacobian(Eigen::Vector3d(3, 4, -800)));
}

TEST(CameraModel, RandomWithinBounds) {
  const CameraConfig cfg;
  double tilt_seen = 0, yaw_seen = 0, shift_seen = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CameraModel m = CameraModel::random(cfg, seed);
    EXPECT_EQ(m.width, cfg.width);
    EXPECT_EQ(m.height, cfg.height);
    EXPECT_EQ(m.fx, m.fy);
    EXPECT_LE(std::abs(m.fx / cfg.focal_px - 1), cfg.focal_jitter);
    EXPECT_LE(std::abs(m.cx - 319.5), cfg.principal_jitter_px);
    EXPECT_LE(std::abs(m.cy - 239.5), cfg.principal_jitter_px);
    EXPECT_TRUE((m.R * m.R.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    EXPECT_NEAR(m.R.determinant(), 1.0, 1e-12);
    // The optical axis (camera z in the world) points up, within tilt_max of vertical.
    const Eigen::Vector3d axis = m.R.row(2).transpose();
    const double tilt = std::acos(axis.z()) / kDeg;
    EXPECT_LE(tilt, cfg.tilt_max_deg + 1e-9);
    // The axis meets the table at the aim point, within shift_max of the origin, at
    // distance_mm +- jitter from the optical centre.
    const Eigen::Vector3d c = m.centre_world();
    EXPECT_LT(c.z(), 0.0);
    const Eigen::Vector3d aim = c + (-c.z() / axis.z()) * axis;
    EXPECT_LE(std::abs(aim.x()), cfg.shift_max_mm + 1e-9);
    EXPECT_LE(std::abs(aim.y()), cfg.shift_max_mm + 1e-9);
    EXPECT_LE(std::abs((aim - c).norm() - cfg.distance_mm), cfg.distance_jitter_mm + 1e-9);
    // The aim point images at the principal point.
    const Vec2 pa = *m.project(aim);
    EXPECT_NEAR(pa.x(), m.cx, 1e-6);
    EXPECT_NEAR(pa.y(), m.cy, 1e-6);
    // Yaw: the camera's x axis against world x (tilt bends it by a second-order amount).
    const double yaw = std::atan2(m.R(0, 1), m.R(0, 0)) / kDeg;
    EXPECT_LE(std::abs(yaw), cfg.yaw_max_deg + 0.2);
    tilt_seen = std::max(tilt_seen, tilt);
    yaw_seen = std::max(yaw_seen, std::abs(yaw));
    shift_seen = std::max({shift_seen, std::abs(aim.x()), std::abs(aim.y())});
  }
  // The draws fill their ranges.
  EXPECT_GT(tilt_seen, 0.9 * cfg.tilt_max_deg);
  EXPECT_GT(yaw_seen, 0.9 * cfg.yaw_max_deg);
  EXPECT_GT(shift_seen, 0.9 * cfg.shift_max_mm);
}

TEST(CameraModel, RandomReproducibleAndSeedsDiffer) {
  const CameraConfig cfg;
  const CameraModel a = CameraModel::random(cfg, 42), b = CameraModel::random(cfg, 42);
  const CameraModel c = CameraModel::random(cfg, 43);
  EXPECT_EQ(a.R, b.R);
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.fx, b.fx);
  EXPECT_EQ(a.cx, b.cx);
  EXPECT_EQ(a.cy, b.cy);
  EXPECT_NE(a.fx, c.fx);
  EXPECT_NE(a.cx, c.cx);
  EXPECT_GT((a.R - c.R).norm(), 1e-6);
  EXPECT_GT((a.t - c.t).norm(), 1e-6);
}

TEST(CameraModel, RandomKeepsTheOriginNearThePrincipalPoint) {
  const CameraConfig cfg;
  // The origin is at most shift_max * sqrt(2) from the aim point; imaged at no more than
  // focal (1 + jitter) / ((distance - jitter) cos(tilt)) px per mm, plus a little perspective.
  const double bound = 1.05 * std::sqrt(2.0) * cfg.shift_max_mm * cfg.focal_px * (1 + cfg.focal_jitter) /
                       ((cfg.distance_mm - cfg.distance_jitter_mm) * std::cos(cfg.tilt_max_deg * kDeg));
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const CameraModel m = CameraModel::random(cfg, seed);
    const Vec2 p = *m.project(Eigen::Vector3d::Zero());
    worst = std::max(worst, (p - Vec2(m.cx, m.cy)).norm());
  }
  std::printf("origin to principal point: at most %.1f px over 300 cameras (bound %.1f px)\n", worst, bound);
  EXPECT_LE(worst, bound);
  EXPECT_GT(worst, 0.5 * bound);
}

// The defaults keep the whole hand in view: every random camera sees each start LED
// whole, also after the calibration moves (+-calibration_move_mm in x and y).
TEST(CameraModel, DefaultBoundsKeepTheStartLedsInView) {
  const CameraConfig cfg;
  const double d = ExecutionConfig{}.calibration_move_mm;
  double worst = 1e9;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed)
    worst = std::min(worst, start_led_margin(CameraModel::random(cfg, seed), cfg, d));
  std::printf("start LEDs: at least %.1f px inside the image over 2000 random cameras\n", worst);
  EXPECT_GT(worst, 5.0);
}

TEST(CameraModel, MirrorReversesTheImage) {
  CameraConfig cfg;
  CameraConfig mirrored = cfg;
  mirrored.mirror = true;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const CameraModel m = CameraModel::random(cfg, seed), mm = CameraModel::random(mirrored, seed);
    EXPECT_NEAR(mm.R.determinant(), -1.0, 1e-12);
    for (const Eigen::Vector3d& w :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(30, -20, 0), Eigen::Vector3d(-40, 25, 12)}) {
      const Eigen::Matrix2d J = *m.plane_jacobian(w), Jm = *mm.plane_jacobian(w);
      EXPECT_GT(J.determinant(), 0.0);
      EXPECT_LT(Jm.determinant(), 0.0);
      // Against central differences of project().
      const double h = 1e-3;
      Eigen::Matrix2d Jn;
      Jn.col(0) = (*mm.project(w + Eigen::Vector3d(h, 0, 0)) - *mm.project(w - Eigen::Vector3d(h, 0, 0))) / (2 * h);
      Jn.col(1) = (*mm.project(w + Eigen::Vector3d(0, h, 0)) - *mm.project(w - Eigen::Vector3d(0, h, 0))) / (2 * h);
      EXPECT_LT((Jn - Jm).norm(), 1e-5) << Jn << "\nvs\n" << Jm;
      // The same draw mirrored: x reflected about the principal point, y unchanged.
      const Vec2 p = *m.project(w), pm = *mm.project(w);
      EXPECT_NEAR(pm.x() - mm.cx, -(p.x() - m.cx), 1e-9);
      EXPECT_NEAR(pm.y(), p.y(), 1e-9);
    }
  }
}

TEST(CameraModel, ImpossibleSettingsThrow) {
  CameraConfig cfg;
  cfg.distance_jitter_mm = 600;
  VG_EXPECT_THROW_MSG(CameraModel::random(cfg, 1), InputError, "camera.distance_jitter_mm");
  cfg = CameraConfig{};
  cfg.focal_px = 0;
  VG_EXPECT_THROW_MSG(CameraModel::nominal(cfg), InputError, "camera.focal_px");
  cfg = CameraConfig{};
  cfg.tilt_max_deg = 90;
  VG_EXPECT_THROW_MSG(CameraModel::random(cfg, 1), InputError, "camera.tilt_max_deg");
  cfg = CameraConfig{};
  cfg.led_level = 300;
  VG_EXPECT_THROW_MSG(SimCamera(CameraModel::nominal(cfg), cfg), InputError, "camera.led_level");
  CameraFaults f;
  f.hide_led_finger = 4;
  VG_EXPECT_THROW_MSG(SimCamera(CameraModel::nominal(CameraConfig{}), CameraConfig{}, 1, f), InputError,
                      "hide_led_finger");
}

// Without blur and noise, the grey levels give back the exact area coverage of the
// projected footprint, also where the image's border cuts it.
TEST(SimCamera, FootprintCoverageIsExact) {
  CameraConfig cfg;
  cfg.blur_sigma_px = 0;
  cfg.noise_sigma = 0;
  CameraScene blank;
  for (Eigen::Vector3d& p : blank.fingertips) p = Eigen::Vector3d(0, 0, -2000);  // behind the camera
  struct Case {
    const char* object;
    double yaw_deg, x_mm, y_mm;
    int camera;
  };
  for (const Case& c : {Case{"star", 0, 0, 0, 0}, Case{"square", 30, -85, 10, 0}, Case{"triangle", 10, 78, 58, 1},
                        Case{"pie_slice", -20, 5, -60, 2}, Case{"circle", 0, 3, -2, 3}}) {
    SCOPED_TRACE(c.object);
    const CameraModel m = c.camera == 0 ? CameraModel::nominal(cfg) : CameraModel::random(cfg, 500 + c.camera);
    SimCamera camera(m, cfg);
    const cv::Mat bg = *camera.render(blank);
    CameraScene s = blank;
    const double a = c.yaw_deg * kDeg;
    for (const Vec2& p : object_spec(c.object).outline_mm)
      s.object_bottom.emplace_back(c.x_mm + std::cos(a) * p.x() - std::sin(a) * p.y(),
                                   c.y_mm + std::sin(a) * p.x() + std::cos(a) * p.y(), 0.0);
    const cv::Mat img = *camera.render(s);
    const Polygon visible = clip_to_box(project_polygon(m, s.object_bottom), -0.5, -0.5, 639.5, 479.5);
    double area = 0, sx = 0, sy = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) {
        const double b = bg.at<uchar>(y, x);
        const double cover = (b - img.at<uchar>(y, x)) / (b - cfg.object_level);
        area += cover, sx += cover * x, sy += cover * y;
      }
    const double true_area = std::abs(signed_area(visible));
    const Vec2 true_c = area_centroid(visible);
    EXPECT_NEAR(area, true_area, 1.0 + 1e-4 * true_area);
    EXPECT_NEAR(sx / area, true_c.x(), 0.01);
    EXPECT_NEAR(sy / area, true_c.y(), 0.01);
  }
}

// The planner's segmentation of a rendered frame recovers the projected footprint.
TEST(SimCamera, PlannerRecoversTheProjectedFootprint) {
  const CameraConfig cfg;
  Planner planner{Config{}};
  double worst_area = 0, worst_centroid = 0, worst_poly_centroid = 0;
  for (int cam = 0; cam < 3; ++cam) {
    const CameraModel m = cam == 0 ? CameraModel::nominal(cfg) : CameraModel::random(cfg, 100 + cam);
    SimCamera camera(m, cfg, 7 + cam);
    for (const std::string& name : object_names()) {
      SCOPED_TRACE(name + (cam == 0 ? " nominal camera" : " random camera " + std::to_string(cam)));
      const CameraScene scene = test::camera_scene(name, kStartTips);
      const Polygon truth = project_polygon(m, scene.object_bottom);
      const double area = std::abs(signed_area(truth));
      const Vec2 centroid = area_centroid(truth);
      const auto frame = camera.render(scene);
      ASSERT_TRUE(frame);
      ASSERT_EQ(frame->type(), CV_8UC1);
      ASSERT_EQ(frame->size(), cv::Size(640, 480));
      const Contour c = planner.analyse(*frame, centroid);
      const double area_err = std::abs(std::abs(signed_area(c.points())) - area) / area;
      const double centroid_err = (c.centroid() - centroid).norm();                    // the planner's centre of mass
      const double poly_centroid_err = (area_centroid(c.points()) - centroid).norm();  // the sub-pixel contour's
      EXPECT_LT(area_err, 0.015);
      EXPECT_LT(centroid_err, 0.5);
      EXPECT_LT(poly_centroid_err, 0.5);
      worst_area = std::max(worst_area, area_err);
      worst_centroid = std::max(worst_centroid, centroid_err);
      worst_poly_centroid = std::max(worst_poly_centroid, poly_centroid_err);
    }
  }
  std::printf("footprint (9 objects x 3 cameras): area error at most %.3f %%, centre of mass %.3f px, ",
              100 * worst_area, worst_centroid);
  std::printf("contour centroid %.3f px\n", worst_poly_centroid);
}

TEST(SimCamera, LedsFoundAtTheirProjectedCentres) {
  const CameraConfig cfg;
  double worst = 0, sum = 0;
  int count = 0;
  for (int cam = 0; cam < 7; ++cam) {
    CameraConfig c = cfg;
    c.mirror = cam == 6;
    const CameraModel m = cam == 0 ? CameraModel::nominal(c) : CameraModel::random(c, 200 + cam);
    const CameraScene scene = test::camera_scene(cam % 2 ? "pentagon" : "cross", kStartTips);
    const std::array<Vec2, 4> truth = projected_leds(m, scene);
    for (const Vec2& t : truth) {  // fully in view
      ASSERT_GT(std::min(t.x(), t.y()), 12.0);
      ASSERT_LT(t.x(), 640 - 12.0);
      ASSERT_LT(t.y(), 480 - 12.0);
    }
    SimCamera camera(m, c, 31 + cam);
    for (int frame = 0; frame < 3; ++frame) {
      SCOPED_TRACE("camera " + std::to_string(cam) + " frame " + std::to_string(frame));
      const std::vector<Vec2> blobs = detect_leds(*camera.render(scene));
      ASSERT_EQ(blobs.size(), 4u);
      for (const Vec2& t : truth) {
        double best = 1e9;
        for (const Vec2& b : blobs) best = std::min(best, (b - t).norm());
        EXPECT_LT(best, 0.3);
        worst = std::max(worst, best);
        sum += best;
        ++count;
      }
    }
  }
  std::printf("LED centres (7 cameras x 3 frames x 4): mean error %.3f px, max %.3f px\n", sum / count, worst);
}

TEST(SimCamera, HiddenLedOnlyForItsFrames) {
  const CameraConfig cfg;
  const CameraModel m = CameraModel::nominal(cfg);
  CameraFaults f;
  f.hide_led_finger = 2;
  f.hide_led_from = 3;
  f.hide_led_frames = 2;
  SimCamera camera(m, cfg, 5, f);
  const CameraScene scene = test::camera_scene("square", kStartTips);
  const std::array<Vec2, 4> truth = projected_leds(m, scene);
  for (int frame = 0; frame < 7; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const std::vector<Vec2> blobs = detect_leds(*camera.render(scene));
    const bool hidden = frame == 3 || frame == 4;
    ASSERT_EQ(blobs.size(), hidden ? 3u : 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      double best = 1e9;
      for (const Vec2& b : blobs) best = std::min(best, (b - truth[i]).norm());
      if (hidden && i == 2)
        EXPECT_GT(best, 50.0);
      else
        EXPECT_LT(best, 0.3);
    }
  }
}

TEST(SimCamera, DroppedFramesAreCountedAndNoiseFollowsTheFrameNumber) {
  const CameraConfig cfg;
  const CameraModel m = CameraModel::random(cfg, 3);
  CameraFaults f;
  f.drop_frames = {1, 3};
  SimCamera dropping(m, cfg, 9, f), clean(m, cfg, 9), other_seed(m, cfg, 10);
  const CameraScene scene = test::camera_scene("star", kStartTips);
  for (int frame = 0; frame < 5; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const auto a = dropping.render(scene);
    const auto b = clean.render(scene);
    const auto c = other_seed.render(scene);
    ASSERT_TRUE(b);
    ASSERT_TRUE(c);
    EXPECT_EQ(dropping.frames(), frame + 1);
    if (frame == 1 || frame == 3) {
      EXPECT_FALSE(a);
      continue;
    }
    ASSERT_TRUE(a);
    EXPECT_EQ(cv::norm(*a, *b, cv::NORM_INF), 0.0) << "same seed and frame number, same frame";
    EXPECT_GT(cv::norm(*a, *c, cv::NORM_INF), 0.0) << "another noise seed, another frame";
  }
  // Successive frames of one camera differ in their noise only.
  SimCamera cam(m, cfg, 9);
  const cv::Mat f0 = *cam.render(scene), f1 = *cam.render(scene);
  EXPECT_GT(cv::norm(f0, f1, cv::NORM_INF), 0.0);
  EXPECT_LT(cv::norm(f0, f1, cv::NORM_L2) / std::sqrt(640.0 * 480.0), 3.0 * std::sqrt(2.0) * 1.1);
}

TEST(SimCamera, ExtraNoiseRaisesTheMeasuredNoise) {
  const CameraConfig cfg;
  const CameraModel m = CameraModel::nominal(cfg);
  CameraFaults f;
  f.extra_noise_sigma = 8.0;
  f.extra_noise_from = 2;
  SimCamera camera(m, cfg, 11, f);
  const CameraScene scene = test::camera_scene("", kStartTips);  // the empty table in the middle
  const cv::Rect patch(280, 200, 80, 80);
  for (int frame = 0; frame < 4; ++frame) {
    const double sd = patch_std(*camera.render(scene), patch);
    std::printf("frame %d: noise std %.2f grey levels\n", frame, sd);
    if (frame < 2)
      EXPECT_NEAR(sd, cfg.noise_sigma, 0.4);
    else
      EXPECT_NEAR(sd, std::hypot(cfg.noise_sigma, 8.0), 0.8);
  }
}

TEST(SimCamera, DepthOrderAndPointsBehindTheCamera) {
  CameraConfig cfg;
  cfg.noise_sigma = 0;
  const CameraModel m = CameraModel::nominal(cfg);
  SimCamera camera(m, cfg);
  // A fingertip above the middle of a square resting on the table is hidden by its footprint.
  CameraScene scene = test::camera_scene("square", kStartTips);
  scene.fingertips[0] = Eigen::Vector3d(0, 0, 12);
  const cv::Mat resting = *camera.render(scene);
  EXPECT_EQ(detect_leds(resting).size(), 3u);
  EXPECT_NEAR(resting.at<uchar>(240, 320), cfg.object_level, 2);
  // Lifted above the fingertip's lowest point, the footprint is behind the fingertip.
  for (Eigen::Vector3d& p : scene.object_bottom) p.z() = 30;
  const cv::Mat lifted = *camera.render(scene);
  EXPECT_EQ(detect_leds(lifted).size(), 4u);
  // A fingertip behind the camera is not drawn; nothing breaks.
  scene.fingertips[1] = Eigen::Vector3d(0, 0, -900);
  EXPECT_EQ(detect_leds(*camera.render(scene)).size(), 3u);
  // Nor is one at a non-finite position.
  scene.fingertips[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(detect_leds(*camera.render(scene)).size(), 2u);
  scene.object_bottom.assign(4, Eigen::Vector3d(1, 2, -1000));
  const cv::Mat no_object = *camera.render(scene);
  EXPECT_EQ(cv::countNonZero(no_object < 100), 0) << "no footprint drawn";
  EXPECT_EQ(camera.frames(), 5);
}

TEST(SimCamera, RenderTime) {
  const CameraConfig cfg;
  SimCamera camera(CameraModel::random(cfg, 8), cfg);
  const CameraScene scene = test::camera_scene("circle", kStartTips);
  std::vector<double> ms;
  for (int i = 0; i < 40; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto frame = camera.render(scene);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ASSERT_TRUE(frame);
  }
  std::printf("SimCamera::render 640x480: median %.2f ms per frame\n", test::median(ms));
}

// ---------------------------------------------------------------------------------------
// The realistic mount, lens and light (realism profiles), and the controller coping with them.
// ---------------------------------------------------------------------------------------

namespace {

CameraConfig profile_camera(const char* profile) {
  CameraConfig c;
  apply_camera_profile(c, profile);
  return c;
}

/// Rodrigues' formula, written out: v turned by `angle` about the unit axis k.
Eigen::Vector3d turned(const Eigen::Vector3d& v, const Eigen::Vector3d& k, double angle) {
  return v * std::cos(angle) + k.cross(v) * std::sin(angle) + k * k.dot(v) * (1 - std::cos(angle));
}

/// The pixel of a world point for a camera described by its mount, built from the
/// documented construction alone (docs/camera.md): the axis leans by tilt toward
/// `toward`, the image turns by yaw about it, a mirror negates the camera's x, and the
/// lens scales the normalised point by 1 + k1 r^2 with k1 putting `distortion` at the corner.
std::optional<Vec2> independent_pixel(const CameraModel& m, const Eigen::Vector3d& p) {
  const CameraModel::Mount& mt = m.mount;
  const Eigen::Vector3d hinge(-std::sin(mt.toward_rad), std::cos(mt.toward_rad), 0);
  const Eigen::Vector3d ez = turned(Eigen::Vector3d::UnitZ(), hinge, mt.tilt_rad);
  const Eigen::Vector3d ex0 = turned(Eigen::Vector3d::UnitX(), hinge, mt.tilt_rad);
  const Eigen::Vector3d ey0 = turned(Eigen::Vector3d::UnitY(), hinge, mt.tilt_rad);
  Eigen::Vector3d ex = std::cos(mt.yaw_rad) * ex0 + std::sin(mt.yaw_rad) * ey0;
  const Eigen::Vector3d ey = -std::sin(mt.yaw_rad) * ex0 + std::cos(mt.yaw_rad) * ey0;
  if (mt.mirrored) ex = -ex;
  const Eigen::Vector3d centre = Eigen::Vector3d(mt.aim_mm.x(), mt.aim_mm.y(), 0) - mt.distance_mm * ez;
  const Eigen::Vector3d v = p - centre;
  if (v.dot(ez) <= 1e-6) return std::nullopt;
  const double x = v.dot(ex) / v.dot(ez), y = v.dot(ey) / v.dot(ez);
  const double corner2 = std::pow(0.5 * m.width / m.fx, 2) + std::pow(0.5 * m.height / m.fy, 2);
  const double s = 1 + mt.distortion / corner2 * (x * x + y * y);
  return Vec2(m.fx * x * s + m.cx, m.fy * y * s + m.cy);
}

}  // namespace

TEST(CameraMount, ProjectionMatchesAnIndependentConstruction) {
  for (const char* profile : {"realistic", "harsh"}) {
    const CameraConfig cfg = profile_camera(profile);
    for (std::uint64_t seed = 1; seed <= 200; ++seed) {
      SCOPED_TRACE(std::string(profile) + " seed " + std::to_string(seed));
      const CameraModel m = CameraModel::random(cfg, seed);
      for (const Eigen::Vector3d& p :
           {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(70, -50, 6), Eigen::Vector3d(-70, -50, 6),
            Eigen::Vector3d(0, 56, 6), Eigen::Vector3d(-35, 20, 40), Eigen::Vector3d(90, 80, 0)}) {
        const auto a = m.project(p), b = independent_pixel(m, p);
        ASSERT_TRUE(a && b);
        EXPECT_NEAR(a->x(), b->x(), 1e-7);
        EXPECT_NEAR(a->y(), b->y(), 1e-7);
      }
      // Aimed: the aim point images at the principal point, whatever the tilt.
      const Vec2 aim = *m.project(Eigen::Vector3d(m.mount.aim_mm.x(), m.mount.aim_mm.y(), 0));
      EXPECT_NEAR(aim.x(), m.cx, 1e-7);
      EXPECT_NEAR(aim.y(), m.cy, 1e-7);
      EXPECT_NEAR(m.R.determinant(), m.mount.mirrored ? -1.0 : 1.0, 1e-12);
    }
  }
}

TEST(CameraMount, RealisticDrawsCoverTheirBounds) {
  const CameraConfig cfg = profile_camera("realistic");
  double tilt_max = 0, yaw_min = 1e9, yaw_max = -1e9, dist_max = 0, f_lo = 1e9, f_hi = 0;
  int mirrored = 0;
  const int n = 400;
  for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(n); ++seed) {
    const CameraModel m = CameraModel::random(cfg, seed);
    tilt_max = std::max(tilt_max, m.mount.tilt_rad / kDeg);
    yaw_min = std::min(yaw_min, m.mount.yaw_rad / kDeg), yaw_max = std::max(yaw_max, m.mount.yaw_rad / kDeg);
    dist_max = std::max(dist_max, std::abs(m.mount.distortion));
    f_lo = std::min(f_lo, m.fx), f_hi = std::max(f_hi, m.fx);
    mirrored += m.mount.mirrored;
    EXPECT_LE(std::abs(m.cx - 319.5), 20.0);
    EXPECT_LE(std::abs(m.cy - 239.5), 20.0);
    // The distortion at the image corner is the drawn fraction of its radius.
    const double cx = 0.5 * m.width / m.fx, cy = 0.5 * m.height / m.fy;
    EXPECT_NEAR(m.k1 * (cx * cx + cy * cy), m.mount.distortion, 1e-12);
  }
  EXPECT_LE(tilt_max, 10.0);
  EXPECT_GT(tilt_max, 9.0);
  EXPECT_LT(yaw_min, -170.0);  // any rotation about the axis
  EXPECT_GT(yaw_max, 170.0);
  EXPECT_GT(mirrored, n * 4 / 10);
  EXPECT_LT(mirrored, n * 6 / 10);
  EXPECT_LE(dist_max, 0.02);
  EXPECT_GT(dist_max, 0.018);
  EXPECT_GE(f_lo, 0.9 * cfg.focal_px - 1e-9);
  EXPECT_LE(f_hi, 1.1 * cfg.focal_px + 1e-9);
  EXPECT_LT(f_lo, 0.92 * cfg.focal_px);
}

TEST(CameraMount, PlaneJacobianWithDistortionMatchesFiniteDifferences) {
  const CameraConfig cfg = profile_camera("harsh");
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const CameraModel m = CameraModel::random(cfg, seed);
    for (const Eigen::Vector3d& w :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(70, -50, 6), Eigen::Vector3d(-60, 40, 30)}) {
      const Eigen::Matrix2d J = *m.plane_jacobian(w);
      const double h = 1e-4;
      for (int k = 0; k < 2; ++k) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[k] = h;
        const Vec2 fd = (*m.project(w + d) - *m.project(w - d)) / (2 * h);
        EXPECT_NEAR(J(0, k), fd.x(), 1e-5);
        EXPECT_NEAR(J(1, k), fd.y(), 1e-5);
      }
    }
  }
}

TEST(CameraMount, RealisticBoundsKeepTheStartLedsInView) {
  const double d = ExecutionConfig{}.calibration_move_mm;
  for (const char* profile : {"realistic", "harsh"}) {
    const CameraConfig cfg = profile_camera(profile);
    double worst = 1e9;
    int cameras_losing_one = 0;
    const int n = 2000;
    for (std::uint64_t seed = 1; seed <= static_cast<std::uint64_t>(n); ++seed) {
      const double cam_worst = start_led_margin(CameraModel::random(cfg, seed), cfg, d);
      worst = std::min(worst, cam_worst);
      cameras_losing_one += cam_worst < 0;
    }
    std::printf("%s: start LEDs at least %.1f px inside the image over %d cameras; %d cameras lose one\n", profile,
                worst, n, cameras_losing_one);
    if (std::string(profile) == "realistic") {
      EXPECT_GT(worst, 2.0);
    } else {
      EXPECT_LT(cameras_losing_one, n / 10);  // the rest are brought into view by the executor
    }
  }
}

TEST(SimCamera, LightVariesAcrossTheImageAndBetweenFrames) {
  CameraConfig cfg = profile_camera("realistic");
  cfg.noise_sigma = 0;
  cfg.blur_sigma_px = 0;
  cfg.vignette = 0;
  const CameraModel m = CameraModel::nominal(cfg);
  CameraScene empty;
  empty.fingertips = {Eigen::Vector3d(0, 0, -1e4), Eigen::Vector3d(0, 0, -1e4), Eigen::Vector3d(0, 0, -1e4),
                      Eigen::Vector3d(0, 0, -1e4)};  // behind the camera: nothing but the table
  double widest = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SimCamera cam(m, cfg, seed);
    std::vector<double> means;
    for (int f = 0; f < 8; ++f) {
      const cv::Mat img = *cam.render(empty);
      means.push_back(cv::mean(img)[0]);
      // The gradient is linear: opposite corners differ by at most 2 x 10 %, the centre is the mean.
      const double a = img.at<uchar>(0, 0), b = img.at<uchar>(479, 639), c = img.at<uchar>(0, 639),
                   e = img.at<uchar>(479, 0);
      widest = std::max({widest, std::abs(a - b) / (a + b) * 2, std::abs(c - e) / (c + e) * 2});
      EXPECT_LE(std::abs(a - b), 0.2 * 180 * 1.03 + 1);
    }
    const auto [lo, hi] = std::minmax_element(means.begin(), means.end());
    EXPECT_GT(*hi - *lo, 0.2);                  // the light flickers ...
    EXPECT_LT(*hi / *lo, 1.03 / 0.97 + 0.002);  // ... within +-3 %
  }
  EXPECT_GT(widest, 0.05);  // some camera sees a clear gradient
}

TEST(SimCamera, LedsFoundUnderBloomLightAndDistortion) {
  for (const char* profile : {"realistic", "harsh"}) {
    const CameraConfig cfg = profile_camera(profile);
    double worst = 0;
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const CameraModel m = CameraModel::random(cfg, 700 + seed);
      SimCamera cam(m, cfg, seed);
      CameraScene s = test::camera_scene("", kStartTips);
      // The links, straight out behind each tip toward its base (hand silhouette on).
      const HandGeometry g = default_hand_geometry();
      s.link_radius_mm = 4.5;
      for (std::size_t f = 0; f < 4; ++f) {
        const Vec2 out = (g.fingers[f].base_mm - g.fingers[f].start_mm).normalized();
        for (std::size_t k = 0; k < 4; ++k) {
          const double back = 30.0 * static_cast<double>(3 - k);
          s.finger_chains[f][k] = kStartTips[f] + Eigen::Vector3d(back * out.x(), back * out.y(), 12.0 * (3 - k));
        }
      }
      const std::array<Vec2, 4> truth = projected_leds(m, s);
      for (int frame = 0; frame < 3; ++frame) {
        const std::vector<Vec2> blobs = detect_leds(*cam.render(s));
        ASSERT_EQ(blobs.size(), 4u) << profile << " camera " << seed;
        for (const Vec2& t : truth) {
          double best = 1e9;
          for (const Vec2& b : blobs) best = std::min(best, (b - t).norm());
          worst = std::max(worst, best);
        }
      }
    }
    std::printf("%s: LED centroids within %.3f px of the projected LEDs (bloom, light, distortion)\n", profile, worst);
    // Under the harsh profile's strong halo, an LED seen obliquely (off its fingertip's
    // centre) blooms past the fingertip's rim onto the bright table on one side, and the
    // saturated blob is lopsided: up to about 0.8 px (docs/camera.md).
    EXPECT_LT(worst, std::string(profile) == "realistic" ? 0.3 : 1.0);
  }
}

TEST(HandMask, ChainEndsAtTheTipAndMatchesThePlantsLinks) {
  const HandGeometry g = default_hand_geometry();
  const HandKinematics kin(g);
  SceneObject obj;
  obj.outline_mm = {Vec2(-10, -10), Vec2(10, -10), Vec2(10, 10), Vec2(-10, 10)};
  Plant plant(g, obj, SimulationConfig{});
  for (int f = 0; f < 4; ++f) {
    const JointVec q = plant.joint_positions(f);
    const std::array<Vec2, 4> chain = finger_chain_mm(g.fingers[static_cast<std::size_t>(f)], q);
    const Eigen::Vector3d tip = kin.finger(f).forward(q);
    EXPECT_NEAR((chain[3] - tip.head<2>()).norm(), 0.0, 1e-9);
    // The plant's link capsules (truth, world = hand frame at the start) lie along the same chain.
    const FingerChain truth = plant.finger_chain_world_mm(f);
    EXPECT_GT(truth.radius_mm, 1.0);
    for (std::size_t k = 0; k < 4; ++k) EXPECT_NEAR((chain[k] - truth.points[k].head<2>()).norm(), 0.0, 1e-3) << k;
  }
}

TEST(HandMask, FingerTouchingTheObjectIsKeptOutOfItsRegion) {
  // A 90 x 40 mm box at the origin; the index's fingertip brought against its right side
  // (0.3 mm off it), its silhouette touching the box's in the image; fingers as dark as
  // the realistic profile draws them (within the flood fill's tolerance of the object).
  // (With a 50 mm box the upright distal link's silhouette met the box's so little in one
  // camera that the unmasked region grew by 1.3 % only: no test of the mask.)
  const HandGeometry g = default_hand_geometry();
  const HandKinematics kin(g);
  SceneObject obj;
  obj.outline_mm = {Vec2(-45, -20), Vec2(45, -20), Vec2(45, 20), Vec2(-45, 20)};
  Plant plant(g, obj, SimulationConfig{});
  JointVec q = plant.joint_positions(1);
  ASSERT_TRUE(kin.finger(1).inverse(Vec2(45 + g.tip_radius_mm + 0.3, -8), q));
  plant.set_joint_targets(1, q);
  for (int i = 0; i < 800; ++i) plant.step();
  ASSERT_LT(plant.contact_normal_force()[1], 1e-6);  // not pressing on it
  const CameraConfig cfg = profile_camera("realistic");
  const VisionConfig vision;
  double worst = 0, worst_truth = 0, merged_least = 1e9;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE("camera " + std::to_string(seed));
    const CameraModel m = CameraModel::random(cfg, 40 + seed);
    SimCamera cam(m, cfg, seed);
    SimulatedHandIO io(plant, cam, 1);
    const cv::Mat frame = *io.capture();
    // The truth: the footprint's area in the image (its outline cut finely, as the lens bends it).
    Polygon truth_px;
    const std::vector<Eigen::Vector3d> bottom = plant.object_bottom_world();
    for (std::size_t i = 0; i < bottom.size(); ++i)
      for (int k = 0; k < 100; ++k)
        truth_px.push_back(*m.project(bottom[i] + (bottom[(i + 1) % bottom.size()] - bottom[i]) * (k / 100.0)));
    const double truth_area = std::abs(signed_area(truth_px));
    // The controller's knowledge: its LEDs (seen), its image Jacobians (here the camera's
    // own at each LED, which the calibration measures), its joints and kinematic model.
    const std::vector<Vec2> blobs = detect_leds(frame);
    ASSERT_EQ(blobs.size(), 4u);
    std::array<std::array<Vec2, 4>, 4> chains{};
    std::array<std::array<double, 4>, 4> radius{};
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      const Eigen::Vector3d led = led_point(plant.fingertip_world_mm(f), g.tip_radius_mm);
      const Vec2 at = *m.project(led);
      Vec2 seen = blobs[0];
      for (const Vec2& b : blobs)
        if ((b - at).norm() < (seen - at).norm()) seen = b;
      const Eigen::Matrix2d J = *m.plane_jacobian(led);
      std::array<double, 4> h{};
      chains[fi] = finger_chain_px(finger_chain_mm(g.fingers[fi], plant.joint_positions(f), &h), seen, J);
      for (std::size_t k = 0; k < 4; ++k)
        radius[fi][k] = (g.tip_radius_mm + 1.5 + 0.12 * std::abs(h[k])) * std::sqrt(std::abs(J.determinant()));
    }
    const Vec2 seed_px = *m.project(Eigen::Vector3d(-5, 0, 0));
    Segmenter seg(vision);
    // The reference: the same scene without the hand.
    CameraScene alone = io.scene();
    for (std::size_t f = 0; f < 4; ++f) {
      alone.fingertips[f] = Eigen::Vector3d(0, 0, -1e4);
      for (auto& p : alone.finger_chains[f]) p = Eigen::Vector3d(0, 0, -1e4);
    }
    const double reference = static_cast<double>(seg.segment(*cam.render(alone), seed_px).area_px);
    const double merged = static_cast<double>(seg.segment(frame, seed_px).area_px);
    // As the executor does: under the fingers, keep what is as dark as the object at the seed.
    const int seed_grey =
        frame.at<uchar>(static_cast<int>(std::lround(seed_px.y())), static_cast<int>(std::lround(seed_px.x())));
    cv::Mat erased = frame.clone();
    erase_fingers(erased, chains, radius, 255, seed_grey + vision.flood_tolerance / 2);
    const double area = static_cast<double>(seg.segment(erased, seed_px).area_px);
    worst = std::max(worst, std::abs(area / reference - 1));
    worst_truth = std::max(worst_truth, std::abs(area / truth_area - 1));
    merged_least = std::min(merged_least, merged / reference - 1);
    // With the fingers masked: the region of the object alone within 3 % (where a dark
    // finger meets the object, the blurred edge between them is darker than the table's,
    // and the fill takes a little more of it), and the footprint's true area within 5 %
    // (the fixed-range flood fill stops a little inside the blurred edge).
    EXPECT_LT(std::abs(area / reference - 1), 0.03) << "area " << area << " px, alone " << reference << " px";
    EXPECT_LT(std::abs(area / truth_area - 1), 0.05) << "area " << area << " px, truth " << truth_area << " px";
    EXPECT_GT(merged / reference - 1, 0.05) << "without the mask the finger should join the region";
  }
  std::printf(
      "finger touching the box, fingers masked: area within %.2f %% of the box's alone, %.2f %% of the "
      "footprint's; without the mask at least %.1f %% too large\n",
      100 * worst, 100 * worst_truth, 100 * merged_least);
}

TEST(HandMask, BadInputThrows) {
  cv::Mat colour(10, 10, CV_8UC3);
  const std::array<std::array<Vec2, 4>, 4> chains{};
  std::array<std::array<double, 4>, 4> r{};
  VG_EXPECT_THROW_MSG(erase_fingers(colour, chains, r), InputError, "grey");
  cv::Mat grey(10, 10, CV_8UC1, cv::Scalar(0));
  VG_EXPECT_THROW_MSG(erase_fingers(grey, chains, r, 300), InputError, "level");
  r[2][1] = -1;
  VG_EXPECT_THROW_MSG(erase_fingers(grey, chains, r), InputError, "radius");
}
