// Force closure: the planar Ferrari-Canny epsilon on analytic cases (symmetric two- and
// four-finger grasps on a circle and a square, with and without friction), its invariances,
// and its use by the quality (fitness, force_closure) and the exhaustive reference.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

#include "../test_support.h"
#include "core/errors.h"
#include "grasp/epsilon.h"
#include "grasp/exhaustive.h"
#include "grasp/quality.h"
#include "hand/hand_model.h"

using namespace vgrasp;

namespace {

/// k contacts at angles 2 pi j / k on a circle of radius R about c (inward normals).
double circle_eps(int k, double R, double mu, double rho, double phase = 0.0) {
  Vec2 p[4], n[4];
  const Vec2 c(3.0, -2.0);
  for (int j = 0; j < k; ++j) {
    const double a = phase + 2.0 * M_PI * j / k;
    const Vec2 d(std::cos(a), std::sin(a));
    p[j] = c + R * d;
    n[j] = -d;
  }
  return ferrari_canny_epsilon(p, n, static_cast<std::size_t>(k), c, mu, rho);
}

/// 2 x-symmetric grasp: c = mu R / rho is the torque an edge force gives; the four wrenches
/// (-1, +-mu, +-c), (1, +-mu, -+c) form a tetrahedron about the origin whose faces all lie at
/// mu c / sqrt(mu^2 c^2 + c^2 + mu^2).
double two_finger(double mu, double c) { return mu * c / std::sqrt(mu * mu * c * c + c * c + mu * mu); }

}  // namespace

TEST(Epsilon, FrictionlessSymmetricGraspsAreNotForceClosure) {
  // Every normal passes through the centre: no torque can be resisted.
  EXPECT_EQ(circle_eps(2, 10, 0.0, 10), 0.0);
  EXPECT_EQ(circle_eps(4, 10, 0.0, 10), 0.0);
  // Square of side 2a, contacts at the side midpoints.
  const double a = 5;
  const Vec2 p[4] = {{a, 0}, {0, a}, {-a, 0}, {0, -a}}, n[4] = {{-1, 0}, {0, -1}, {1, 0}, {0, 1}};
  EXPECT_EQ(ferrari_canny_epsilon(p, n, 4, Vec2(0, 0), 0.0, a * std::sqrt(2.0)), 0.0);
  EXPECT_EQ(ferrari_canny_epsilon(p, n, 2, Vec2(0, 0), 0.0, a * std::sqrt(2.0)), 0.0);
}

TEST(Epsilon, TwoFingersWithFrictionMatchTheClosedForm) {
  for (double mu : {0.2, 0.5, 1.0}) {
    // Circle: rho = R, so c = mu.
    EXPECT_NEAR(circle_eps(2, 10, mu, 10), two_finger(mu, mu), 1e-12) << mu;
    EXPECT_NEAR(circle_eps(2, 37, mu, 37, 0.7), two_finger(mu, mu), 1e-12) << mu;  // any size, any angle
    // Square of side 2a, opposite side midpoints; rho = a sqrt 2 (the corners), c = mu / sqrt 2.
    const double a = 4;
    const Vec2 p[2] = {{a, 0}, {-a, 0}}, n[2] = {{-1, 0}, {1, 0}};
    EXPECT_NEAR(ferrari_canny_epsilon(p, n, 2, Vec2(0, 0), mu, a * std::sqrt(2.0)), two_finger(mu, mu / std::sqrt(2.0)),
                1e-12);
  }
  EXPECT_NEAR(circle_eps(2, 10, 0.5, 10), 1.0 / 3.0, 1e-12);
}

TEST(Epsilon, FourFingersWithFrictionMatchTheClosedForm) {
  // Four contacts 90 degrees apart: the 8 wrenches lie on the planes tau = +-mu R / rho, which
  // bound the hull (its side faces lie farther for mu <= 1), so epsilon = mu R / rho.
  for (double mu : {0.2, 0.5, 1.0}) {
    EXPECT_NEAR(circle_eps(4, 10, mu, 10), mu, 1e-12) << mu;
    const double a = 6;
    const Vec2 p[4] = {{a, 0}, {0, a}, {-a, 0}, {0, -a}}, n[4] = {{-1, 0}, {0, -1}, {1, 0}, {0, 1}};
    EXPECT_NEAR(ferrari_canny_epsilon(p, n, 4, Vec2(0, 0), mu, a * std::sqrt(2.0)), mu / std::sqrt(2.0), 1e-12) << mu;
  }
}

