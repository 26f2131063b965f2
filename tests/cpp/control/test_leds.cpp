// Fingertip LEDs in the camera image: detection, tracking, and the automatic seed point.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "../test_support.h"
#include "control/leds.h"
#include "core/errors.h"
#include "grasp/planner.h"
#include "sim/camera.h"
#include "sim/objects.h"

using namespace vgrasp;

namespace {

const std::array<Eigen::Vector3d, 4> kStartTips = test::start_tips();

Vec2 led_px(const CameraModel& m, const Eigen::Vector3d& tip) { return *m.project(led_point(tip, 6.0)); }

}  // namespace

TEST(DetectLeds, AreaFilterAndWeightedCentroid) {
  cv::Mat img(100, 120, CV_8UC1, cv::Scalar(100));
  img.at<uchar>(10, 10) = 255;               // 1 px: too small
  img(cv::Rect(60, 50, 50, 45)).setTo(250);  // 2250 px: too large
  img(cv::Rect(20, 30, 3, 2)).setTo(240);    // 6 px, uniform: the box centre
  img(cv::Rect(40, 60, 2, 2)).setTo(236);    // 4 px with one brighter pixel
  img.at<uchar>(60, 40) = 255;
  const std::vector<Vec2> b = detect_leds(img);
  ASSERT_EQ(b.size(), 2u);
  // Ordered by y, then x.
  EXPECT_NEAR(b[0].x(), 21.0, 1e-12);
  EXPECT_NEAR(b[0].y(), 30.5, 1e-12);
  // Weights 21, 2, 2, 2: pulled toward (40, 60).
  EXPECT_NEAR(b[1].x(), (21 * 40 + 2 * 41 + 2 * 40 + 2 * 41) / 27.0, 1e-12);
  EXPECT_NEAR(b[1].y(), (21 * 60 + 2 * 60 + 2 * 61 + 2 * 61) / 27.0, 1e-12);
  LedParams p;
  p.max_area_px = 3000;
  EXPECT_EQ(detect_leds(img, p).size(), 3u);
  p.threshold = 256;
  EXPECT_THROW(detect_leds(img, p), InputError);
  EXPECT_THROW(detect_leds(cv::Mat(), LedParams{}), InputError);
  EXPECT_THROW(detect_leds(cv::Mat(10, 10, CV_8UC3, cv::Scalar::all(0)), LedParams{}), InputError);
  EXPECT_TRUE(detect_leds(cv::Mat(50, 50, CV_8UC1, cv::Scalar(0))).empty());
}

TEST(LedTracker, GlobalAssignmentNeverSharesABlob) {
  LedTracker tr({Vec2(100, 100), Vec2(110, 100), Vec2(300, 300), Vec2(400, 100)}, 25.0);
  // One blob between fingers 0 and 1, nearer finger 1's prediction; finger 0 also has a
  // blob farther off, which it gets because its nearest is taken.
  const std::vector<Vec2> blobs = {Vec2(108, 100), Vec2(85, 100), Vec2(300, 330), Vec2(401, 101)};
  const auto out = tr.update(blobs, {Vec2(100, 100), Vec2(110, 100), Vec2(300, 300), Vec2(400, 100)});
  ASSERT_TRUE(out[0] && out[1] && out[3]);
  EXPECT_EQ(*out[1], Vec2(108, 100));
  EXPECT_EQ(*out[0], Vec2(85, 100));
  EXPECT_EQ(*out[3], Vec2(401, 101));
  EXPECT_FALSE(out[2]) << "30 px off is outside the 25 px gate";
  EXPECT_EQ(tr.lost_frames()[2], 1);
  EXPECT_EQ(tr.last()[2], Vec2(300, 300));
  EXPECT_EQ(tr.last()[0], Vec2(85, 100));
  // Two predictions, one blob: the nearer wins, the other is lost.
  const auto out2 = tr.update({Vec2(95, 100)}, {Vec2(92, 100), Vec2(100, 100), Vec2(300, 300), Vec2(400, 100)});
  ASSERT_TRUE(out2[0]);
  EXPECT_FALSE(out2[1] || out2[2] || out2[3]);
  EXPECT_EQ(tr.lost_frames(), (std::array<int, 4>{0, 1, 2, 1}));
  EXPECT_THROW(LedTracker(tr.last(), 0.0), InputError);
}

