#include "grasp/trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <queue>
#include <vector>

namespace vgrasp {

namespace {

/// Signed distance from the contour's outline: negative inside the object. The same
/// answers as distance_to_polyline and point_in_polygon (the same arithmetic per segment),
/// but the outline is cut into blocks of consecutive segments with a bounding box each, and
/// a block is skipped when its box is already farther than the nearest segment found (the
/// distance) or does not span the point's y (the crossing count): a route's points are
/// mostly far from most of the outline.
class Clearance {
 public:
  explicit Clearance(const Contour& c) : poly_(c.points()), box_(bounding_box(c.points())) {
    const std::size_t n = poly_.size();
    for (std::size_t b = 0; b < n; b += kBlock) {
      Block blk;
      blk.begin = b;
      blk.end = std::min(n, b + kBlock);
      // Segment i joins poly[i] and poly[(i + 1) % n]; the crossing count's edge i joins poly[i] and poly[i - 1]:
      // the block's box covers both, i.e. points b - 1 .. end.
      blk.x0 = blk.y0 = std::numeric_limits<double>::infinity();
      blk.x1 = blk.y1 = -std::numeric_limits<double>::infinity();
      for (std::size_t k = blk.begin + n - 1; k <= blk.end + n; ++k) {
        const Vec2& q = poly_[k % n];
        blk.x0 = std::min(blk.x0, q.x());
        blk.y0 = std::min(blk.y0, q.y());
        blk.x1 = std::max(blk.x1, q.x());
        blk.y1 = std::max(blk.y1, q.y());
      }
      blocks_.push_back(blk);
    }
  }
  double operator()(const Vec2& p) const {
    const double d = distance(p);
    return inside(p) ? -d : d;
  }
  /// (*this)(p) where that is below `m`; otherwise some value not below m. So
  /// min(m, below(p, m)) is min(m, (*this)(p)) exactly, and a point outside the object
  /// looks only at the outline's blocks that could come nearer than m.
  double below(const Vec2& p, double m) const {
    if (inside(p)) return -distance(p);
    if (!(m > 0.0)) return std::numeric_limits<double>::infinity();  // outside: at least 0, not below m
    return distance(p, m * m);
  }
  /// Whether the clearance at p is at least `need` (> 0): the same answer as
  /// (*this)(p) >= need, but a point whose distance to the outline's bounding box is
  /// already `need` or more is outside and far enough without looking at the outline.
  bool at_least(const Vec2& p, double need) const {
    const double dx = std::max({box_.x0 - p.x(), 0.0, p.x() - box_.x1});
    const double dy = std::max({box_.y0 - p.y(), 0.0, p.y() - box_.y1});
    if (need > 0 && dx * dx + dy * dy >= need * need) return true;
    return (*this)(p) >= need;
  }
  const Polygon& polygon() const { return poly_; }

