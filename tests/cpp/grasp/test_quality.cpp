// §5 grasp quality, checked against analytic answers on a circle and a square
// (g1 forces, g2 normals, g3 distances, g4 ranges, g5 tips).
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>

#include "../test_support.h"
#include "core/errors.h"
#include "grasp/quality.h"
#include "hand/hand_model.h"
#include "vision/contour.h"

using namespace vgrasp;
using vgrasp::test::circle_polygon;
using vgrasp::test::kPi;
using vgrasp::test::square_polygon;

namespace {

const Vec2 kC(320, 240);
constexpr double kR = 100;

/// A circle of radius 100 about (320, 240): a 720-gon resampled at its own vertex spacing,
/// so that the contour samples are the polygon's vertices (one every half degree).
Contour circle_contour(const Vec2& centroid = kC) {
  const Polygon poly = circle_polygon(kC, kR, 720);
  return Contour::from_outline(poly, centroid, perimeter(poly) / 720.0, 6.0);
}

/// The circle's point at s: s = 0 at the top, counter-clockwise as displayed (s = 1/4 at the left).
Vec2 circle_at(double s) { return kC + kR * Vec2(-std::sin(2 * kPi * s), -std::cos(2 * kPi * s)); }

/// The symmetric grasp: thumb at the bottom, middle at the top, index and ring 60 degrees
/// either side of the top (index on the right, ring on the left).
const GraspParams kSym = {0.5, 5.0 / 6.0, 0.0, 1.0 / 6.0};

/// A hand with square ranges of half side `half` centred at `centres`.
Hand square_hand(const std::array<Vec2, 4>& centres, double half, double tip = 5.0, double limit = 1.0) {
  Hand h;
  h.force_limit = limit;
  for (std::size_t i = 0; i < 4; ++i) {
    Finger& f = h.fingers[i];
    f.name = kFingerNames[i];
    f.start = centres[i];
    f.range = FingerRange(centres[i], square_polygon(centres[i], half));
    f.tip_radius = tip;
  }
  return h;
}

/// A hand with big circular ranges (radius 400) centred at the contacts of `s` on the circle.
Hand big_circle_hand(const GraspParams& s, double tip = 5.0, double limit = 1.0) {
  Hand h;
  h.force_limit = limit;
  for (std::size_t i = 0; i < 4; ++i) {
    Finger& f = h.fingers[i];
    f.name = kFingerNames[i];
    const Vec2 d = circle_at(s[i]);
    f.start = d;
    f.range = FingerRange(d, circle_polygon(d, 400, 360));
    f.tip_radius = tip;
  }
  return h;
}

std::array<Vec2, 4> unit_dirs(const std::array<double, 4>& angles_from_top_deg) {
  // Angle from the top (toward the right positive), y down: direction (sin a, -cos a).
  std::array<Vec2, 4> u;
  for (std::size_t i = 0; i < 4; ++i) {
    const double a = angles_from_top_deg[i] * kPi / 180.0;
    u[i] = Vec2(std::sin(a), -std::cos(a));
  }
  return u;
}

Vec2 residual(const std::array<Vec2, 4>& u, const std::array<double, 4>& m) {
  Vec2 r = Vec2::Zero();
  for (std::size_t i = 0; i < 4; ++i) r += m[i] * u[i];
  return r;
}

double objective(const std::array<double, 4>& m) {
  return (m[1] - 0.5) * (m[1] - 0.5) + (m[2] - 0.5) * (m[2] - 0.5) + (m[3] - 0.5) * (m[3] - 0.5);
}

void expect_product(const GraspEvaluation& e) { EXPECT_EQ(e.Q, e.g[0] * e.g[1] * e.g[2] * e.g[3] * e.g[4]); }

}  // namespace