TEST(Epsilon, ContactsOnOneSideAreNotForceClosure) {
  // Two contacts on the same side of a circle, and a single contact.
  const Vec2 p[2] = {{10, 0}, {0, 10}}, n[2] = {{-1, 0}, {0, -1}};
  EXPECT_EQ(ferrari_canny_epsilon(p, n, 2, Vec2(0, 0), 0.5, 10), 0.0);
  EXPECT_EQ(ferrari_canny_epsilon(p, n, 1, Vec2(0, 0), 0.5, 10), 0.0);
  // Antipodal contacts whose normals are tilted outside the cone: the line between the
  // contacts leaves the cones (mu = 0.1 is about 5.7 degrees; tilt 20 degrees).
  const double t = 20 * M_PI / 180;
  const Vec2 q[2] = {{10, 0}, {-10, 0}}, m[2] = {{-std::cos(t), std::sin(t)}, {std::cos(t), std::sin(t)}};
  EXPECT_EQ(ferrari_canny_epsilon(q, m, 2, Vec2(0, 0), 0.1, 10), 0.0);
  EXPECT_GT(ferrari_canny_epsilon(q, m, 2, Vec2(0, 0), 0.5, 10), 0.0);  // inside a wider cone
}

TEST(Epsilon, GrowsWithFrictionAndIgnoresNormalLength) {
  double last = 0;
  for (double mu : {0.1, 0.3, 0.6, 0.9}) {
    const double e = circle_eps(3, 10, mu, 10);
    EXPECT_GT(e, last);
    last = e;
  }
  const Vec2 p[2] = {{10, 0}, {-10, 0}}, n1[2] = {{-1, 0}, {1, 0}}, n2[2] = {{-7, 0}, {0.1, 0}};
  EXPECT_DOUBLE_EQ(ferrari_canny_epsilon(p, n1, 2, Vec2(0, 0), 0.5, 10),
                   ferrari_canny_epsilon(p, n2, 2, Vec2(0, 0), 0.5, 10));
}

TEST(Epsilon, TheClosureTestAgreesWithEpsilonOnRandomGrasps) {
  // is_force_closure decides epsilon > 0 by another route (planes through the origin and
  // two wrenches, not supporting planes through three): on random grasps of 1-4 contacts,
  // near an inward-normal grasp on a circle or anywhere, frictionless and with friction,
  // the two agree, and both kinds of answer occur often; on each SIMD path the processor
  // has (the plane test four planes at a time with AVX2).
  test::for_each_simd_path([](SimdPath) {
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    int yes = 0, no = 0, disagree = 0;
    for (int trial = 0; trial < 200000; ++trial) {
      const std::size_t k = 1 + static_cast<std::size_t>(trial % 4);
      const double mu = std::array<double, 4>{0.0, 0.2, 0.5, 1.0}[static_cast<std::size_t>(trial / 4 % 4)];
      const bool wild = trial % 16 >= 12;
      Vec2 p[4], n[4];
      for (std::size_t i = 0; i < k; ++i) {
        const double a = 2 * M_PI * U(gen);
        p[i] = Vec2(std::cos(a), std::sin(a)) * (wild ? 20 * U(gen) : 10.0);
        const double b = wild ? 2 * M_PI * U(gen) : a + M_PI + (U(gen) - 0.5) * 1.5;
        n[i] = Vec2(std::cos(b), std::sin(b)) * (0.5 + U(gen));
      }
      const Vec2 c(U(gen) - 0.5, U(gen) - 0.5);
      const double rho = 5 + 10 * U(gen);
      const double e = ferrari_canny_epsilon(p, n, k, c, mu, rho);
      const bool fc = is_force_closure(p, n, k, c, mu, rho);
      if (fc != (e > 0.0)) ++disagree;
      (fc ? yes : no) += 1;
    }
    EXPECT_EQ(disagree, 0);
    EXPECT_GT(yes, 20000);
    EXPECT_GT(no, 20000);
  });
  // The analytic cases: the symmetric frictionless grasps are not, with friction they are.
  const double a = 5;
  const Vec2 p[4] = {{a, 0}, {0, a}, {-a, 0}, {0, -a}}, n[4] = {{-1, 0}, {0, -1}, {1, 0}, {0, 1}};
  EXPECT_FALSE(is_force_closure(p, n, 4, Vec2(0, 0), 0.0, a));
  EXPECT_TRUE(is_force_closure(p, n, 4, Vec2(0, 0), 0.5, a));
  const Vec2 pa[2] = {p[0], p[2]}, na[2] = {n[0], n[2]};  // antipodal
  EXPECT_TRUE(is_force_closure(pa, na, 2, Vec2(0, 0), 0.5, a));
  EXPECT_FALSE(is_force_closure(pa, na, 2, Vec2(0, 0), 0.0, a));
  EXPECT_FALSE(is_force_closure(p, n, 2, Vec2(0, 0), 0.5, a));  // two contacts 90 degrees apart
  const Vec2 z[2] = {{0, 0}, {1, 0}};
  EXPECT_FALSE(is_force_closure(p, z, 2, Vec2(0, 0), 0.5, a));  // a zero normal: no contact force
  EXPECT_THROW(is_force_closure(p, n, 2, Vec2(0, 0), -1.0, a), InputError);
}