 private:
  static constexpr std::size_t kBlock = 16;
  struct Block {
    std::size_t begin, end;
    double x0, y0, x1, y1;
  };
  // distance_to_polyline(poly_, p), segment by segment the same arithmetic. With `cut2`,
  // blocks that cannot come nearer than sqrt(cut2) are skipped too: the exact distance where
  // it is below that, else a value not below it (all that `below` needs).
  double distance(const Vec2& p, double cut2 = std::numeric_limits<double>::infinity()) const {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t n = poly_.size();
    for (const Block& blk : blocks_) {
      const double dx = std::max({blk.x0 - p.x(), 0.0, p.x() - blk.x1});
      const double dy = std::max({blk.y0 - p.y(), 0.0, p.y() - blk.y1});
      // Every segment of the block is at least that far (the margin covers the rounding of
      // the per-segment arithmetic, so the skipped ones could not have been the nearest).
      if (dx * dx + dy * dy > std::min(best, cut2) * (1.0 + 1e-9) + 1e-12) continue;
      for (std::size_t i = blk.begin; i < blk.end; ++i)
        best = std::min(best, segment_distance2(poly_[i], poly_[i + 1 == n ? 0 : i + 1], p));
    }
    return std::sqrt(best);
  }
  // point_in_polygon(poly_, p): an edge can only be crossed when p.y lies within its y span.
  bool inside(const Vec2& p) const {
    bool in = false;
    const std::size_t n = poly_.size();
    for (const Block& blk : blocks_) {
      if (p.y() < blk.y0 || p.y() > blk.y1) continue;
      for (std::size_t i = blk.begin; i < blk.end; ++i) {
        const Vec2& a = poly_[i];
        const Vec2& b = poly_[i == 0 ? n - 1 : i - 1];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
          const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
          if (p.x() < x) in = !in;
        }
      }
    }
    return in;
  }
  const Polygon& poly_;
  Box box_;
  std::vector<Block> blocks_;
};

Vec2 hermite(const Vec2& p0, const Vec2& m0, const Vec2& p1, const Vec2& m1, double t) {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
}

double min_clearance(const std::vector<Vec2>& path, const Clearance& clear) {
  double m = std::numeric_limits<double>::infinity();
  for (const Vec2& p : path) m = std::min(m, clear.below(p, m));  // = min over clear(p), to the bit
  return m;
}

std::vector<Vec2> resample(const std::vector<Vec2>& path, int n) {
  std::vector<double> acc(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) acc[i] = acc[i - 1] + (path[i] - path[i - 1]).norm();
  std::vector<Vec2> out;
  out.reserve(static_cast<std::size_t>(n));
  const double L = acc.back();
  std::size_t j = 0;
  for (int k = 0; k < n; ++k) {
    const double target = n == 1 ? 0.0 : L * k / (n - 1);
    while (j + 2 < path.size() && acc[j + 1] < target) ++j;
    const double seg = acc[j + 1] - acc[j];
    const double t = seg > 0 ? std::clamp((target - acc[j]) / seg, 0.0, 1.0) : 0.0;
    out.push_back(path[j] + t * (path[j + 1] - path[j]));
  }
  return out;
}

/// Shortest 8-connected path on a grid of `res` px (2 px, coarser for huge frames) through cells whose clearance is at
/// least `need`, from `a` to `b`; then shortened (line of sight) and smoothed (Catmull-Rom).
constexpr double kMinRes = 2.0;          // px per grid cell
constexpr double kRangeRatioMax = 0.98;  // a route stays this far inside its finger's range
constexpr double kMaxCells = 4.0e6;      // the grid never grows past this (huge frames get coarser cells)

std::vector<Vec2> grid_route(const Contour& contour, const Vec2& a, const Vec2& b, const Vec2& end_dir, double need_px,
                             const FingerRange* range = nullptr) {
  const Polygon& poly = contour.points();
  const Box box = bounding_box(poly);
  double x0 = std::min({box.x0, a.x(), b.x()}), y0 = std::min({box.y0, a.y(), b.y()});
  double x1 = std::max({box.x1, a.x(), b.x()}), y1 = std::max({box.y1, a.y(), b.y()});
  const double res =
      std::max(kMinRes, std::sqrt((x1 - x0 + 2 * need_px + 40) * (y1 - y0 + 2 * need_px + 40) / kMaxCells));
  // A cell is free when its centre clears the object by need_px plus half a cell's diagonal.
  const double need = (need_px + 0.71 * res) / res;  // in cells
  const double margin = need_px + 10.0 * res;
  x0 -= margin;
  y0 -= margin;
  x1 += margin;
  y1 += margin;
  if (!std::isfinite(x1 - x0) || !std::isfinite(y1 - y0)) return {};
  const int W = static_cast<int>(std::ceil((x1 - x0) / res)) + 1, H = static_cast<int>(std::ceil((y1 - y0) / res)) + 1;
  cv::Mat free_space(H, W, CV_8UC1, cv::Scalar(255));
  std::vector<cv::Point> pts;
  pts.reserve(poly.size());
  for (const Vec2& p : poly)
    pts.emplace_back(static_cast<int>(std::lround((p.x() - x0) / res * 16)),
                     static_cast<int>(std::lround((p.y() - y0) / res * 16)));
  cv::fillPoly(free_space, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(0), cv::LINE_8, 4);
  cv::Mat dist;
  cv::distanceTransform(free_space, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // With a range, cells the finger cannot reach are blocked too.
  auto ok = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < W && y < H && dist.at<float>(y, x) >= need &&
           (!range || range->ratio(Vec2(x0 + res * x, y0 + res * y)) < kRangeRatioMax);
  };
  auto cell = [&](const Vec2& p) {
    return cv::Point(std::clamp(static_cast<int>(std::lround((p.x() - x0) / res)), 0, W - 1),
                     std::clamp(static_cast<int>(std::lround((p.y() - y0) / res)), 0, H - 1));
  };
  const cv::Point s = cell(a), g = cell(b);
  std::vector<float> cost(static_cast<std::size_t>(W) * H, std::numeric_limits<float>::infinity());
  std::vector<int> parent(static_cast<std::size_t>(W) * H, -1);
  using Item = std::pair<float, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int si = s.y * W + s.x, gi = g.y * W + g.x;
  cost[static_cast<std::size_t>(si)] = 0;
  open.push({0.f, si});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == gi) break;
    const int x = i % W, y = i / W;
    const float ci = cost[static_cast<std::size_t>(i)];
    if (f > ci + std::hypot(float(x - g.x), float(y - g.y)) + 1e-3f) continue;  // stale entry
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      const int ni = ny * W + nx;
      if (!(ok(nx, ny) || ni == gi)) continue;
      const float nc = ci + (k < 4 ? 1.f : 1.41421356f);
      if (nc < cost[static_cast<std::size_t>(ni)]) {
        cost[static_cast<std::size_t>(ni)] = nc;
        parent[static_cast<std::size_t>(ni)] = i;
        open.push({nc + std::hypot(float(nx - g.x), float(ny - g.y)), ni});
      }
    }
  }
  if (parent[static_cast<std::size_t>(gi)] < 0 && gi != si) return {};
  std::vector<Vec2> raw;
  for (int i = gi; i != -1; i = parent[static_cast<std::size_t>(i)])
    raw.emplace_back(x0 + res * (i % W), y0 + res * (i / W));
  std::reverse(raw.begin(), raw.end());
  raw.front() = a;
  raw.back() = b;
  // Line-of-sight shortening on the grid.
  auto visible = [&](const Vec2& p, const Vec2& q) {
    const int n = static_cast<int>(std::min(std::ceil((q - p).norm() / (0.5 * res)), 1e5)) + 1;
    for (int k = 0; k <= n; ++k) {
      const cv::Point c = cell(p + (q - p) * (double(k) / n));
      if (!(ok(c.x, c.y) || (c.x == s.x && c.y == s.y) || (c.x == g.x && c.y == g.y))) return false;
    }
    return true;
  };
  std::vector<Vec2> way{raw.front()};
  std::size_t i = 0;
  while (i + 1 < raw.size()) {
    std::size_t j = raw.size() - 1;
    while (j > i + 1 && !visible(raw[i], raw[j])) --j;
    way.push_back(raw[j]);
    i = j;
  }
  // Catmull-Rom through the waypoints, with the end tangent along the approach.
  std::vector<Vec2> out;
  for (std::size_t k = 0; k + 1 < way.size(); ++k) {
    const Vec2 p0 = way[k], p1 = way[k + 1];
    const double len = (p1 - p0).norm();
    const Vec2 m0 = k == 0 ? Vec2(p1 - p0) : Vec2(0.5 * (p1 - way[k - 1]));
    const Vec2 m1 = k + 2 < way.size() ? Vec2(0.5 * (way[k + 2] - p0)) : Vec2(end_dir * len);
    const int n = static_cast<int>(std::clamp(std::ceil(len / res), 2.0, 400.0));
    for (int t = 0; t < n; ++t) out.push_back(hermite(p0, m0, p1, m1, double(t) / n));
  }
  out.push_back(way.back());
  // Keep the smooth curve only if it stays clear; otherwise the shortened polyline.
  for (const Vec2& p : out) {
    const cv::Point c = cell(p);
    if (!(ok(c.x, c.y) || (c.x == s.x && c.y == s.y) || (c.x == g.x && c.y == g.y))) {
      out.clear();
      for (std::size_t k = 0; k + 1 < way.size(); ++k)
        for (int t = 0; t < 8; ++t) out.push_back(way[k] + (way[k + 1] - way[k]) * (t / 8.0));
      out.push_back(way.back());
      break;
    }
  }
  return out;
}

}  // namespace

