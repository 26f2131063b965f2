#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

Box bounding_box(const std::vector<Vec2>& points) {
  if (points.empty()) throw InputError("bounding box: no points");
  Box b{points[0].x(), points[0].y(), points[0].x(), points[0].y()};
  for (const Vec2& p : points) {
    b.x0 = std::min(b.x0, p.x());
    b.y0 = std::min(b.y0, p.y());
    b.x1 = std::max(b.x1, p.x());
    b.y1 = std::max(b.y1, p.y());
  }
  return b;
}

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

namespace {
double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && on_segment(c, d, a)) || (d2 == 0 && on_segment(c, d, b)) || (d3 == 0 && on_segment(a, b, c)) ||
         (d4 == 0 && on_segment(a, b, d));
}
}  // namespace

std::pair<long, long> find_self_intersection(const Polygon& poly) {
  const long n = static_cast<long>(poly.size());
  if (n < 4) return {-1, -1};
  for (long i = 0; i < n; ++i) {
    const Vec2& a = poly[static_cast<std::size_t>(i)];
    const Vec2& b = poly[static_cast<std::size_t>((i + 1) % n)];
    const double ax0 = std::min(a.x(), b.x()), ax1 = std::max(a.x(), b.x());
    const double ay0 = std::min(a.y(), b.y()), ay1 = std::max(a.y(), b.y());
    for (long j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      const Vec2& c = poly[static_cast<std::size_t>(j)];
      const Vec2& d = poly[static_cast<std::size_t>((j + 1) % n)];
      if (std::max(c.x(), d.x()) < ax0 || std::min(c.x(), d.x()) > ax1 || std::max(c.y(), d.y()) < ay0 ||
          std::min(c.y(), d.y()) > ay1)
        continue;
      if (segments_meet(a, b, c, d)) return {i, j};
    }
  }
  return {-1, -1};
}

double perimeter(const Polygon& poly) {
  double len = 0.0;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) len += (poly[(i + 1) % n] - poly[i]).norm();
  return len;
}

}  // namespace vgrasp