TEST(CircleFixture, SamplesAreVerticesAndParameterisationIsAsDocumented) {
  const Contour c = circle_contour();
  ASSERT_EQ(c.size(), 720u);
  for (double s : {0.0, 0.25, 0.5, 0.75, 1.0 / 6.0, 5.0 / 6.0, 0.123})
    EXPECT_LT((c.point_at(s) - circle_at(s)).norm(), 1e-3) << s;
  for (double s : kSym) EXPECT_LT((c.point_at(s) - circle_at(s)).norm(), 1e-9) << s;
  EXPECT_NEAR(c.max_radius(), kR, 1e-9);
  EXPECT_NEAR(c.min_radius(), kR, 1e-9);
}

// ---------------------------------------------------------------------------------
// solve_forces

TEST(SolveForces, SymmetricGraspGivesHalves) {
  // Thumb at the bottom (180 degrees from the top), index +60, middle 0, ring -60.
  const auto u = unit_dirs({180, 60, 0, -60});
  for (ForceModel model : {ForceModel::Paper, ForceModel::Relaxed}) {
    std::array<double, 4> m{};
    ASSERT_TRUE(solve_forces(u, model, 1.0, m));
    EXPECT_EQ(m[0], 1.0);
    for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(m[i], 0.5, 1e-9) << i;
    EXPECT_LT(residual(u, m).norm(), 1e-12);
  }
}

TEST(SolveForces, ForceLimit) {
  const auto u = unit_dirs({180, 60, 0, -60});
  std::array<double, 4> m{};
  for (ForceModel model : {ForceModel::Paper, ForceModel::Relaxed}) {
    EXPECT_FALSE(solve_forces(u, model, 0.49, m));
    EXPECT_EQ(m[0], 1.0);
    EXPECT_TRUE(solve_forces(u, model, 0.51, m));
  }
  // Paper model, asymmetric grasp: m1 ~ 0.643 > 0.6 is over the limit.
  const auto v = unit_dirs({180, 50, -10, -70});
  ASSERT_TRUE(solve_forces(v, ForceModel::Paper, 1.0, m));
  EXPECT_NEAR(m[1], 0.6428, 1e-3);
  EXPECT_FALSE(solve_forces(v, ForceModel::Paper, 0.6, m));
}

TEST(SolveForces, PaperModelAsymmetricEquilibrium) {
  const auto u = unit_dirs({180, 50, -10, -70});
  std::array<double, 4> m{};
  ASSERT_TRUE(solve_forces(u, ForceModel::Paper, 1.0, m));
  EXPECT_EQ(m[2], m[3]);
  EXPECT_LT(residual(u, m).norm(), 1e-12);
  // By hand: x: m1 sin50 = m2 (sin10 + sin70); y: m1 cos50 + m2 (cos10 + cos70) = 1.
  const double d = kPi / 180;
  const double k = (std::sin(10 * d) + std::sin(70 * d)) / std::sin(50 * d);
  const double m2 = 1.0 / (k * std::cos(50 * d) + std::cos(10 * d) + std::cos(70 * d));
  EXPECT_NEAR(m[2], m2, 1e-12);
  EXPECT_NEAR(m[1], k * m2, 1e-12);
}

TEST(SolveForces, TensionAndSingularAreInfeasible) {
  std::array<double, 4> m{};
  // All four on the upper half: every force has an upward-pointing reaction, no balance.
  const auto t = unit_dirs({-30, -10, 10, 30});
  EXPECT_FALSE(solve_forces(t, ForceModel::Paper, 10.0, m));
  EXPECT_FALSE(solve_forces(t, ForceModel::Relaxed, 10.0, m));
  // Paper model singular: u1 parallel to u2 + u3.
  const auto s = unit_dirs({180, 0, 30, -30});
  EXPECT_FALSE(solve_forces(s, ForceModel::Paper, 10.0, m));
  // Relaxed singular: u1, u2, u3 all parallel.
  const std::array<Vec2, 4> p = {Vec2(0, 1), Vec2(0, -1), Vec2(0, -1), Vec2(0, -1)};
  EXPECT_FALSE(solve_forces(p, ForceModel::Relaxed, 10.0, m));
}

