// The planning pipeline: its result is consistent with its parts and reproducible.
#include <gtest/gtest.h>

#include "../test_support.h"
#include "core/errors.h"
#include "grasp/planner.h"
#include "sim/objects.h"
#include "vision/image_io.h"

using namespace vgrasp;

TEST(Planner, PlanImageIsConsistentAndReproducible) {
  const RenderedObject ro = render_object(object_spec("hexagon").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Planner planner;
  const PlanResult r = planner.plan_image(grey, ro.centroid_px);
  EXPECT_TRUE(r.from_image);
  EXPECT_EQ(r.image_width, 640);
  EXPECT_EQ(r.image_height, 480);
  EXPECT_EQ(r.frame, (std::array<double, 4>{0, 0, 640, 480}));
  EXPECT_EQ(r.seed, ro.centroid_px);
  EXPECT_EQ(r.area_px, planner.last_segmentation().area_px);
  EXPECT_EQ(r.contour.centroid(), planner.last_segmentation().centroid);
  EXPECT_NEAR(r.object_grey, 55.0, 10.0);
  EXPECT_NEAR(r.background_grey, 200.0, 25.0);
  ASSERT_TRUE(r.feasible);
  // The reported grasp is the GA's best, evaluated in full.
  EXPECT_EQ(r.grasp.s, r.ga.best_s);
  EXPECT_DOUBLE_EQ(r.grasp.Q, r.ga.best_q);
  EXPECT_EQ(r.grasp.Q, r.grasp.g[0] * r.grasp.g[1] * r.grasp.g[2] * r.grasp.g[3] * r.grasp.g[4]);
  const Hand h = Hand::for_frame(0, 0, 640, 480);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(r.hand.fingers[i].start, h.fingers[i].start);
    EXPECT_EQ(r.hand.fingers[i].tip_radius, h.fingers[i].tip_radius);
  }
  EXPECT_GE(r.timing.vision_ms, 0.0);
  EXPECT_GE(r.timing.plan_ms, 0.0);
  EXPECT_GE(r.timing.total_ms, r.timing.vision_ms + r.timing.plan_ms - 1e-6);
  // Same input, same configuration: the same plan, from this planner or another.
  Planner other;
  for (const PlanResult& again : {planner.plan_image(grey, ro.centroid_px), other.plan_image(grey, ro.centroid_px)}) {
    EXPECT_EQ(again.grasp.s, r.grasp.s);
    EXPECT_EQ(again.grasp.Q, r.grasp.Q);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(again.trajectories[i].points, r.trajectories[i].points);
  }
}

TEST(Planner, AnotherSeedInsideGivesNearlyTheSamePlan) {
  // The seed's grey level sets the flood fill's reference, so the region (and with it the
  // measured object grey and the isoline) may move by a hair, no more.
  const RenderedObject ro = render_object(object_spec("square").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Planner planner;
  const PlanResult a = planner.plan_image(grey, ro.centroid_px);
  const PlanResult b = planner.plan_image(grey, ro.centroid_px + Vec2(30, -20));
  ASSERT_EQ(a.contour.size(), b.contour.size());
  for (std::size_t k = 0; k < a.contour.size(); ++k)
    ASSERT_LT((a.contour.points()[k] - b.contour.points()[k]).norm(), 0.05) << k;
  EXPECT_LT((a.contour.centroid() - b.contour.centroid()).norm(), 0.1);
  EXPECT_NEAR(a.grasp.Q, b.grasp.Q, 0.02 * a.grasp.Q);
}

TEST(Planner, ConfiguredSeedSelectsTheGARun) {
  const RenderedObject ro = render_object(object_spec("star").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Config c1, c2;
  c2.ga.random_seed = 99;
  const PlanResult a = Planner(c1).plan_image(grey, ro.centroid_px);
  const PlanResult b = Planner(c2).plan_image(grey, ro.centroid_px);
  EXPECT_NE(a.ga.history_mean, b.ga.history_mean);
}

TEST(Planner, FrameForOutline) {
  // Box 100 wide, 60 high: 3/4 of the width (75) exceeds the height, so the frame is
  // 75 / 0.42 high and 4/3 of that wide, centred on the box.
  const Polygon box{{10, 20}, {10, 80}, {110, 80}, {110, 20}};
  const auto f = frame_for_outline(box);
  const double h = 75.0 / 0.42, w = h * 4.0 / 3.0;
  EXPECT_NEAR(f[2], w, 1e-9);
  EXPECT_NEAR(f[3], h, 1e-9);
  EXPECT_NEAR(f[0] + 0.5 * f[2], 60.0, 1e-9);
  EXPECT_NEAR(f[1] + 0.5 * f[3], 50.0, 1e-9);
  // A tall box: the height rules.
  const auto g = frame_for_outline({{0, 0}, {0, 84}, {20, 84}, {20, 0}});
  EXPECT_NEAR(g[3], 200.0, 1e-9);
  EXPECT_NEAR(g[2], 800.0 / 3.0, 1e-9);
}

TEST(Planner, PlanContourUsesTheAreaCentroid) {
  Polygon outline = object_spec("pie_slice").outline_mm;
  for (Vec2& p : outline) p = Vec2(400, 300) + 4.0 * p;
  Planner planner;
  const PlanResult r = planner.plan_contour(outline);
  EXPECT_FALSE(r.from_image);
  EXPECT_LT((r.contour.centroid() - Vec2(400, 300)).norm(), 1e-9);
  EXPECT_NEAR(static_cast<double>(r.area_px), std::abs(signed_area(outline)), 1.0);
  EXPECT_EQ(r.frame, frame_for_outline(outline));
  EXPECT_TRUE(r.feasible);
}

TEST(Planner, BadInputs) {
  Planner planner;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(planner.plan_contour({{0, 0}, {1, 1}}), InputError);
  EXPECT_THROW(planner.plan_contour({{0, 0}, {10, 0}, {nan, 10}}), InputError);
  EXPECT_THROW(planner.plan_contour({{0, 0}, {5, 5}, {10, 10}}), InputError);
  const RenderedObject ro = render_object(object_spec("square").outline_mm);
  EXPECT_THROW(planner.plan_image(to_grey(ro.image), Vec2(5, 5)), InputError);
  EXPECT_THROW(planner.plan_image(cv::Mat(), Vec2(5, 5)), InputError);
  Config bad;
  bad.ga.population = 0;
  EXPECT_THROW(Planner{bad}, ConfigError);
}