std::array<Trajectory, 4> plan_trajectories(const Contour& contour, const Hand& hand, const GraspEvaluation& grasp,
                                            const TrajectoryConfig& cfg, double contact_tolerance_px) {
  // The fit test measures to contour samples, this one to the outline between them: allow
  // for the difference (about 0.01 px at 1 px spacing).
  const double tol = contact_tolerance_px + 0.05;
  const Clearance clearance(contour);
  std::array<Trajectory, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const Finger& f = hand.fingers[i];
    const double r = f.tip_radius;
    const Vec2 p = grasp.contacts[i];
    const Vec2 n_out = -grasp.inward_normals[i];
    Vec2 u = p - contour.centroid();
    u = u.norm() > 0 ? Vec2(u.normalized()) : n_out;
    const Vec2 tip = p + r * n_out;
    // Pre-contact point: back along the force direction, shortened until the straight
    // approach keeps the fingertip out of the object (it may only touch at the end).
    double D = cfg.approach_distance_px;
    std::vector<Vec2> approach;
    for (int attempt = 0; attempt < 8; ++attempt, D *= 0.7) {
      approach.clear();
      const int n = static_cast<int>(std::clamp(std::ceil(D / std::max(2.0, 0.25 * r)), 4.0, 200.0));
      for (int k = 0; k <= n; ++k) approach.push_back(tip + u * (D * (1.0 - double(k) / n)));
      bool ok = true;
      for (std::size_t k = 0; k + 1 < approach.size() && ok; ++k) ok = clearance(approach[k]) >= r - tol;
      if (ok) break;
    }
    // The pre-contact point must also be reachable: shorten the approach (to no less than
    // 30 % of its length) until it lies inside the finger's range.
    auto in_range = [&](const Vec2& x) { return f.range.ratio(x) < kRangeRatioMax; };
    for (int attempt = 0; attempt < 8 && !in_range(approach.front()) && D > 0.3 * cfg.approach_distance_px; ++attempt) {
      D *= 0.85;
      const Vec2 keep_end = approach.back();
      const std::size_t n = approach.size() - 1;
      for (std::size_t k = 0; k <= n; ++k) approach[k] = tip + u * (D * (1.0 - double(k) / static_cast<double>(n)));
      approach.back() = keep_end;
    }
    const Vec2 pre = approach.front();
    const Vec2 a = f.start;
    // Routes stay inside the finger's range when both ends are (else that cannot matter).
    const bool keep_in_range = in_range(a) && in_range(pre);
    const double chord = (pre - a).norm();
    std::vector<Vec2> route;
    bool found = false;
    // Smooth direct routes first, then the grid; within the range if possible, else only
    // clear; with the configured clearance if possible, else less (a pre-contact point in a
    // concave corner may lie closer to the object than the full clearance).
    for (const double share : {1.0, 0.5, 0.15, 0.0}) {
      const double need = r + share * cfg.clearance_px;
      auto route_ok = [&](const std::vector<Vec2>& rt, bool with_range) {
        for (const Vec2& x : rt)
          if (!clearance.at_least(x, need)) return false;
        if (with_range)
          for (const Vec2& x : rt)
            if (!in_range(x)) return false;
        return true;
      };
      for (const bool with_range : {keep_in_range, false}) {
        for (double scale : {1.0, 0.6, 1.5, 0.3}) {
          route.clear();
          // Clearance is checked every quarter fingertip radius (at most every 2 px).
          const int n = static_cast<int>(std::clamp(std::ceil(chord / std::max(2.0, 0.25 * r)), 8.0, 400.0));
          for (int k = 0; k <= n; ++k)
            route.push_back(hermite(a, (pre - a) * scale, pre, -u * (chord * scale), double(k) / n));
          if (chord < 1e-9 || route_ok(route, with_range)) {
            found = true;
            break;
          }
        }
        if (!found) {
          std::vector<Vec2> g = grid_route(contour, a, pre, -u, need, with_range ? &f.range : nullptr);
          if (!g.empty() && route_ok(g, with_range)) {
            route = g;
            found = true;
          }
        }
        if (found || !with_range) break;
      }
      if (found) break;
    }
    if (!found) {  // nothing clear: the grid's best at the smallest clearance, else the direct curve
      std::vector<Vec2> g = grid_route(contour, a, pre, -u, r, nullptr);
      if (!g.empty()) route = g;
    }
    Trajectory& t = out[i];
    t.min_clearance_px = min_clearance(route, clearance) - r;
    t.clear = t.min_clearance_px >= 0.0 && min_clearance(approach, clearance) >= r - tol;
    t.in_range = true;
    for (const Vec2& x : route) t.in_range = t.in_range && in_range(x);
    t.in_range = t.in_range && in_range(pre);
    // Resample the route and the approach to the configured number of points.
    const double route_len = polyline_length(route);
    const double app_len = (approach.back() - approach.front()).norm();
    const int total = cfg.points;
    int n_app =
        std::clamp(static_cast<int>(std::lround(total * app_len / std::max(1e-9, route_len + app_len))), 4, total - 4);
    int n_route = total - n_app;
    std::vector<Vec2> rr =
        route.size() >= 2 ? resample(route, n_route) : std::vector<Vec2>(static_cast<std::size_t>(n_route), a);
    std::vector<Vec2> aa = resample(approach, n_app + 1);
    t.points = rr;
    t.points.back() = pre;
    t.precontact_index = static_cast<int>(t.points.size()) - 1;
    t.points.insert(t.points.end(), aa.begin() + 1, aa.end());
  }
  return out;
}

}  // namespace vgrasp