TEST(SolveForces, RelaxedAsymmetricIsBalancedAndOptimal) {
  const auto u = unit_dirs({180, 50, -10, -70});
  std::array<double, 4> relaxed{}, paper{};
  ASSERT_TRUE(solve_forces(u, ForceModel::Relaxed, 1.0, relaxed));
  ASSERT_TRUE(solve_forces(u, ForceModel::Paper, 1.0, paper));
  EXPECT_LT(residual(u, relaxed).norm(), 1e-9);
  for (double x : relaxed) EXPECT_GE(x, 0.0);
  // The paper's solution is feasible for the relaxed problem, so it cannot do better.
  EXPECT_LE(objective(relaxed), objective(paper) + 1e-12);
  EXPECT_NE(relaxed[2], relaxed[3]);
}

TEST(SolveForces, RandomDirectionsAgainstBruteForce) {
  // For random directions compare both models with a brute-force scan of the one-parameter
  // family of balanced force sets (m3 = t, then m1, m2 from the 2x2 system).
  std::mt19937_64 gen(42);
  std::uniform_real_distribution<double> ang(0, 2 * kPi);
  const int grid = 20000;
  int feasible_paper = 0, feasible_relaxed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::array<Vec2, 4> u;
    for (auto& x : u) {
      const double a = ang(gen);
      x = Vec2(std::cos(a), std::sin(a));
    }
    const double limit = trial % 3 == 0 ? 1.0 : 1.5;
    std::array<double, 4> mp{}, mr{};
    const bool okp = solve_forces(u, ForceModel::Paper, limit, mp);
    const bool okr = solve_forces(u, ForceModel::Relaxed, limit, mr);
    if (okp) {
      ++feasible_paper;
      ASSERT_LT(residual(u, mp).norm(), 1e-9) << trial;
      ASSERT_EQ(mp[2], mp[3]);
      for (std::size_t i = 1; i < 4; ++i) ASSERT_TRUE(mp[i] >= 0 && mp[i] <= limit) << trial;
      ASSERT_TRUE(okr) << "paper feasible but relaxed not, trial " << trial;
      ASSERT_LE(objective(mr), objective(mp) + 1e-9) << trial;
    }
    if (okr) {
      ++feasible_relaxed;
      ASSERT_LT(residual(u, mr).norm(), 1e-9) << trial;
      for (std::size_t i = 1; i < 4; ++i) ASSERT_TRUE(mr[i] >= 0 && mr[i] <= limit + 1e-12) << trial;
    }
    // Brute force over t = m3 in [0, limit].
    const double a = u[1].x(), b = u[2].x(), c = u[1].y(), d = u[2].y();
    const double det = a * d - b * c;
    if (std::abs(det) < 1e-6) continue;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= grid; ++k) {
      const double t = limit * k / grid;
      const Vec2 rhs = -u[0] - t * u[3];
      const double m1 = (rhs.x() * d - b * rhs.y()) / det;
      const double m2 = (a * rhs.y() - c * rhs.x()) / det;
      if (m1 < 0 || m2 < 0 || m1 > limit || m2 > limit) continue;
      best = std::min(best, objective({1.0, m1, m2, t}));
    }
    if (std::isfinite(best)) {
      ASSERT_TRUE(okr) << "brute force found balanced forces, relaxed did not; trial " << trial;
      ASSERT_LE(objective(mr), best + 1e-12) << trial;
      ASSERT_GE(objective(mr), best - 1e-3) << trial;
    }
  }
  EXPECT_GT(feasible_paper, 5);
  EXPECT_GT(feasible_relaxed, feasible_paper);
}

// ---------------------------------------------------------------------------------
// GraspQuality on the circle

