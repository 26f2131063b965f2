#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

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
    const Vec2& b = poly[i + 1 < n ? i + 1 : 0];  // (i + 1) % n without a division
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
  for (std::size_t i = 0; i < n; ++i) best = std::min(best, segment_distance2(poly[i], poly[(i + 1) % n], p));
  return std::sqrt(best);
}

namespace {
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
  for (std::size_t i = 0; i < n; ++i) len += (poly[i + 1 < n ? i + 1 : 0] - poly[i]).norm();
  return len;
}

Polygon convex_hull(Polygon pts) {
  std::sort(pts.begin(), pts.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (pts.size() < 3) return pts;
  Polygon h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  return h;
}

Polygon clean_outline(const Polygon& outline, const char* what) {
  const std::string pre = std::string(what) + ": ";
  for (const Vec2& v : outline)
    if (!v.allFinite()) throw InputError(pre + "the outline has a non-finite coordinate");
  if (outline.empty()) throw InputError(pre + "the outline needs at least 3 distinct points, got 0");
  const Box bb = bounding_box(outline);
  const double scale = std::max({bb.width(), bb.height(), 1e-300});
  const double tol = 1e-9 * scale;
  Polygon p;
  for (const Vec2& v : outline)
    if (p.empty() || (v - p.back()).norm() > tol) p.push_back(v);
  while (p.size() > 1 && (p.front() - p.back()).norm() <= tol) p.pop_back();
  std::vector<Vec2> distinct = p;
  std::sort(distinct.begin(), distinct.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 3)
    throw InputError(pre + "the outline needs at least 3 distinct points, got " + std::to_string(distinct.size()));
  const auto [e1, e2] = find_self_intersection(p);
  if (e1 >= 0)
    throw InputError(pre + "the outline intersects itself (edges " + std::to_string(e1) + " and " + std::to_string(e2) +
                     ")");
  const double area = signed_area(p);
  if (!(std::abs(area) > 1e-12 * scale * scale)) throw InputError(pre + "the outline encloses no area");
  if (area < 0) std::reverse(p.begin(), p.end());
  // Straight vertices would stall the ear clipping (neither an ear nor reflex).
  bool removed = true;
  while (removed && p.size() > 3) {
    removed = false;
    for (std::size_t i = 0; i < p.size() && p.size() > 3; ++i) {
      const Vec2& a = p[(i + p.size() - 1) % p.size()];
      const Vec2& c = p[(i + 1) % p.size()];
      const Vec2 u = p[i] - a, w = c - p[i];
      if (std::abs(cross(a, p[i], c)) <= 1e-12 * u.norm() * w.norm() && u.dot(w) > 0) {
        p.erase(p.begin() + static_cast<long>(i));
        removed = true;
      }
    }
  }
  return p;
}

namespace {

// Closed triangle test for a counter-clockwise (positive) triangle a, b, c.
bool in_triangle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p, double eps) {
  return cross(a, b, p) >= -eps && cross(b, c, p) >= -eps && cross(c, a, p) >= -eps;
}

// A triangulation of a polygon as index triangles, and the diagonals it drew.
struct Triangulation {
  std::vector<std::vector<int>> pieces;
  std::vector<std::pair<int, int>> diagonals;
};

// Ear clipping on a doubly linked ring of vertex indices of the clean, counter-clockwise
// polygon p. An ear is a convex vertex whose triangle with its two neighbours holds no
// reflex vertex (only reflex vertices can lie inside it). Each clip leaves the diagonal
// prev-next behind.
Triangulation ear_clip(const Polygon& p, double eps) {
  const int n = static_cast<int>(p.size());
  std::vector<int> prev(static_cast<std::size_t>(n)), next(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    prev[static_cast<std::size_t>(i)] = (i + n - 1) % n;
    next[static_cast<std::size_t>(i)] = (i + 1) % n;
  }
  auto P = [&](int i) -> const Vec2& { return p[static_cast<std::size_t>(i)]; };
  auto pv = [&](int i) { return prev[static_cast<std::size_t>(i)]; };
  auto nx = [&](int i) { return next[static_cast<std::size_t>(i)]; };
  auto is_ear = [&](int i) {
    const int a = pv(i), c = nx(i);
    if (!(cross(P(a), P(i), P(c)) > eps)) return false;
    for (int j = nx(c); j != a; j = nx(j)) {
      if (cross(P(pv(j)), P(j), P(nx(j))) > eps) continue;  // convex: cannot be inside
      if (in_triangle(P(a), P(i), P(c), P(j), eps)) return false;
    }
    return true;
  };
  Triangulation t;
  int remaining = n, cur = 0;
  while (remaining > 3) {
    int ear = -1;
    for (int k = 0, i = cur; k < remaining; ++k, i = nx(i))
      if (is_ear(i)) {
        ear = i;
        break;
      }
    if (ear < 0) {
      // Only reachable through rounding on nearly degenerate input: clip the most convex vertex.
      double best = -std::numeric_limits<double>::infinity();
      for (int k = 0, i = cur; k < remaining; ++k, i = nx(i)) {
        const double c = cross(P(pv(i)), P(i), P(nx(i)));
        if (c > best) best = c, ear = i;
      }
    }
    const int a = pv(ear), c = nx(ear);
    t.pieces.push_back({a, ear, c});
    t.diagonals.emplace_back(a, c);
    next[static_cast<std::size_t>(a)] = c;
    prev[static_cast<std::size_t>(c)] = a;
    --remaining;
    cur = c;
  }
  t.pieces.push_back({pv(cur), cur, nx(cur)});
  return t;
}

// Hertel-Mehlhorn: removes each diagonal whose removal leaves the merged piece convex at
// both of its ends (the other angles are unchanged). Merged-away pieces are left empty.
void merge_convex(const Polygon& p, double eps, Triangulation& t) {
  auto P = [&](int i) -> const Vec2& { return p[static_cast<std::size_t>(i)]; };
  std::vector<std::vector<int>>& pieces = t.pieces;
  std::map<std::pair<int, int>, int> owner;  // directed edge -> piece
  for (std::size_t k = 0; k < pieces.size(); ++k)
    for (std::size_t j = 0; j < pieces[k].size(); ++j)
      owner[{pieces[k][j], pieces[k][(j + 1) % pieces[k].size()]}] = static_cast<int>(k);
  auto position = [](const std::vector<int>& v, int x) {
    return static_cast<std::size_t>(std::find(v.begin(), v.end(), x) - v.begin());
  };
  for (const auto& [d0, d1] : t.diagonals) {
    // Orient the diagonal so that piece A runs a -> b and piece B runs b -> a.
    int a = d0, b = d1;
    auto ia = owner.find({a, b});
    if (ia == owner.end()) std::swap(a, b), ia = owner.find({a, b});
    const auto ib = owner.find({b, a});
    if (ia == owner.end() || ib == owner.end()) continue;
    const int A = ia->second, B = ib->second;
    std::vector<int>& va = pieces[static_cast<std::size_t>(A)];
    std::vector<int>& vb = pieces[static_cast<std::size_t>(B)];
    const std::size_t na = va.size(), nb = vb.size();
    const std::size_t a_in_a = position(va, a), b_in_a = position(va, b);
    const std::size_t a_in_b = position(vb, a), b_in_b = position(vb, b);
    const int a_prev = va[(a_in_a + na - 1) % na], a_next = vb[(a_in_b + 1) % nb];
    const int b_prev = vb[(b_in_b + nb - 1) % nb], b_next = va[(b_in_a + 1) % na];
    if (cross(P(a_prev), P(a), P(a_next)) < -eps || cross(P(b_prev), P(b), P(b_next)) < -eps) continue;
    // Merged ring: A from b round to a, then B from after a to before b.
    std::vector<int> merged;
    merged.reserve(na + nb - 2);
    for (std::size_t j = 0; j < na; ++j) merged.push_back(va[(b_in_a + j) % na]);
    for (std::size_t j = 2; j < nb; ++j) merged.push_back(vb[(b_in_b + j) % nb]);
    owner.erase({a, b});
    owner.erase({b, a});
    for (std::size_t j = 0; j < merged.size(); ++j) owner[{merged[j], merged[(j + 1) % merged.size()]}] = A;
    va = std::move(merged);
    vb.clear();
  }
}

}  // namespace

