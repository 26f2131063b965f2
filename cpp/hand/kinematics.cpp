// Kinematics of the Utah/MIT-like hand: forward kinematics, the tip-plane inverse
// kinematics with the redundancy resolved toward a comfortable posture, and the fingers'
// ranges derived from the joint limits. docs/hand.md explains the model and the numbers.
#include "hand/kinematics.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/config.h"
#include "core/errors.h"

namespace vgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kJointTol = 1e-12;  // rad: limit checks tolerate rounding of the analytic bounds
constexpr int kBisect = 60;          // bisection steps (brackets below 2 rad shrink past 1e-17)
constexpr int kGrid = 8;             // coarse intervals of the redundancy search
constexpr int kGolden = 40;          // golden-section steps after the coarse grid
// The redundancy's cost beside the distance to the comfortable posture: a distal link
// leaning in (cumulative flexion a3 = q1 + q2 + q3 above 90 degrees puts the distal joint
// over the object a fingertip touches, where a tall object's top edge meets the link)
// costs kLeanWeight x the squared excess over kLeanLimit, 10 degrees short of the
// vertical so that the link leans out where the chain allows (docs/hand.md).
constexpr double kLeanLimit = 80.0 * kDeg;
constexpr double kLeanWeight = 20.0;  // per rad^2, against the joints' unit weights
constexpr int kScan = 512;            // r samples of the constructor's reachability scan

/// a wrapped into [-pi, pi).
inline double wrap_pi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a < 0) a += 2.0 * kPi;
  return a - kPi;
}

inline double clampd(double v, double lo, double hi) { return std::min(std::max(v, lo), hi); }

