// Small planar geometry helpers shared by vision, hand and grasp.
// All functions work in whatever frame their points are given in; callers say which.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vgrasp {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;  ///< closed: the last vertex joins the first

/// Signed shoelace area. In the image frame (y down) a polygon that runs
/// counter-clockwise as displayed has a NEGATIVE signed area.
double signed_area(const Polygon& poly);

/// Area centroid of a simple polygon. Throws InputError if the area is zero.
Vec2 area_centroid(const Polygon& poly);

/// Even-odd point-in-polygon test.
bool point_in_polygon(const Polygon& poly, const Vec2& p);

/// Euclidean distance from p to the closed polyline through poly's vertices.
double distance_to_polyline(const Polygon& poly, const Vec2& p);

/// Perimeter of the closed polyline.
double perimeter(const Polygon& poly);

/// Wraps a value into [0, 1).
inline double wrap01(double s) {
  s -= static_cast<double>(static_cast<long long>(s));
  if (s < 0.0) s += 1.0;
  if (s >= 1.0) s -= 1.0;  // guards s == 1.0 after rounding of tiny negatives
  return s;
}

/// Shortest signed difference a - b on the unit circle, in [-0.5, 0.5).
inline double periodic_diff(double a, double b) {
  double d = a - b;
  d -= static_cast<double>(static_cast<long long>(d));
  if (d >= 0.5) d -= 1.0;
  if (d < -0.5) d += 1.0;
  return d;
}

}  // namespace vgrasp
