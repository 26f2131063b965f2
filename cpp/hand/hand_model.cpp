#include "hand/hand_model.h"

#include <cmath>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

namespace {

// Pseudo-angle in [0, 4): monotonic in the true angle, cheap (no atan2).
inline double pseudo_angle(double dx, double dy) {
  const double s = std::abs(dx) + std::abs(dy);
  const double p = dy / s;
  if (dy >= 0) return dx >= 0 ? p : 2.0 - p;
  return dx < 0 ? 2.0 - p : 4.0 + p;
}

// A direction with the given pseudo-angle (not normalised).
inline Vec2 pseudo_direction(double q) {
  if (q < 1) return Vec2(1 - q, q);
  if (q < 2) return Vec2(1 - q, 2 - q);
  if (q < 3) return Vec2(q - 3, 2 - q);
  return Vec2(q - 3, q - 4);
}

}  // namespace

FingerRange::FingerRange(const Vec2& centre, Polygon polygon) : centre_(centre), polygon_(std::move(polygon)) {
  if (polygon_.size() < 3) throw InputError("finger range: expected a polygon of at least 3 points");
  if (std::abs(signed_area(polygon_)) < 1e-9) throw InputError("finger range: the polygon encloses no area");
  if (!point_in_polygon(polygon_, centre_)) throw InputError("finger range: the range centre lies outside its polygon");
  // Each edge, seen from the centre, spans an interval of directions (less than a half
  // turn, as the centre is not on it); cast only the table's rays inside that interval.
  table_.assign(kTable + 1, std::numeric_limits<double>::infinity());
  const std::size_t n = polygon_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon_[i] - centre_;
    const Vec2 e = polygon_[(i + 1) % n] - polygon_[i];
    const Vec2 b = a + e;
    if (a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0) continue;
    double qa = pseudo_angle(a.x(), a.y()) * (kTable / 4.0), qb = pseudo_angle(b.x(), b.y()) * (kTable / 4.0);
    if (qb < qa) std::swap(qa, qb);
    // The short way round: directly from qa to qb, or from qb past the wrap to qa.
    int k0, k1;
    if (qb - qa <= kTable / 2.0) {
      k0 = static_cast<int>(std::floor(qa)) - 1;
      k1 = static_cast<int>(std::ceil(qb)) + 1;
    } else {
      k0 = static_cast<int>(std::floor(qb)) - 1;
      k1 = static_cast<int>(std::ceil(qa)) + kTable + 1;
    }
    for (int kk = k0; kk <= k1; ++kk) {
      const int k = ((kk % kTable) + kTable) % kTable;
      const Vec2 dir = pseudo_direction(4.0 * k / kTable).normalized();
      const double den = dir.x() * e.y() - dir.y() * e.x();
      if (std::abs(den) < 1e-15) continue;
      const double t = (a.x() * e.y() - a.y() * e.x()) / den;
      const double u = (a.x() * dir.y() - a.y() * dir.x()) / den;
      if (t > 1e-12 && u >= -1e-12 && u <= 1.0 + 1e-12)
        table_[static_cast<std::size_t>(k)] = std::min(table_[static_cast<std::size_t>(k)], t);
    }
  }
  for (int k = 0; k < kTable; ++k)
    if (!std::isfinite(table_[static_cast<std::size_t>(k)]))
      throw InputError("finger range: a ray from the centre does not meet the polygon");
  table_[kTable] = table_[0];
}

double FingerRange::extent(double dx, double dy) const {
  const double x = pseudo_angle(dx, dy) * (kTable / 4.0);
  int k = static_cast<int>(x);
  if (k >= kTable) k = kTable - 1;
  const double t = x - k;
  return (1.0 - t) * table_[static_cast<std::size_t>(k)] + t * table_[static_cast<std::size_t>(k + 1)];
}

Hand Hand::for_frame(double x0, double y0, double width, double height, const HandConfig& cfg) {
  if (!(width > 0) || !(height > 0)) throw InputError("hand: the frame must have a positive size");
  const double s = std::min(width, height);
  const Vec2 c(x0 + 0.5 * width, y0 + 0.5 * height);
  // Start positions of the paper (§5.2): thumb at the centre of the bottom edge, index
  // near the top-right corner, middle at the centre of the top edge, ring near the
  // top-left corner. Ranges: ellipses around comfortable fingertip positions on a
  // circle of 0.21 s about the frame's centre, where typical objects' rims lie.
  const Vec2 starts[4] = {Vec2(c.x(), y0 + height - 0.03 * s), Vec2(x0 + width - 0.08 * s, y0 + 0.08 * s),
                          Vec2(c.x(), y0 + 0.03 * s), Vec2(x0 + 0.08 * s, y0 + 0.08 * s)};
  const Vec2 centres[4] = {c + Vec2(0, 0.22 * s), c + Vec2(0.19 * s, -0.12 * s), c + Vec2(0, -0.21 * s),
                           c + Vec2(-0.19 * s, -0.12 * s)};
  const double axes[4][2] = {{0.30, 0.20}, {0.20, 0.20}, {0.22, 0.18}, {0.20, 0.20}};
  const double tip = cfg.tip_radius_px ? *cfg.tip_radius_px : 0.025 * s;

  Hand hand;
  hand.force_limit = cfg.force_limit;
  for (int i = 0; i < 4; ++i) {
    const FingerConfig& fc = cfg.fingers[static_cast<std::size_t>(i)];
    const std::string key = std::string("hand.") + kFingerNames[static_cast<std::size_t>(i)];
    Finger& f = hand.fingers[static_cast<std::size_t>(i)];
    f.name = kFingerNames[static_cast<std::size_t>(i)];
    f.start = fc.start_px ? *fc.start_px : starts[i];
    f.tip_radius = fc.tip_radius_px ? *fc.tip_radius_px : tip;
    const Vec2 d = fc.range_centre_px ? *fc.range_centre_px : centres[i];
    Polygon poly;
    if (fc.range_polygon_px) {
      poly = *fc.range_polygon_px;
    } else {
      const int n = 48;
      for (int k = 0; k < n; ++k) {
        const double a = -2.0 * M_PI * k / n;  // counter-clockwise as displayed
        poly.push_back(d + cfg.range_scale * s * Vec2(axes[i][0] * std::cos(a), axes[i][1] * std::sin(a)));
      }
    }
    try {
      f.range = FingerRange(d, poly);
    } catch (const InputError& e) {
      const std::string why = std::string(e.what()).substr(std::string("finger range: ").size());
      if (!fc.range_polygon_px && !fc.range_centre_px)  // the default range, scaled: its scale is to blame
        throw ConfigError("hand.range_scale: the default " + std::string(f.name) + " range cannot be built (" + why +
                          ")");
      throw ConfigError(key + ": " + why);
    }
  }
  return hand;
}

}  // namespace vgrasp