/// The flexion chain (q1, q2, q3) in the finger's vertical plane, solved for a fingertip at
/// horizontal distance r from the base and depth h below it (the tip plane).
///
/// Redundancy parameter: beta, the direction of the tip seen from the first flexion joint
/// in link 1's frame (positive = flexed). For a target at distance d = |(r, h)| and
/// elevation gamma = atan2(h, r) below the horizontal, q1 = gamma - beta; the tip lies on
/// the circle of radius d about joint 1, and (q2, q3) follow from the two-link problem from
/// joint 2 to that point, on the flexed branch q3 >= 0 (the elbow never switches). On
/// beta >= max(0, acos(d / L1)) the DIP q3 falls and the PIP q2 rises monotonically with
/// beta (given L3 + L2 cos q3 > 0, checked at construction), so every limit cuts an
/// interval of beta: q1's and q3's analytically, q2's by bisection. The comfortable
/// posture is then found in that interval by a coarse grid and golden-section refinement.
struct Chain {
  double L1 = 0, L2 = 0, L3 = 0, h = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};  // q1..q3; lo[2] raised to 0 (flexed branch)
  double n_far = 0, n_near = 0;                 // joint 2 to tip at q3 = lo[2] and q3 = hi[2]

  Chain(const FingerGeometry& g, double depth) {
    L1 = g.link_mm[0];
    L2 = g.link_mm[1];
    L3 = g.link_mm[2];
    h = depth;
    for (int k = 0; k < 3; ++k) {
      lo[k] = g.q_min[static_cast<std::size_t>(k + 1)];
      hi[k] = g.q_max[static_cast<std::size_t>(k + 1)];
    }
    lo[2] = std::max(lo[2], 0.0);
    n_far = std::sqrt(L2 * L2 + L3 * L3 + 2 * L2 * L3 * std::cos(lo[2]));
    n_near = std::sqrt(L2 * L2 + L3 * L3 + 2 * L2 * L3 * std::cos(hi[2]));
  }

  /// Joints for the parameter beta (target distance d, elevation gamma).
  void posture(double d, double gamma, double beta, double q[3]) const noexcept {
    const double wx = d * std::cos(beta) - L1, wy = d * std::sin(beta);  // joint 2 -> tip, link-1 frame
    const double c3 = clampd((wx * wx + wy * wy - L2 * L2 - L3 * L3) / (2 * L2 * L3), -1.0, 1.0);
    q[2] = std::acos(c3);
    q[1] = std::atan2(wy, wx) - std::atan2(L3 * std::sin(q[2]), L2 + L3 * std::cos(q[2]));
    q[0] = gamma - beta;
  }

  double q2_at(double d, double gamma, double beta) const noexcept {
    double q[3];
    posture(d, gamma, beta, q);
    return q[1];
  }

  /// The interval [b0, b1] of beta whose postures respect every limit; false if empty.
  bool interval(double r, double& d, double& gamma, double& b0, double& b1) const noexcept {
    d = std::hypot(r, h);
    gamma = std::atan2(h, r);
    // q1 in [lo0, hi0]  <=>  beta in [gamma - hi0, gamma - lo0].
    b0 = std::max(0.0, gamma - hi[0]);
    b1 = gamma - lo[0];
    // |joint 2 -> tip|^2 = d^2 + L1^2 - 2 d L1 cos(beta) grows with beta on [0, pi]; q3 falls
    // as it grows: q3 <= hi2 needs it >= n_near, q3 >= lo2 needs it <= n_far.
    const double den = 2 * d * L1;
    const double c_near = (d * d + L1 * L1 - n_near * n_near) / den;
    const double c_far = (d * d + L1 * L1 - n_far * n_far) / den;
    if (c_far > 1.0 + 1e-12) return false;  // even beta = 0 puts the tip beyond the straight distal links
    b0 = std::max(b0, std::acos(clampd(c_near, -1.0, 1.0)));
    b1 = std::min(b1, std::acos(clampd(c_far, -1.0, 1.0)));
    if (d < L1) b0 = std::max(b0, std::acos(d / L1));  // keeps q2 monotonic in beta
    if (b0 > b1 + kJointTol) return false;
    if (b0 > b1) b0 = b1;
    // q2 rises with beta: cut [lo1, hi1] by bisection.
    const double q2a = q2_at(d, gamma, b0), q2b = q2_at(d, gamma, b1);
    if (q2a > hi[1] + kJointTol || q2b < lo[1] - kJointTol) return false;
    if (q2a < lo[1]) {
      double a = b0, b = b1;  // q2(a) < lo1 <= q2(b)
      for (int i = 0; i < kBisect; ++i) {
        const double m = 0.5 * (a + b);
        (q2_at(d, gamma, m) < lo[1] ? a : b) = m;
      }
      b0 = b;
    }
    if (q2b > hi[1]) {
      double a = b0, b = b1;  // q2(a) <= hi1 < q2(b)
      for (int i = 0; i < kBisect; ++i) {
        const double m = 0.5 * (a + b);
        (q2_at(d, gamma, m) > hi[1] ? b : a) = m;
      }
      b1 = a;
    }
    return b0 <= b1;
  }

  /// Solves for (r, depth h): the feasible posture nearest ref (sum of squared joint
  /// deviations). False if r is out of reach.
  bool solve(double r, const double ref[3], double q[3]) const noexcept {
    double d, gamma, b0, b1;
    if (!interval(r, d, gamma, b0, b1)) return false;
    const auto cost = [&](double beta) {
      double p[3];
      posture(d, gamma, beta, p);
      const double lean = std::max(0.0, p[0] + p[1] + p[2] - kLeanLimit);
      return (p[0] - ref[0]) * (p[0] - ref[0]) + (p[1] - ref[1]) * (p[1] - ref[1]) + (p[2] - ref[2]) * (p[2] - ref[2]) +
             kLeanWeight * lean * lean;
    };
    double beta = b0;
    if (b1 - b0 > 1e-15) {
      // Coarse grid, then golden section on the two cells around the best grid point.
      const double step = (b1 - b0) / kGrid;
      int best = 0;
      double best_cost = cost(b0);
      for (int k = 1; k <= kGrid; ++k) {
        const double c = cost(b0 + k * step);
        if (c < best_cost) best_cost = c, best = k;
      }
      double a = b0 + std::max(best - 1, 0) * step, b = b0 + std::min(best + 1, kGrid) * step;
      const double ig = 0.5 * (std::sqrt(5.0) - 1.0);
      double x1 = b - ig * (b - a), x2 = a + ig * (b - a);
      double f1 = cost(x1), f2 = cost(x2);
      for (int i = 0; i < kGolden; ++i) {
        if (f1 < f2) {
          b = x2, x2 = x1, f2 = f1;
          x1 = b - ig * (b - a), f1 = cost(x1);
        } else {
          a = x1, x1 = x2, f1 = f2;
          x2 = a + ig * (b - a), f2 = cost(x2);
        }
      }
      beta = 0.5 * (a + b);
      if (best_cost < std::min(f1, f2)) beta = b0 + best * step;  // refinement cannot lose to the grid
    }
    posture(d, gamma, beta, q);
    for (int k = 0; k < 3; ++k) q[k] = clampd(q[k], lo[k], hi[k]);  // remove rounding at active limits
    return true;
  }

  bool reachable(double r) const noexcept {
    double d, gamma, b0, b1;
    return interval(r, d, gamma, b0, b1);
  }
};

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