TEST(Epsilon, RejectsBadParameters) {
  const Vec2 p[2] = {{10, 0}, {-10, 0}}, n[2] = {{-1, 0}, {1, 0}};
  EXPECT_THROW(ferrari_canny_epsilon(p, n, 2, Vec2(0, 0), -0.1, 10), InputError);
  EXPECT_THROW(ferrari_canny_epsilon(p, n, 2, Vec2(0, 0), 0.5, 0), InputError);
  EXPECT_THROW(ferrari_canny_epsilon(p, n, 5, Vec2(0, 0), 0.5, 1), InputError);
  const Vec2 z[2] = {{0, 0}, {1, 0}};
  EXPECT_EQ(ferrari_canny_epsilon(p, z, 2, Vec2(0, 0), 0.5, 10), 0.0);  // a zero normal: no contact force
}

TEST(Epsilon, QualityReportsItAndItsForceClosureTestAgrees) {
  const Vec2 c(320, 240);
  QualityConfig cfg;
  cfg.friction = 0.5;
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480), cfg);
  // The fast force-closure test (interior equilibrium, else the exact epsilon) agrees with
  // epsilon > 0 on every grasp with Q > 0 of a coarse grid.
  int tested = 0, closure = 0;
  const int N = 24;
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b)
      for (int d = 0; d < N; d += 2)
        for (int e = 0; e < N; e += 2) {
          const GraspParams s = {a / double(N), b / double(N), d / double(N), e / double(N)};
          const GraspEvaluation ev = q.evaluate(s);
          if (!(ev.Q > 0)) continue;
          ++tested;
          const bool fc = q.force_closure(s);
          EXPECT_EQ(fc, ev.epsilon > 0) << a << " " << b << " " << d << " " << e;
          EXPECT_DOUBLE_EQ(q.epsilon(s), ev.epsilon);
          bool ffc = false;
          const double f = q.fitness(s, &ffc);
          EXPECT_EQ(ffc, fc);
          EXPECT_DOUBLE_EQ(f, fc ? ev.Q : GraspQuality::kNonClosurePenalty * ev.Q);
          closure += fc;
        }
  EXPECT_GT(tested, 50);
  EXPECT_GT(closure, 0);
  // Without the requirement the objective is Q itself, to the bit.
  QualityConfig off = cfg;
  off.require_force_closure = false;
  const GraspQuality q2(q.contour(), q.hand(), off);
  const GraspParams s = {0.25, 0.875, 0.75, 0.625};
  EXPECT_EQ(q2.fitness(s), q2(s));
}

TEST(Epsilon, ExhaustiveUnderTheRequirementReturnsForceClosureWhenOneExists) {
  const Vec2 c(320, 240);
  QualityConfig cfg;
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480), cfg);
  const ExhaustiveResult plain = exhaustive_search(q, 32), fc = exhaustive_search(q, 32, true);
  EXPECT_TRUE(fc.force_closure);
  EXPECT_GT(q.evaluate(fc.best_s).epsilon, 0.0);
  EXPECT_LE(fc.best_q, plain.best_q);
  // Frictionless on a circle the normals pass (up to the contour's sampling) through the
  // centre: what force closure remains is the sampling's, with an epsilon far below the
  // frictional one; the answer is force closure or, failing that, the best Q of all.
  cfg.friction = 0.0;
  const GraspQuality q0(q.contour(), q.hand(), cfg);
  const ExhaustiveResult none = exhaustive_search(q0, 32, true);
  if (none.force_closure) {
    EXPECT_LT(q0.evaluate(none.best_s).epsilon, 0.01 * q.evaluate(fc.best_s).epsilon);
  } else {
    EXPECT_DOUBLE_EQ(none.best_q, exhaustive_search(q0, 32).best_q);
  }
}
