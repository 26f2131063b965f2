// The hand as the planner sees it: four fingers (0 thumb, 1 index, 2 middle, 3 ring),
// each with a start position, a range (centre d_i and boundary polygon) and a fingertip
// radius, plus the force limit. Frame: image pixels (until the hand's kinematics provide
// the ranges, the configuration or the default layout gives them in the image).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"

namespace vgrasp {

/// A finger's range: centre d and boundary polygon. extent(dir) is r(theta), the distance
/// from d to the first crossing of the boundary in that direction, read from a radial
/// table precomputed at construction (1024 directions, interpolated).
class FingerRange {
 public:
  FingerRange() = default;
  /// Throws InputError if the polygon is degenerate or the centre lies outside it.
  FingerRange(const Vec2& centre, Polygon polygon);

  const Vec2& centre() const { return centre_; }
  const Polygon& polygon() const { return polygon_; }
  /// r(theta) for the direction of the (non-zero) vector (dx, dy).
  double extent(double dx, double dy) const;
  /// rho = |p - d| / r(theta of p - d); 0 at the centre, 1 on the boundary.
  double ratio(const Vec2& p) const {
    const double dx = p.x() - centre_.x(), dy = p.y() - centre_.y();
    if (dx == 0.0 && dy == 0.0) return 0.0;
    return std::sqrt(dx * dx + dy * dy) / extent(dx, dy);
  }
  bool contains(const Vec2& p) const { return ratio(p) < 1.0; }

 private:
  static constexpr int kTable = 1024;
  Vec2 centre_ = Vec2::Zero();
  Polygon polygon_;
  std::vector<double> table_;  // kTable + 1 entries over the pseudo-angle [0, 4]
};

struct Finger {
  std::string name;
  Vec2 start = Vec2::Zero();  ///< fingertip centre before the grasp
  FingerRange range;
  double tip_radius = 1.0;  ///< px
};

struct Hand {
  std::array<Finger, 4> fingers;
  double force_limit = 1.0;  ///< largest finger force as a ratio to the thumb's

  /// The default hand for an image frame (x0, y0, width, height), with the
  /// configuration's overrides applied (docs/configuration.md, [hand], describes the layout).
  /// Throws ConfigError naming the key when an override is inconsistent.
  static Hand for_frame(double x0, double y0, double width, double height, const HandConfig& cfg = {});
};

}  // namespace vgrasp