std::vector<Polygon> convex_decomposition(const Polygon& outline) {
  const Polygon p = clean_outline(outline, "convex decomposition");
  const Box bb = bounding_box(p);
  const double eps = 1e-12 * std::max(bb.width(), bb.height()) * std::max(bb.width(), bb.height());
  Triangulation t = ear_clip(p, eps);
  merge_convex(p, eps, t);
  std::vector<Polygon> out;
  for (const auto& v : t.pieces) {
    if (v.empty()) continue;
    Polygon q;
    q.reserve(v.size());
    for (int i : v) q.push_back(p[static_cast<std::size_t>(i)]);
    out.push_back(std::move(q));
  }
  return out;
}
double polyline_length(const std::vector<Vec2>& p) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) l += (p[i + 1] - p[i]).norm();
  return l;
}

Vec2 point_at_length(const std::vector<Vec2>& p, double s) {
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double l = (p[i + 1] - p[i]).norm();
    if (s <= l) return l > 0 && s > 0 ? Vec2(p[i] + (s / l) * (p[i + 1] - p[i])) : p[i];
    s -= l;
  }
  return p.back();
}

double closest_approach(const std::vector<Vec2>& p, const std::vector<Vec2>& q, double step) {
  if (p.empty() || q.empty()) return std::numeric_limits<double>::infinity();
  if (!(step > 0)) throw InputError("closest_approach: the step must be positive");
  const double length = std::max(polyline_length(p), polyline_length(q));
  if (!std::isfinite(length)) throw InputError("closest_approach: the polylines must have finite points");
  // Every `step` and at the end; a step too small for the length is widened so that the
  // walk stays bounded (at most 1e6 samples).
  const double n = std::ceil(length / step);
  if (n > 1e6) step = length / 1e6;
  double best = (p.front() - q.front()).norm();
  for (long k = 1; k <= static_cast<long>(std::min(n, 1e6)); ++k) {
    const double at = std::min(length, step * static_cast<double>(k));
    best = std::min(best, (point_at_length(p, at) - point_at_length(q, at)).norm());
  }
  return best;
}
}  // namespace vgrasp
