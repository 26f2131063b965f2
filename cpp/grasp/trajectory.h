// §5.2 approach trajectories: for each finger a smooth path from its start to the
// fingertip centre at contact (p_i + tip_radius n_i), whose last stretch is a straight
// approach of approach_distance_px along the force direction (toward the centre of
// mass), and which keeps the fingertip clear of the object on the way. Frame: image px.
//
// The path to the pre-contact point is a cubic Hermite curve that leaves the start
// toward the pre-contact point and arrives tangent to the approach direction; if that
// curve comes too close to the object, a shortest path on a clearance grid (A* over a
// distance transform of the object), shortened and smoothed, is taken instead.
#pragma once

#include <array>
#include <vector>

#include "core/config.h"
#include "grasp/quality.h"

namespace vgrasp {

struct Trajectory {
  std::vector<Vec2> points;  ///< start first; the last point is the fingertip centre at contact
  int precontact_index = 0;  ///< index of the pre-contact (preshape) point
  bool clear = true;  ///< the fingertip keeps clear of the object on the way and overlaps it by at most the contact
                      ///< tolerance on the approach
  double min_clearance_px = 0;  ///< smallest gap between fingertip surface and object before the approach
  bool in_range = true;         ///< the route to the pre-contact point stays inside the finger's range
};

/// Plans the four approach trajectories of a grasp.
/// `contact_tolerance_px`: the overlap with the object the approach may have (the
/// quality's fingertip-fit tolerance; a contact that fits touches within it).
std::array<Trajectory, 4> plan_trajectories(const Contour& contour, const Hand& hand, const GraspEvaluation& grasp,
                                            const TrajectoryConfig& cfg, double contact_tolerance_px = 0.5);

}  // namespace vgrasp