/// Distance from v to the segment from a * u to b * u (u a unit vector).
inline double segment_distance(const Vec2& v, const Vec2& u, double a, double b) {
  const double t = clampd(v.dot(u), a, b);
  return (v - t * u).norm();
}

// The posture with abduction q0 and the fingertip centre at horizontal distance r from the
// base in the tip plane (flexions resolved toward q_comfort), or false: the tail shared by
// the planner's inverse and the plant's posture solver.
bool pose_at(const FingerGeometry& g, double base_height_mm, double q0, double r, JointVec& q) noexcept {
  if (q0 < g.q_min[0] - kJointTol || q0 > g.q_max[0] + kJointTol) return false;
  const Chain chain(g, base_height_mm);
  const double ref[3] = {g.q_comfort[1], g.q_comfort[2], g.q_comfort[3]};
  double f[3];
  if (!chain.solve(r, ref, f)) return false;
  q = {clampd(q0, g.q_min[0], g.q_max[0]), f[0], f[1], f[2]};
  return true;
}

}  // namespace

HandGeometry default_hand_geometry() {
  // vgrasp's Utah/MIT-like choices (docs/hand.md): four identical fingers, placed so the
  // fingertips start where the paper's figures show them and their comfortable postures
  // put the tips where typical objects' rims lie (the planner's default range centres).
  struct Layout {
    Vec2 start, centre;
    double behind_mm;  // base behind the start, along the centre -> start line
    double abduction_deg;
  };
  const Layout layout[4] = {{Vec2(0, 56), Vec2(0, 26), 50.0, 24.0},
                            {Vec2(70, -50), Vec2(23, -14), 22.0, 24.0},
                            {Vec2(0, -56), Vec2(0, -25), 50.0, 24.0},
                            {Vec2(-70, -50), Vec2(-23, -14), 22.0, 24.0}};
  // Posture the comfortable one is chosen near (proximal link level with the palm, PIP
  // flexed a little more than DIP).
  const double rest[3] = {0.0, 50.0 * kDeg, 40.0 * kDeg};

  HandGeometry hg;
  hg.tip_radius_mm = 6.0;
  hg.tip_plane_height_mm = 12.0;
  hg.base_height_mm = 50.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Layout& l = layout[i];
    FingerGeometry& f = hg.fingers[i];
    f.name = kFingerNames[i];
    const Vec2 out = (l.start - l.centre).normalized();
    f.start_mm = l.start;
    f.base_mm = l.start + l.behind_mm * out;
    f.heading_rad = std::atan2(-out.y(), -out.x());
    f.link_mm = {58.0, 36.0, 26.0};
    f.q_min = {-l.abduction_deg * kDeg, -10.0 * kDeg, -10.0 * kDeg, -10.0 * kDeg};
    f.q_max = {l.abduction_deg * kDeg, 50.0 * kDeg, 90.0 * kDeg, 80.0 * kDeg};
    // The comfortable posture is the inverse kinematics of the chosen centre (on the
    // heading, so q0 = 0) with the redundancy resolved toward `rest`: its tip lies exactly
    // on the tip plane. Solved again toward itself until the lean cost's pull vanishes, so
    // that the inverse kinematics of the centre is the comfortable posture itself.
    const Chain chain(f, hg.base_height_mm);
    const double r_centre = (l.centre - f.base_mm).norm();
    double q[3];
    if (!chain.solve(r_centre, rest, q))
      throw InputError("default hand: the " + f.name + "'s range centre is out of reach");
    for (int it = 0; it < 12; ++it) {
      const double ref[3] = {q[0], q[1], q[2]};
      chain.solve(r_centre, ref, q);
    }
    f.q_comfort = {0.0, q[0], q[1], q[2]};
  }
  return hg;
}

