// §5.2 approach trajectories of the planned grasps on the nine objects: start, end,
// straight final approach toward the centre of mass, clearance from the object.
#include <gtest/gtest.h>

#include <cstdio>

#include "../test_support.h"
#include "grasp/planner.h"
#include "grasp/trajectory.h"
#include "sim/objects.h"
#include "vision/image_io.h"

using namespace vgrasp;

namespace {

void check_trajectories(const PlanResult& r, const TrajectoryConfig& cfg, const std::string& name) {
  const Polygon& poly = r.contour.points();
  const Vec2 c = r.contour.centroid();
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(name + " " + r.hand.fingers[i].name);
    const Trajectory& t = r.trajectories[i];
    const Finger& f = r.hand.fingers[i];
    const double tip = f.tip_radius;
    ASSERT_EQ(static_cast<int>(t.points.size()), cfg.points);
    ASSERT_GT(t.precontact_index, 0);
    ASSERT_LT(t.precontact_index, static_cast<int>(t.points.size()) - 1);
    // Starts at the finger's start.
    EXPECT_LT((t.points.front() - f.start).norm(), 1e-9);
    // Ends at the fingertip centre at contact: p + r n (outward normal).
    const Vec2 p = r.grasp.contacts[i];
    const Vec2 n_out = -r.grasp.inward_normals[i];
    const Vec2 end = p + tip * n_out;
    EXPECT_LT((t.points.back() - end).norm(), 1e-6);
    // The final approach is straight, along the direction from the contact toward c.
    const Vec2 toward_c = (c - p).normalized();
    const Vec2 side(-toward_c.y(), toward_c.x());
    for (std::size_t k = static_cast<std::size_t>(t.precontact_index); k < t.points.size(); ++k) {
      EXPECT_LT(std::abs((t.points[k] - end).dot(side)), 0.5) << "approach point " << k << " off the line";
      if (k + 1 < t.points.size()) {
        EXPECT_GT((t.points[k + 1] - t.points[k]).dot(toward_c), 0.0)
            << "approach point " << k << " not moving toward c";
      }
    }
    const double approach_len = (t.points[static_cast<std::size_t>(t.precontact_index)] - end).norm();
    EXPECT_GT(approach_len, 1.0);
    EXPECT_LE(approach_len, cfg.approach_distance_px + 1e-9);
    // Never inside the object, never closer than the fingertip radius (0.5 px slack).
    double closest = 1e300;
    for (std::size_t k = 0; k < t.points.size(); ++k) {
      const Vec2& q = t.points[k];
      EXPECT_FALSE(point_in_polygon(poly, q)) << "point " << k << " inside the object";
      const double d = distance_to_polyline(poly, q);
      closest = std::min(closest, d);
      EXPECT_GE(d, tip - 0.5) << "point " << k << " of " << t.points.size() << " at " << q.transpose() << " is " << d
                              << " px from the contour, tip radius " << tip;
    }
    EXPECT_TRUE(t.clear);
    // No jumps: consecutive points are close compared with the path's length.
    double len = 0, max_step = 0;
    for (std::size_t k = 1; k < t.points.size(); ++k) {
      const double step = (t.points[k] - t.points[k - 1]).norm();
      len += step;
      max_step = std::max(max_step, step);
    }
    EXPECT_LT(max_step, 0.25 * len + 1e-9);
  }
}

}  // namespace

TEST(Trajectories, NineObjectsPlannedFromImages) {
  Planner planner;
  for (const std::string& name : object_names()) {
    SCOPED_TRACE(name);
    const RenderedObject ro = render_object(object_spec(name).outline_mm);
    const PlanResult r = planner.plan_image(to_grey(ro.image), ro.centroid_px);
    ASSERT_TRUE(r.feasible) << name;
    check_trajectories(r, planner.config().trajectory, name);
  }
}

TEST(Trajectories, CustomApproachAndPointCount) {
  Config cfg;
  cfg.trajectory.points = 40;
  cfg.trajectory.approach_distance_px = 15;
  cfg.trajectory.clearance_px = 6;
  Planner planner(cfg);
  for (const char* name : {"square", "cross"}) {
    const RenderedObject ro = render_object(object_spec(name).outline_mm);
    const PlanResult r = planner.plan_image(to_grey(ro.image), ro.centroid_px);
    ASSERT_TRUE(r.feasible);
    check_trajectories(r, cfg.trajectory, name);
  }
}

TEST(Trajectories, PlanContourToo) {
  // An outline without an image (px): the hand is laid out in frame_for_outline's frame.
  Planner planner;
  Polygon outline = object_spec("pentagon").outline_mm;
  for (Vec2& p : outline) p = Vec2(320, 240) + 4.0 * p;
  const PlanResult r = planner.plan_contour(outline);
  ASSERT_TRUE(r.feasible);
  EXPECT_FALSE(r.from_image);
  check_trajectories(r, planner.config().trajectory, "pentagon outline");
}