TEST(GraspQuality, SymmetricGraspOnCircleIsPerfect) {
  const GraspQuality q(circle_contour(), big_circle_hand(kSym));
  const GraspEvaluation e = q.evaluate(kSym);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((e.contacts[i] - circle_at(kSym[i])).norm(), 1e-9) << i;
    EXPECT_LT((e.inward_normals[i] + (circle_at(kSym[i]) - kC) / kR).norm(), 1e-3) << i;
    EXPECT_NEAR(e.cos_psi[i], 1.0, 1e-3);
    EXPECT_NEAR(e.range_ratio[i], 0.0, 1e-9);
  }
  EXPECT_TRUE(e.forces_feasible);
  EXPECT_EQ(e.forces[0], 1.0);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(e.forces[i], 0.5, 1e-9) << i;
  EXPECT_NEAR(e.g[0], 1.0, 1e-9);  // g1
  EXPECT_NEAR(e.g[1], 1.0, 1e-3);  // g2: radial normals
  EXPECT_NEAR(e.g[2], 1.0, 1e-3);  // g3: every contact at L = l
  EXPECT_NEAR(e.g[3], 1.0, 1e-9);  // g4: each contact at its range centre
  EXPECT_EQ(e.g[4], 1.0);          // g5
  EXPECT_NEAR(e.Q, 1.0, 2e-3);
  expect_product(e);
  EXPECT_NEAR(q(kSym), e.Q, 1e-12);
}

TEST(GraspQuality, RelaxedModelOnSymmetricGrasp) {
  QualityConfig cfg;
  cfg.force_model = "relaxed";
  const GraspQuality q(circle_contour(), big_circle_hand(kSym), cfg);
  EXPECT_EQ(q.force_model(), ForceModel::Relaxed);
  const GraspEvaluation e = q.evaluate(kSym);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NEAR(e.forces[i], 0.5, 1e-9) << i;
  EXPECT_NEAR(e.g[0], 1.0, 1e-9);
}

TEST(GraspQuality, ForceLimitMakesGraspInfeasible) {
  const Contour c = circle_contour();
  const GraspEvaluation over = GraspQuality(c, big_circle_hand(kSym, 5.0, 0.4)).evaluate(kSym);
  EXPECT_FALSE(over.forces_feasible);
  EXPECT_EQ(over.g[0], 0.0);
  EXPECT_EQ(over.Q, 0.0);
  const GraspQuality q_ok(c, big_circle_hand(kSym, 5.0, 0.6));
  EXPECT_NEAR(q_ok.evaluate(kSym).g[0], 1.0, 1e-9);
  EXPECT_EQ(GraspQuality(c, big_circle_hand(kSym, 5.0, 0.4))(kSym), 0.0);
}

TEST(GraspQuality, TensionGraspHasNoG1) {
  const GraspParams s = {0.9, 0.95, 0.0, 0.05};  // all four on the top of the circle
  const GraspQuality q(circle_contour(), big_circle_hand(s));
  const GraspEvaluation e = q.evaluate(s);
  EXPECT_FALSE(e.forces_feasible);
  EXPECT_EQ(e.g[0], 0.0);
  EXPECT_EQ(e.Q, 0.0);
  EXPECT_EQ(q(s), 0.0);
  EXPECT_EQ(e.forces, (std::array<double, 4>{1.0, 0.0, 0.0, 0.0}));
  // The other factors are still reported.
  EXPECT_NEAR(e.g[1], 1.0, 1e-3);
  EXPECT_NEAR(e.g[3], 1.0, 1e-9);
  EXPECT_EQ(e.g[4], 1.0);
}

TEST(GraspQuality, G3ByHandWithOffCentreCentroid) {
  // Same circle, centre of mass 10 px to the right: L = 110 (left point), l = 90 (right point).
  const Vec2 c(330, 240);
  const GraspQuality q(circle_contour(c), big_circle_hand(kSym));
  EXPECT_NEAR(q.contour().max_radius(), 110.0, 1e-9);
  EXPECT_NEAR(q.contour().min_radius(), 90.0, 1e-9);
  double sum = 0;
  for (double s : kSym) sum += (circle_at(s) - c).norm();
  const double eps = 1e-9;
  const double expected = (4 * 110.0 - sum + eps) / (4 * (110.0 - 90.0) + eps);
  const GraspEvaluation e = q.evaluate(kSym);
  EXPECT_NEAR(e.g[2], expected, 1e-9);
  EXPECT_GT(e.g[2], 0.3);
  EXPECT_LT(e.g[2], 0.7);
  // Contacts at the far side give g3 = 0 (clamped): four contacts at |v| = L.
  // And the eps guard: a custom eps enters the formula.
  QualityConfig cfg;
  cfg.eps = 10.0;
  const GraspQuality q2(circle_contour(c), big_circle_hand(kSym), cfg);
  EXPECT_NEAR(q2.evaluate(kSym).g[2], (4 * 110.0 - sum + 10.0) / (4 * 20.0 + 10.0), 1e-9);
  EXPECT_EQ(q2.eps(), 10.0);
}