// Four LEDs moving up to 10 px per frame on crossing-free paths, through the renderer and
// the detector; the prediction is the last position (no commanded motion).
TEST(LedTracker, KeepsIdentitiesThroughMotion) {
  const CameraConfig cfg;
  const CameraModel m = CameraModel::random(cfg, 77);
  SimCamera camera(m, cfg, 3);
  const CameraScene start = test::camera_scene("hexagon", kStartTips);
  std::array<Vec2, 4> initial;
  for (std::size_t i = 0; i < 4; ++i) initial[i] = led_px(m, start.fingertips[i]);
  LedTracker tracker(initial);
  const std::array<Eigen::Vector3d, 4> inward = {Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(-0.6, 0.8, 0),
                                                 Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0.6, 0.8, 0)};
  double fastest = 0;
  for (int frame = 1; frame <= 24; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    // In towards the object and out again, each finger at its own speed (<= 2.9 mm/frame).
    CameraScene s = start;
    const double phase = std::sin(test::kPi * frame / 24.0);
    for (std::size_t i = 0; i < 4; ++i) s.fingertips[i] += (10.0 + 4.0 * i) * phase * inward[i];
    std::array<Vec2, 4> truth;
    for (std::size_t i = 0; i < 4; ++i) {
      truth[i] = led_px(m, s.fingertips[i]);
      fastest = std::max(fastest, (truth[i] - tracker.last()[i]).norm());
    }
    const auto out = tracker.update(detect_leds(*camera.render(s)), tracker.last());
    for (std::size_t i = 0; i < 4; ++i) {
      ASSERT_TRUE(out[i]) << "finger " << i;
      EXPECT_LT((*out[i] - truth[i]).norm(), 0.3) << "finger " << i;
      EXPECT_EQ(tracker.lost_frames()[i], 0);
    }
  }
  std::printf("fastest LED motion %.1f px/frame\n", fastest);
  EXPECT_GT(fastest, 8.0);
  EXPECT_LE(fastest, 10.0);
}

TEST(LedTracker, ReportsALostFinger) {
  const CameraConfig cfg;
  const CameraModel m = CameraModel::nominal(cfg);
  CameraFaults f;
  f.hide_led_finger = 1;
  f.hide_led_from = 4;
  f.hide_led_frames = 3;
  SimCamera camera(m, cfg, 4, f);
  const CameraScene s = test::camera_scene("triangle", kStartTips);
  std::array<Vec2, 4> truth;
  for (std::size_t i = 0; i < 4; ++i) truth[i] = led_px(m, s.fingertips[i]);
  LedTracker tracker(truth);
  for (int frame = 0; frame < 9; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const auto out = tracker.update(detect_leds(*camera.render(s)), tracker.last());
    const bool hidden = frame >= 4 && frame < 7;
    EXPECT_EQ(out[1].has_value(), !hidden);
    EXPECT_EQ(tracker.lost_frames()[1], hidden ? frame - 3 : 0);
    EXPECT_LT((tracker.last()[1] - truth[1]).norm(), 0.3) << "last() keeps the last observation";
    for (std::size_t i : {0u, 2u, 3u}) {
      EXPECT_TRUE(out[i]);
      EXPECT_EQ(tracker.lost_frames()[i], 0);
    }
  }
}

TEST(FindObjectSeed, InsideTheFootprint) {
  const CameraConfig cfg;
  Planner planner{Config{}};
  double closest = 1e9;
  for (int cam = 0; cam < 4; ++cam) {
    CameraConfig c = cfg;
    c.mirror = cam == 3;
    const CameraModel m = cam == 0 ? CameraModel::nominal(c) : CameraModel::random(c, 300 + cam);
    SimCamera camera(m, c, 50 + cam);
    for (const std::string& name : object_names()) {
      SCOPED_TRACE(name + " camera " + std::to_string(cam));
      const CameraScene s = test::camera_scene(name, kStartTips);
      Polygon truth;
      for (const Eigen::Vector3d& p : s.object_bottom) truth.push_back(*m.project(p));
      const cv::Mat frame = *camera.render(s);
      const auto seed = find_object_seed(frame);
      ASSERT_TRUE(seed);
      EXPECT_TRUE(point_in_polygon(truth, *seed));
      const double depth = distance_to_polyline(truth, *seed);
      EXPECT_GT(depth, 10.0) << "the seed should lie well inside";
      closest = std::min(closest, depth);
      // The planner segments from it.
      EXPECT_NO_THROW(planner.analyse(frame, *seed));
    }
  }
  std::printf("automatic seed: at least %.1f px inside the footprint\n", closest);
}

TEST(FindObjectSeed, NoneOnABlankFrame) {
  const CameraConfig cfg;
  CameraScene blank;
  for (Eigen::Vector3d& p : blank.fingertips) p = Eigen::Vector3d(0, 0, -2000);  // behind the camera: not drawn
  for (int cam = 0; cam < 3; ++cam) {
    CameraFaults f;
    f.extra_noise_sigma = cam == 2 ? 10.0 : 0.0;
    SimCamera camera(cam == 0 ? CameraModel::nominal(cfg) : CameraModel::random(cfg, 9 + cam), cfg, 2, f);
    EXPECT_FALSE(find_object_seed(*camera.render(blank))) << "camera " << cam;
  }
  EXPECT_FALSE(find_object_seed(cv::Mat(240, 320, CV_8UC1, cv::Scalar(200))));
  // An object cut by the image's border is not offered either.
  cv::Mat cut(240, 320, CV_8UC1, cv::Scalar(200));
  cv::circle(cut, cv::Point(5, 120), 60, cv::Scalar(50), cv::FILLED);
  EXPECT_FALSE(find_object_seed(cut));
  // Too small.
  cv::Mat small(240, 320, CV_8UC1, cv::Scalar(200));
  cv::circle(small, cv::Point(160, 120), 8, cv::Scalar(50), cv::FILLED);
  EXPECT_FALSE(find_object_seed(small));
  EXPECT_TRUE(find_object_seed(small, 100));
  EXPECT_THROW(find_object_seed(cv::Mat()), InputError);
}
