#include <gtest/gtest.h>
#include "grasp/planner.h"
#include "sim/objects.h"
#include "vision/image_io.h"
#include <cstdio>
using namespace vgrasp;
TEST(Smoke, PlansAllObjects) {
  for (const auto& name : object_names()) {
    RenderedObject ro = render_object(object_spec(name).outline_mm);
    Planner planner;
    cv::Mat grey = to_grey(ro.image);
    PlanResult r = planner.plan_image(grey, ro.centroid_px);
    std::printf("%-10s Q=%.4f g=%.3f %.3f %.3f %.3f %.0f  n=%zu c_err=%.3f vis=%.2fms plan=%.2fms traj=%.2fms\n", name.c_str(), r.grasp.Q,
                r.grasp.g[0], r.grasp.g[1], r.grasp.g[2], r.grasp.g[3], r.grasp.g[4], r.contour.size(),
                (r.contour.centroid() - ro.centroid_px).norm(), r.timing.vision_ms, r.timing.plan_ms, r.timing.trajectory_ms);
  }
}