TEST(GraspQuality, G4ByHandFromRangeCentres) {
  // Square ranges of half side 100 (extent 100 along the axes, 100 sqrt2 along diagonals).
  std::array<Vec2, 4> p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = circle_at(kSym[i]);
  const Contour c = circle_contour();
  {
    const GraspEvaluation e = GraspQuality(c, square_hand(p, 100)).evaluate(kSym);
    EXPECT_NEAR(e.g[3], 1.0, 1e-9);  // rho = 0 everywhere
  }
  const std::array<Vec2, 4> centres = {p[0] + Vec2(0, -30),   // p0 - d0 = (0, 30): rho 0.3
                                       p[1] + Vec2(-40, 0),   // (40, 0): rho 0.4
                                       p[2],                  // rho 0
                                       p[3] + Vec2(50, 50)};  // (-50, -50) on the diagonal: rho 0.5
  const GraspQuality q(c, square_hand(centres, 100));
  const GraspEvaluation e = q.evaluate(kSym);
  EXPECT_NEAR(e.range_ratio[0], 0.3, 1e-9);
  EXPECT_NEAR(e.range_ratio[1], 0.4, 1e-9);
  EXPECT_NEAR(e.range_ratio[2], 0.0, 1e-9);
  EXPECT_NEAR(e.range_ratio[3], 0.5, 1e-4);
  EXPECT_NEAR(e.g[3], (0.7 + 0.6 + 1.0 + 0.5) / 4, 1e-4);
  EXPECT_NEAR(e.g[0], 1.0, 1e-9);
  expect_product(e);
  EXPECT_NEAR(q(kSym), e.Q, 1e-12);
}

TEST(GraspQuality, G4BoundaryContactJustOutsideRange) {
  std::array<Vec2, 4> p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = circle_at(kSym[i]);
  const Contour c = circle_contour();
  // Thumb range centred 100.001 px above the thumb's contact: rho = 1.00001.
  std::array<Vec2, 4> out = p;
  out[0] = p[0] + Vec2(0, -100.001);
  const GraspQuality q_out(c, square_hand(out, 100));
  const GraspEvaluation e_out = q_out.evaluate(kSym);
  EXPECT_GT(e_out.range_ratio[0], 1.0);
  EXPECT_EQ(e_out.g[3], 0.0);
  EXPECT_EQ(e_out.Q, 0.0);
  EXPECT_EQ(q_out(kSym), 0.0);
  // 99.999 px: just inside.
  std::array<Vec2, 4> in = p;
  in[0] = p[0] + Vec2(0, -99.999);
  const GraspQuality q_in(c, square_hand(in, 100));
  const GraspEvaluation e_in = q_in.evaluate(kSym);
  EXPECT_LT(e_in.range_ratio[0], 1.0);
  EXPECT_NEAR(e_in.g[3], (3.0 + (1.0 - 0.99999)) / 4, 1e-9);
  EXPECT_GT(e_in.Q, 0.7);
  EXPECT_NEAR(q_in(kSym), e_in.Q, 1e-12);
}