FingerKinematics::FingerKinematics(const FingerGeometry& g, double base_height_mm) : g_(g), base_h_(base_height_mm) {
  const std::string who = "finger kinematics: " + (g_.name.empty() ? std::string("finger") : g_.name);
  for (double l : g_.link_mm)
    if (!(l > 0) || !std::isfinite(l)) throw InputError(who + ": link lengths must be positive, got " + fmt(l));
  if (!(base_h_ > 0) || !std::isfinite(base_h_))
    throw InputError(who + ": the base height above the tip plane must be positive, got " + fmt(base_h_));
  for (std::size_t k = 0; k < 4; ++k) {
    if (!std::isfinite(g_.q_min[k]) || !std::isfinite(g_.q_max[k]) || !(g_.q_min[k] < g_.q_max[k]))
      throw InputError(who + ": joint " + std::to_string(k) + " has empty limits [" + fmt(g_.q_min[k]) + ", " +
                       fmt(g_.q_max[k]) + "]");
    if (!(g_.q_comfort[k] >= g_.q_min[k] && g_.q_comfort[k] <= g_.q_max[k]))
      throw InputError(who + ": the comfortable posture's joint " + std::to_string(k) + " lies outside its limits");
  }
  if (!(g_.q_max[0] - g_.q_min[0] < kPi)) throw InputError(who + ": the abduction span must be below 180 degrees");
  if (!(g_.q_max[3] > 0 && g_.q_max[3] < kPi))
    throw InputError(who + ": the distal joint's flexion limit must lie in (0, 180) degrees");
  if (!(g_.link_mm[2] + g_.link_mm[1] * std::cos(g_.q_max[3]) > 0))
    throw InputError(who + ": the distal flexion limit is too large for the inverse kinematics (L3 + L2 cos q3 <= 0)");
  if (!g_.base_mm.allFinite() || !std::isfinite(g_.heading_rad) || !g_.start_mm.allFinite())
    throw InputError(who + ": base, heading and start must be finite");

  // The comfortable posture's tip must lie on the tip plane; it is the range centre.
  const Eigen::Vector3d c = forward(g_.q_comfort);
  if (std::abs(c.z()) > 0.01)
    throw InputError(who + ": the comfortable posture's tip lies " + fmt(c.z()) + " mm off the tip plane");
  centre_ = c.head<2>();

  // Reachable horizontal reach r in the tip plane: a dense scan of the flexion chain's
  // feasibility, then bisection of the ends of the run that contains the comfortable r.
  const Chain chain(g_, base_h_);
  const double reach = g_.link_mm[0] + g_.link_mm[1] + g_.link_mm[2];
  const double r_c = (centre_ - g_.base_mm).norm();
  if (!chain.reachable(r_c))
    throw InputError(who + ": the comfortable posture is not reachable by the inverse kinematics (flexed branch)");
  const auto r_at = [&](int k) { return reach * k / kScan; };
  int k_c = static_cast<int>(std::floor(r_c / reach * kScan));
  int k_lo = k_c, k_hi = k_c + 1;  // r_at(k_c) <= r_c < r_at(k_c + 1)
  while (k_lo >= 1 && chain.reachable(r_at(k_lo))) --k_lo;
  if (k_lo < 1) throw InputError(who + ": the range reaches the point below the base (r_min must be positive)");
  while (k_hi <= kScan && chain.reachable(r_at(k_hi))) ++k_hi;
  double a = r_at(k_lo), b = std::min(r_at(k_lo + 1), r_c);  // a out of reach, b reachable
  for (int i = 0; i < kBisect; ++i) {
    const double m = 0.5 * (a + b);
    (chain.reachable(m) ? b : a) = m;
  }
  r_min_ = b;
  a = std::max(r_at(k_hi - 1), r_c), b = r_at(k_hi);  // a reachable, b out of reach
  for (int i = 0; i < kBisect; ++i) {
    const double m = 0.5 * (a + b);
    (chain.reachable(m) ? a : b) = m;
  }
  r_max_ = a;

  // The range: the annular sector {heading + q0 in limits} x {r in [r_min, r_max]}.
  q0_mid_ = 0.5 * (g_.q_min[0] + g_.q_max[0]);
  half_span_ = 0.5 * (g_.q_max[0] - g_.q_min[0]);
  phi_mid_ = g_.heading_rad + q0_mid_;
  // Star-shaped around the centre (FingerRange's radial table needs it): every point of the
  // inner arc must be seen from the centre without crossing the disc r < r_min.
  const Vec2 vc = centre_ - g_.base_mm;
  const double dphi_c = wrap_pi(std::atan2(vc.y(), vc.x()) - phi_mid_);
  if (std::abs(dphi_c) + half_span_ > std::acos(r_min_ / r_c))
    throw InputError(who + ": the range is not star-shaped around its centre (abduction span too wide)");

  // Polygon, counter-clockwise as displayed (y down: the angle falls along the outer arc),
  // like Hand::for_frame's ranges.
  polygon_ = sector_polygon(0.0);

  if (!(range_margin(centre_) > 0)) throw InputError(who + ": the range centre lies outside the range");
  if (!(range_margin(g_.start_mm) > 0)) throw InputError(who + ": the start lies outside the range");
}

