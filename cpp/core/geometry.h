// Planar geometry shared by vision, hand, grasp, control and sim: areas, centroids,
// containment and distances, self-intersection, the convex hull and the convex
// decomposition (the simulated object's collision pieces). All functions work in
// whatever frame their points are given in; callers say which.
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

/// Twice the signed area of the triangle o, a, b: positive when o -> a -> b turns the way a
/// polygon of positive signed_area runs (counter-clockwise with y up), zero when collinear.
inline double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

/// Bounding box of the points; throws InputError for an empty set.
Box bounding_box(const std::vector<Vec2>& points);

/// Signed shoelace area. In the image frame (y down) a polygon that runs
/// counter-clockwise as displayed has a NEGATIVE signed area.
double signed_area(const Polygon& poly);

/// Area centroid of a simple polygon. Throws InputError if the area is zero.
Vec2 area_centroid(const Polygon& poly);

/// Even-odd point-in-polygon test.
bool point_in_polygon(const Polygon& poly, const Vec2& p);

/// Squared distance from p to the segment ab (a degenerate segment is the point a).
inline double segment_distance2(const Vec2& a, const Vec2& b, const Vec2& p) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (a + t * ab - p).squaredNorm();
}

/// Euclidean distance from p to the closed polyline through poly's vertices.
double distance_to_polyline(const Polygon& poly, const Vec2& p);

/// Index pair (i, j) of two non-adjacent edges of the closed polygon that cross or touch,
/// or (-1, -1) when the polygon is simple. O(n^2) with a bounding-box test per pair.
std::pair<long, long> find_self_intersection(const Polygon& poly);

/// Perimeter of the closed polyline.
double perimeter(const Polygon& poly);

/// Length of the open polyline through the points.
double polyline_length(const std::vector<Vec2>& p);

/// The point at arc length s along the open polyline (its first point for s <= 0, its
/// last beyond its length). The polyline must not be empty.
Vec2 point_at_length(const std::vector<Vec2>& p, double s);

/// The least distance between two points that leave the starts of their open polylines
/// together and move along them at one speed, each stopping at its end, sampled every
/// `step` (> 0) of arc length and at both ends (at most 1e6 samples: a finer step is
/// widened). Infinity when either polyline is empty; InputError for a bad step or
/// non-finite points.
double closest_approach(const std::vector<Vec2>& p, const std::vector<Vec2>& q, double step);

/// Convex hull by the monotone chain, with positive signed_area, starting at the lowest
/// x (then y); collinear and repeated points are left out. Fewer than 3 points come back
/// sorted by x, then y.
Polygon convex_hull(Polygon points);

/// The outline made ready for decomposition and integration: finite, consecutive duplicates
/// and straight (collinear) vertices dropped, positive signed_area, simple. Throws
/// InputError, its message starting with `what` ("what: the outline intersects itself ...").
Polygon clean_outline(const Polygon& outline, const char* what);

/// Convex decomposition of a simple polygon (ear-clipping triangulation merged into convex
/// pieces, Hertel-Mehlhorn). Each piece counter-clockwise in the x-right, y-up sense of
/// signed_area (positive area). Throws InputError for a self-intersecting or degenerate outline.
std::vector<Polygon> convex_decomposition(const Polygon& outline);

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