TEST(GraspQuality, G5BoundaryFingertipsTouching) {
  // Ring 5 degrees from the middle finger at the top: their contacts are a chord of
  // 2 R sin(2.5 deg) ~ 8.7 px apart; the fingertips' radii sum to just over or under it.
  const GraspParams s = {0.5, 5.0 / 6.0, 0.0, 1.0 / 72.0};
  const Contour c = circle_contour();
  const double d23 = (c.point_at(s[2]) - c.point_at(s[3])).norm();
  EXPECT_NEAR(d23, 2 * kR * std::sin(2.5 * kPi / 180), 1e-9);
  for (double delta : {1e-7, -1e-7}) {
    Hand h = big_circle_hand(s, 4.0);
    h.fingers[3].tip_radius = d23 - 4.0 + delta;  // sum = d23 + delta
    const GraspQuality q(c, h);
    const GraspEvaluation e = q.evaluate(s);
    EXPECT_TRUE(e.forces_feasible);
    if (delta > 0) {
      EXPECT_EQ(e.g[4], 0.0) << "tips overlap by " << delta;
      EXPECT_EQ(e.Q, 0.0);
      EXPECT_EQ(q(s), 0.0);
    } else {
      EXPECT_EQ(e.g[4], 1.0) << "tips apart by " << -delta;
      EXPECT_GT(e.Q, 0.1);
      EXPECT_NEAR(q(s), e.Q, 1e-12);
    }
  }
}

TEST(GraspQuality, LargeFingertipsFitOnAConvexObject) {
  // A fingertip touching a convex object from outside never cuts into it, whatever its
  // radius: g5 only depends on the tips' mutual distances here. Middle and ring, 100 px
  // apart, with radii 30 + 69.9 < 100.
  const Contour c = circle_contour();
  for (double r3 : {20.0, 40.0, 69.9}) {
    Hand h = big_circle_hand(kSym, 5.0);
    h.fingers[2].tip_radius = 30.0;
    h.fingers[3].tip_radius = r3;
    const GraspQuality q(c, h);
    const GraspEvaluation e = q.evaluate(kSym);
    EXPECT_EQ(e.g[4], 1.0) << "ring tip radius " << r3;
    EXPECT_GT(e.Q, 0.99) << "ring tip radius " << r3;
    EXPECT_NEAR(q(kSym), e.Q, 1e-12);
  }
}

TEST(GraspQuality, G2ByHandOnSquare) {
  // Square of half side 50 about (320, 240), perimeter 400, one sample per px:
  // s = 0 at the top-left corner, then down the left side.
  const Contour c = Contour::from_outline(square_polygon(kC, 50), kC, 1.0, 6.0);
  ASSERT_EQ(c.size(), 400u);
  const GraspParams s = {0.375, 0.55, 0.875, 0.125};  // bottom middle, right side 20 px up, top middle, left middle
  const std::array<Vec2, 4> expect_p = {Vec2(320, 290), Vec2(370, 270), Vec2(320, 190), Vec2(270, 240)};
  const std::array<Vec2, 4> expect_in = {Vec2(0, -1), Vec2(-1, 0), Vec2(0, 1), Vec2(1, 0)};
  const GraspQuality q(c, square_hand(expect_p, 500));
  const GraspEvaluation e = q.evaluate(s);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((e.contacts[i] - expect_p[i]).norm(), 1e-9) << i;
    EXPECT_LT((e.inward_normals[i] - expect_in[i]).norm(), 1e-9) << i;
  }
  const double cos1 = 50.0 / std::sqrt(50.0 * 50.0 + 30.0 * 30.0);
  EXPECT_NEAR(e.cos_psi[0], 1.0, 1e-12);
  EXPECT_NEAR(e.cos_psi[1], cos1, 1e-12);
  EXPECT_NEAR(e.g[1], cos1, 1e-12);
  // L = corner distance 50 sqrt2, l = 50.
  EXPECT_NEAR(q.contour().max_radius(), 50 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(q.contour().min_radius(), 50.0, 1e-9);
  const double sum = 50 + std::sqrt(3400.0) + 50 + 50;
  EXPECT_NEAR(e.g[2], (4 * 50 * std::sqrt(2.0) - sum + 1e-9) / (4 * (50 * std::sqrt(2.0) - 50) + 1e-9), 1e-9);
  expect_product(e);
  EXPECT_NEAR(q(s), e.Q, 1e-12);
}