Polygon FingerKinematics::sector_polygon(double inset) const {
  // The sector's inward offset by `inset`: arcs of radius r_min + inset and r_max - inset,
  // each ending where it meets the straight edges moved inward by `inset` (a point at
  // radius r on such an edge lies asin(inset / r) inside the abduction limit).
  // When the moved edges meet before the inner arc (at the apex, radius inset / sin(half
  // span)), the inner boundary is that one point.
  const double ro = r_max_ - inset;
  const double apex = inset > 0 ? inset / std::sin(half_span_) : 0.0;
  const double ri = std::max(r_min_ + inset, apex);
  const double ho = half_span_ - std::asin(std::min(1.0, inset / ro));
  const double hi = half_span_ - std::asin(std::min(1.0, inset / ri));
  const int n_outer = 48, n_inner = ri > r_min_ + inset ? 1 : 24;
  Polygon poly;
  poly.reserve(n_outer + n_inner);
  const double o0 = phi_mid_ - ho, o1 = phi_mid_ + ho, i0 = phi_mid_ - hi, i1 = phi_mid_ + hi;
  for (int k = 0; k < n_outer; ++k) {
    const double phi = o1 - (o1 - o0) * k / (n_outer - 1);
    poly.push_back(g_.base_mm + ro * Vec2(std::cos(phi), std::sin(phi)));
  }
  for (int k = 0; k < n_inner; ++k) {
    const double phi = n_inner == 1 ? phi_mid_ : i0 + (i1 - i0) * k / (n_inner - 1);
    poly.push_back(g_.base_mm + ri * Vec2(std::cos(phi), std::sin(phi)));
  }
  return poly;
}

Polygon FingerKinematics::range_polygon_inset(double inset_mm) const {
  if (!(inset_mm >= 0) || !std::isfinite(inset_mm))
    throw InputError("the range inset must be a finite distance >= 0 mm, got " + fmt(inset_mm));
  if (inset_mm == 0) return polygon_;
  const double room = range_margin(centre_);
  if (!(inset_mm < room))
    throw InputError("an inset of " + fmt(inset_mm) + " mm leaves no range around the range centre (" + fmt(room) +
                     " mm inside the boundary)");
  return sector_polygon(inset_mm);
}

Eigen::Vector3d finger_forward(const FingerGeometry& g, double base_height_mm, const JointVec& q) noexcept {
  double a = 0, r = 0, z = base_height_mm;
  for (std::size_t k = 0; k < 3; ++k) {
    a += q[k + 1];
    r += g.link_mm[k] * std::cos(a);
    z -= g.link_mm[k] * std::sin(a);
  }
  const double dir = g.heading_rad + q[0];
  return Eigen::Vector3d(g.base_mm.x() + r * std::cos(dir), g.base_mm.y() + r * std::sin(dir), z);
}

