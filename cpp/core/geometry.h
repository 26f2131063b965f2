// Small planar geometry helpers shared by vision, hand and grasp.
// All functions work in whatever frame their points are given in; callers say which.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <utility>
#include <vector>

namespace vgrasp {

using Vec2 = Eigen::Vector2d;
using Polygon = std::vector<Vec2>;  ///< closed: the last vertex joins the first

/// Axis-aligned bounding box of a point set.
struct Box {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

/// Bounding box of the points; throws InputError for an empty set.
Box bounding_box(const std::vector<Vec2>& points);

/// Signed shoelace area. In the image frame (y down) a polygon that runs
/// counter-clockwise as displayed has a NEGATIVE signed area.
double signed_area(const Polygon& poly);

/// Area centroid of a simple polygon. Throws InputError if the area is zero.
Vec2 area_centroid(const Polygon& poly);

/// Even-odd point-in-polygon test.
bool point_in_polygon(const Polygon& poly, const Vec2& p);

/// Euclidean distance from p to the closed polyline through poly's vertices.
double distance_to_polyline(const Polygon& poly, const Vec2& p);

/// Index pair (i, j) of two non-adjacent edges of the closed polygon that cross or touch,
/// or (-1, -1) when the polygon is simple. O(n^2) with a bounding-box test per pair.
std::pair<long, long> find_self_intersection(const Polygon& poly);

/// Perimeter of the closed polyline.
double perimeter(const Polygon& poly);

/// Wraps a value into [0, 1). Non-finite values give 0.
inline double wrap01(double s) {
  if (!std::isfinite(s)) return 0.0;
  s -= std::floor(s);
  return s < 1.0 ? s : 0.0;  // s == 1.0 after rounding of tiny negatives
}

/// Shortest signed difference a - b on the unit circle, in [-0.5, 0.5). Non-finite: 0.
inline double periodic_diff(double a, double b) {
  const double d = wrap01(a - b);
  return d >= 0.5 ? d - 1.0 : d;
}

}  // namespace vgrasp
