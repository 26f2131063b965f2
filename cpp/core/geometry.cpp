#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

double signed_area(const Polygon& poly) {
  const std::size_t n = poly.size();
  double twice = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

Vec2 area_centroid(const Polygon& poly) {
  const std::size_t n = poly.size();
  if (n < 3) throw InputError("polygon centroid: expected at least 3 points, got " + std::to_string(n));
  // Shift to the first vertex to keep the sums well conditioned.
  const Vec2 o = poly[0];
  double a2 = 0.0, cx = 0.0, cy = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = poly[i] - o;
    const Vec2 q = poly[(i + 1) % n] - o;
    const double cr = p.x() * q.y() - q.x() * p.y();
    a2 += cr;
    cx += (p.x() + q.x()) * cr;
    cy += (p.y() + q.y()) * cr;
  }
  if (std::abs(a2) < 1e-12) throw InputError("polygon centroid: the outline encloses no area");
  return o + Vec2(cx / (3.0 * a2), cy / (3.0 * a2));
}

bool point_in_polygon(const Polygon& poly, const Vec2& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

double distance_to_polyline(const Polygon& poly, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    best = std::min(best, (a + t * ab - p).squaredNorm());
  }
  return std::sqrt(best);
}

double perimeter(const Polygon& poly) {
  double len = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) len += (poly[(i + 1) % n] - poly[i]).norm();
  return len;
}

}  // namespace vgrasp