TEST(GraspQuality, G2ZeroWhenForcePullsAwayFromSurface) {
  // A U open at the top: its centre of mass lies in the gap, above the inner floor.
  const Polygon u{{0, 0}, {0, 100}, {100, 100}, {100, 0}, {80, 0}, {80, 80}, {20, 80}, {20, 0}};
  const Vec2 com = area_centroid(u);
  ASSERT_FALSE(point_in_polygon(u, com));
  const Contour c = Contour::from_outline(u, com, 1.0, 6.0);
  // Sample nearest to the inner floor's middle (50, 80), whose outward normal points up, toward c.
  std::size_t k_floor = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if ((c.points()[k] - Vec2(50, 80)).norm() < (c.points()[k_floor] - Vec2(50, 80)).norm()) k_floor = k;
  const double s_floor = static_cast<double>(k_floor) / c.size();
  const GraspParams s = {s_floor, 0.3, 0.5, 0.7};
  Hand h = square_hand({com, com, com, com}, 1000, 1.0);
  const GraspQuality q(c, h);
  const GraspEvaluation e = q.evaluate(s);
  EXPECT_LT(e.cos_psi[0], -0.99);
  EXPECT_EQ(e.g[1], 0.0);
  EXPECT_EQ(e.Q, 0.0);
  EXPECT_EQ(q(s), 0.0);
}

TEST(GraspQuality, OperatorEqualsEvaluateOnRandomGrasps) {
  const GraspQuality q(circle_contour(), Hand::for_frame(0, 0, 640, 480));
  std::mt19937_64 gen(2024);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.03);
  int nonzero = 0;
  for (int n = 0; n < 2000; ++n) {
    GraspParams s;
    for (std::size_t i = 0; i < 4; ++i) s[i] = n < 1000 ? uni(gen) : wrap01(kSym[i] + noise(gen));
    const double fast = q(s);
    const GraspEvaluation e = q.evaluate(s);
    ASSERT_NEAR(fast, e.Q, 1e-12) << n;
    ASSERT_GE(e.Q, 0.0);
    ASSERT_LE(e.Q, 1.0);
    for (double g : e.g) {
      ASSERT_GE(g, 0.0);
      ASSERT_LE(g, 1.0 + 1e-12);
    }
    expect_product(e);
    if (e.Q > 0) ++nonzero;
    // Periodic in s.
    GraspParams shifted = s;
    shifted[n % 4] += n % 2 ? 1.0 : -2.0;
    ASSERT_NEAR(q(shifted), fast, 1e-9) << n;
  }
  EXPECT_GT(nonzero, 200) << "too few feasible grasps to exercise the comparison";
}