bool solve_finger_posture(const FingerGeometry& g, double base_height_mm, const Vec2& p, JointVec& q) noexcept {
  if (!p.allFinite()) return false;
  const Vec2 v = p - g.base_mm;
  const double r = v.norm();
  if (!(r > 0)) return false;  // the point below the base has no abduction angle
  const double q0_mid = 0.5 * (g.q_min[0] + g.q_max[0]);
  const double q0 = q0_mid + wrap_pi(std::atan2(v.y(), v.x()) - g.heading_rad - q0_mid);
  return pose_at(g, base_height_mm, q0, r, q);
}

Eigen::Vector3d FingerKinematics::forward(const JointVec& q) const noexcept { return finger_forward(g_, base_h_, q); }

bool FingerKinematics::inverse(const Vec2& p, JointVec& q) const noexcept { return inverse(p, 0.0, q); }

bool FingerKinematics::inverse(const Vec2& p, double z_mm, JointVec& q) const noexcept {
  if (!p.allFinite() || !(r_max_ > 0) || !std::isfinite(z_mm) || !(z_mm < base_h_)) return false;
  const Vec2 v = p - g_.base_mm;
  double r = v.norm();
  if (r < r_min_ - 1e-9 || r > r_max_ + 1e-9) return false;
  r = clampd(r, r_min_, r_max_);
  const double q0 = q0_mid_ + wrap_pi(std::atan2(v.y(), v.x()) - phi_mid_);
  return pose_at(g_, base_h_ - z_mm, q0, r, q);
}

Vec2 FingerKinematics::clamp_to_range(const Vec2& p) const noexcept {
  const Vec2 v = p - g_.base_mm;
  const double r = v.norm();
  const double dphi = r > 0 ? wrap_pi(std::atan2(v.y(), v.x()) - phi_mid_) : 0.0;
  if (std::abs(dphi) <= half_span_) {
    if (r >= r_min_ && r <= r_max_) return p;
    const Vec2 u = r > 0 ? Vec2(v / r) : Vec2(std::cos(phi_mid_), std::sin(phi_mid_));
    return g_.base_mm + clampd(r, r_min_, r_max_) * u;
  }
  // Outside the angular span the nearest point lies on the nearer straight edge.
  const double pa = phi_mid_ - half_span_, pb = phi_mid_ + half_span_;
  const Vec2 ua(std::cos(pa), std::sin(pa)), ub(std::cos(pb), std::sin(pb));
  const Vec2 ca = clampd(v.dot(ua), r_min_, r_max_) * ua, cb = clampd(v.dot(ub), r_min_, r_max_) * ub;
  return g_.base_mm + ((v - ca).squaredNorm() <= (v - cb).squaredNorm() ? ca : cb);
}

double FingerKinematics::range_margin(const Vec2& p) const noexcept {
  const Vec2 v = p - g_.base_mm;
  const double r = v.norm();
  const double dphi = r > 0 ? wrap_pi(std::atan2(v.y(), v.x()) - phi_mid_) : 0.0;
  const double pa = phi_mid_ - half_span_, pb = phi_mid_ + half_span_;
  const Vec2 ua(std::cos(pa), std::sin(pa)), ub(std::cos(pb), std::sin(pb));
  const double da = segment_distance(v, ua, r_min_, r_max_), db = segment_distance(v, ub, r_min_, r_max_);
  if (std::abs(dphi) <= half_span_) {
    if (r < r_min_) return r - r_min_;
    if (r > r_max_) return r_max_ - r;
    return std::min({r - r_min_, r_max_ - r, da, db});
  }
  return -std::min(da, db);
}

HandKinematics::HandKinematics(const HandGeometry& g) : g_(g) {
  if (!(g_.tip_radius_mm > 0) || !std::isfinite(g_.tip_radius_mm))
    throw InputError("hand kinematics: the tip radius must be positive, got " + fmt(g_.tip_radius_mm));
  if (!(g_.tip_plane_height_mm >= g_.tip_radius_mm) || !std::isfinite(g_.tip_plane_height_mm))
    throw InputError("hand kinematics: the tip plane (" + fmt(g_.tip_plane_height_mm) +
                     " mm) must lie at least a tip radius above the table");
  for (std::size_t i = 0; i < 4; ++i) fingers_[i] = FingerKinematics(g_.fingers[i], g_.base_height_mm);
}

}  // namespace vgrasp