TEST(GraspQuality, BatchedFitnessIsTheScalarFitnessToTheBit) {
  // fitness_batch (eight or four grasps per step where the processor allows, on each path
  // it has) against one fitness() call per grasp: the same doubles and the same
  // force-closure flags, with and without the force-closure requirement and in both force
  // models; grasps near the symmetric one (most feasible), uniform ones (most not), values
  // just below 1 (s n rounding up to n), exact sample positions, and groups holding a gene
  // outside [0, 1) or not finite; batches of every length up to 19 (the eight-, four- and
  // one-grasp steps and their mixes).
  std::mt19937_64 gen(77);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<GraspParams> s;
  const double below1 = std::nextafter(1.0, 0.0);
  for (int n = 0; n < 3003; ++n) {
    GraspParams x;
    for (std::size_t i = 0; i < 4; ++i) x[i] = n % 3 ? wrap01(kSym[i] + noise(gen)) : uni(gen);
    if (n % 97 == 5) x[n % 4] = below1;
    if (n % 89 == 7) x[n % 4] = static_cast<double>(n % 720) / 720.0;
    if (n % 101 == 3) x[n % 4] += 1.25;
    if (n % 211 == 9) x[n % 4] = std::numeric_limits<double>::quiet_NaN();
    s.push_back(x);
  }
  std::vector<std::size_t> lengths = {s.size()};
  for (std::size_t n = 1; n < 20; ++n) lengths.push_back(n);
  test::for_each_simd_path([&](SimdPath) {
    for (const bool fc_required : {true, false})
      for (const char* model : {"paper", "relaxed"}) {
        QualityConfig cfg;
        cfg.require_force_closure = fc_required;
        cfg.force_model = model;
        const GraspQuality q(circle_contour(Vec2(322, 237)), Hand::for_frame(0, 0, 640, 480), cfg);
        for (const std::size_t n : lengths) {
          std::vector<double> f(n, -1.0);
          std::vector<unsigned char> fc(n, 2);
          q.fitness_batch(s.data(), n, f.data(), fc.data());
          int positive = 0, closure = 0;
          for (std::size_t j = 0; j < n; ++j) {
            bool want_fc = true;
            const double want = q.fitness(s[j], &want_fc);
            ASSERT_EQ(std::memcmp(&f[j], &want, sizeof want), 0)
                << model << " fc " << fc_required << " grasp " << j << ": " << f[j] << " vs " << want;
            ASSERT_EQ(fc[j], want_fc ? 1 : 0) << model << " grasp " << j;
            positive += want > 0.0;
            closure += want_fc;
          }
          if (n == s.size()) {
            EXPECT_GT(positive, 1000) << "too few feasible grasps to exercise the comparison";
            if (fc_required) {
              EXPECT_GT(closure, 500);
            }
          }
        }
      }
  });
}

TEST(GraspQuality, NonFiniteSIsNoGrasp) {
  // A NaN gene (e.g. from a script) is not a grasp: Q = 0 from both entry points (or an
  // InputError), never NaN.
  const GraspQuality q(circle_contour(), big_circle_hand(kSym));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const GraspParams& s :
       {GraspParams{nan, kSym[1], kSym[2], kSym[3]}, GraspParams{kSym[0], kSym[1], inf, kSym[3]}}) {
    EXPECT_EQ(q(s), 0.0);
    try {
      const GraspEvaluation e = q.evaluate(s);
      EXPECT_EQ(e.Q, 0.0) << "evaluate() gives Q = " << e.Q << " where operator() gives 0";
    } catch (const InputError&) {
    }
  }
}

TEST(GraspQuality, EvaluateWrapsS) {
  const GraspQuality q(circle_contour(), big_circle_hand(kSym));
  const GraspEvaluation e = q.evaluate({1.5, 5.0 / 6.0 - 1.0, 2.0, 1.0 / 6.0 + 3.0});
  EXPECT_NEAR(e.s[0], 0.5, 1e-12);
  EXPECT_NEAR(e.s[1], 5.0 / 6.0, 1e-12);
  EXPECT_EQ(e.s[2], 0.0);
  EXPECT_NEAR(e.s[3], 1.0 / 6.0, 1e-12);
  for (double s : e.s) {
    EXPECT_GE(s, 0.0);
    EXPECT_LT(s, 1.0);
  }
  EXPECT_NEAR(e.Q, q.evaluate(kSym).Q, 1e-9);
}

TEST(GraspQuality, SamplesInRange) {
  const Hand h = Hand::for_frame(0, 0, 640, 480);
  const GraspQuality q(circle_contour(), h);
  for (int f = 0; f < 4; ++f) {
    std::vector<int> expect;
    for (std::size_t k = 0; k < q.contour().size(); ++k)
      if (h.fingers[static_cast<std::size_t>(f)].range.contains(q.contour().points()[k]))
        expect.push_back(static_cast<int>(k));
    EXPECT_EQ(q.samples_in_range(f), expect) << f;
    EXPECT_FALSE(expect.empty()) << f;
  }
}

TEST(GraspQuality, RejectsUnknownForceModel) {
  QualityConfig cfg;
  cfg.force_model = "pseudo";
  VG_EXPECT_THROW_MSG(GraspQuality(circle_contour(), big_circle_hand(kSym), cfg), ConfigError, "quality.force_model");
}
