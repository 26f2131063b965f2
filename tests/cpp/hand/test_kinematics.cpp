// Hand kinematics: forward/inverse kinematics in the tip plane, the ranges derived from
// the joint limits (against sampled joint space and against FingerRange), continuity of
// the inverse kinematics, clamping, and the default hand's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../test_support.h"
#include "core/errors.h"
#include "hand/hand_model.h"
#include "hand/kinematics.h"

using namespace vgrasp;
using vgrasp::test::kPi;

namespace {

// One hand for the whole file (construction scans each finger's reach).
const HandKinematics& hand() {
  static const HandKinematics k;
  return k;
}

// A point uniformly distributed over the annular sector, optionally shrunk by `inset` mm
// radially (the angular span is left alone; callers filter on range_margin when needed).
Vec2 sample_in_sector(const FingerKinematics& k, std::mt19937& rng, double inset = 0.0) {
  const FingerGeometry& g = k.geometry();
  const double r0 = k.r_min() + inset, r1 = k.r_max() - inset;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = std::sqrt(r0 * r0 + (r1 * r1 - r0 * r0) * u(rng));
  const double phi = g.heading_rad + g.q_min[0] + (g.q_max[0] - g.q_min[0]) * u(rng);
  return g.base_mm + r * Vec2(std::cos(phi), std::sin(phi));
}

// A point uniformly distributed over a box 25 mm larger than the range on every side.
Vec2 sample_around(const FingerKinematics& k, std::mt19937& rng) {
  const Box b = bounding_box(k.range_polygon());
  std::uniform_real_distribution<double> ux(b.x0 - 25, b.x1 + 25), uy(b.y0 - 25, b.y1 + 25);
  return Vec2(ux(rng), uy(rng));
}

bool within_limits(const FingerGeometry& g, const JointVec& q) {
  for (std::size_t k = 0; k < 4; ++k)
    if (q[k] < g.q_min[k] || q[k] > g.q_max[k]) return false;
  return true;
}

FingerGeometry default_finger(int i) { return default_hand_geometry().fingers[static_cast<std::size_t>(i)]; }

}  // namespace

TEST(FingerKinematics, ForwardFollowsTheHeaderFormula) {
  const FingerKinematics& k = hand().finger(1);
  const FingerGeometry& g = k.geometry();
  const double L = g.link_mm[0] + g.link_mm[1] + g.link_mm[2];
  const double h = hand().geometry().base_height_mm;
  const Vec2 dir(std::cos(g.heading_rad), std::sin(g.heading_rad));
  // Straight and horizontal along the heading, at the base's height.
  Eigen::Vector3d t = k.forward({0, 0, 0, 0});
  EXPECT_NEAR((t.head<2>() - (g.base_mm + L * dir)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.z(), h, 1e-9);
  // Pointing straight down: below the base.
  t = k.forward({0.3, kPi / 2, 0, 0});
  EXPECT_NEAR((t.head<2>() - g.base_mm).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.z(), h - L, 1e-9);
  // A general posture against the formula written out.
  const JointVec q{0.2, 0.3, 0.5, 0.7};
  const double a1 = q[1], a2 = a1 + q[2], a3 = a2 + q[3];
  const double r = g.link_mm[0] * std::cos(a1) + g.link_mm[1] * std::cos(a2) + g.link_mm[2] * std::cos(a3);
  const double z = h - (g.link_mm[0] * std::sin(a1) + g.link_mm[1] * std::sin(a2) + g.link_mm[2] * std::sin(a3));
  const Vec2 d2(std::cos(g.heading_rad + q[0]), std::sin(g.heading_rad + q[0]));
  t = k.forward(q);
  EXPECT_NEAR((t.head<2>() - (g.base_mm + r * d2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(t.z(), z, 1e-9);
}

TEST(FingerKinematics, ReachMatchesTheClosedForms) {
  // The default limits make the extremes simple postures: the straight finger reaches
  // sqrt(L^2 - h^2); the fully flexed PIP and DIP bring the tip nearest, at distance rho
  // from the MCP, so r_min = sqrt(rho^2 - h^2).
  const double h = hand().geometry().base_height_mm;
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const FingerGeometry& g = k.geometry();
    const double L = g.link_mm[0] + g.link_mm[1] + g.link_mm[2];
    const double q2 = g.q_max[2], q3 = g.q_max[3];
    const double vx = g.link_mm[0] + g.link_mm[1] * std::cos(q2) + g.link_mm[2] * std::cos(q2 + q3);
    const double vy = g.link_mm[1] * std::sin(q2) + g.link_mm[2] * std::sin(q2 + q3);
    EXPECT_NEAR(k.r_max(), std::sqrt(L * L - h * h), 1e-9) << g.name;
    EXPECT_NEAR(k.r_min(), std::sqrt(vx * vx + vy * vy - h * h), 1e-9) << g.name;
  }
}

TEST(FingerKinematics, RoundTripOverEachRange) {
  std::mt19937 rng(11);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
      const Vec2 p = sample_in_sector(k, rng);
      JointVec q{};
      ASSERT_TRUE(k.inverse(p, q)) << k.geometry().name << " at " << p.transpose() << ", margin " << k.range_margin(p);
      ASSERT_TRUE(within_limits(k.geometry(), q)) << k.geometry().name << " at " << p.transpose();
      ASSERT_GE(q[3], 0.0);  // one elbow branch throughout: the DIP never hyperextends
      const Eigen::Vector3d t = k.forward(q);
      worst = std::max({worst, (t.head<2>() - p).norm(), std::abs(t.z())});
    }
    EXPECT_LT(worst, 1e-6) << k.geometry().name;
  }
}

// The table reference's height correction: the same point a few millimetres above or below
// the tip plane, where the joints reach it; never a wrong posture.
TEST(FingerKinematics, InverseAtAHeightPutsTheTipThere) {
  std::mt19937 rng(12);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    int solved = 0, tried = 0;
    for (int i = 0; i < 500; ++i) {
      const Vec2 p = sample_in_sector(k, rng, 3.0);
      for (double z : {-4.0, -1.5, 2.5, 5.0}) {
        ++tried;
        JointVec q{};
        if (!k.inverse(p, z, q)) continue;
        ++solved;
        ASSERT_TRUE(within_limits(k.geometry(), q)) << k.geometry().name;
        const Eigen::Vector3d t = k.forward(q);
        ASSERT_LT((t.head<2>() - p).norm(), 1e-6) << k.geometry().name << " z " << z;
        ASSERT_NEAR(t.z(), z, 1e-6) << k.geometry().name;
      }
    }
    EXPECT_GT(solved, 0.9 * tried) << k.geometry().name;  // 3 mm inside the range: nearly all reachable
  }
  JointVec q{1, 2, 3, 4};
  const FingerKinematics& k = hand().finger(0);
  EXPECT_FALSE(k.inverse(k.range_centre(), std::nan(""), q));
  EXPECT_FALSE(k.inverse(k.range_centre(), 60.0, q));  // above the base
  EXPECT_EQ(q, (JointVec{1, 2, 3, 4}));
  JointVec a{}, b{};
  ASSERT_TRUE(k.inverse(k.range_centre(), a));
  ASSERT_TRUE(k.inverse(k.range_centre(), 0.0, b));
  EXPECT_EQ(a, b);
}

TEST(FingerKinematics, RoundTripOnTheBoundary) {
  // Vertices of the polygon lie on the sector's boundary; clamp_to_range's output too.
  std::mt19937 rng(12);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    std::vector<Vec2> pts = k.range_polygon();
    for (int i = 0; i < 500; ++i) pts.push_back(k.clamp_to_range(sample_around(k, rng)));
    for (const Vec2& p : pts) {
      JointVec q{};
      ASSERT_TRUE(k.inverse(p, q)) << k.geometry().name << " at " << p.transpose() << ", margin " << k.range_margin(p);
      ASSERT_TRUE(within_limits(k.geometry(), q));
      const Eigen::Vector3d t = k.forward(q);
      EXPECT_LT((t.head<2>() - p).norm(), 1e-6);
      EXPECT_LT(std::abs(t.z()), 1e-6);
    }
  }
}

// Every fingertip that joint space puts in the tip plane lies in the range (margin > -0.5).
void expect_joint_space_inside_range(const FingerKinematics& k, double h, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const FingerGeometry& g = k.geometry();
  const auto draw = [&](std::size_t j) { return g.q_min[j] + (g.q_max[j] - g.q_min[j]) * u(rng); };
  // Uniform joint samples whose tips happen to lie near the tip plane.
  int kept = 0;
  for (int i = 0; i < 100000; ++i) {
    const JointVec q{draw(0), draw(1), draw(2), draw(3)};
    const Eigen::Vector3d t = k.forward(q);
    if (std::abs(t.z()) >= 0.3) continue;
    ++kept;
    ASSERT_GT(k.range_margin(t.head<2>()), -0.5)
        << g.name << " q " << q[0] << " " << q[1] << " " << q[2] << " " << q[3];
  }
  EXPECT_GT(kept, 150) << g.name;
  // Exactly in the plane: sample q0, q2, q3 (hyperextension included) and solve q1 on both
  // branches (tip in front of or behind the vertical through joint 1).
  int exact = 0;
  for (int i = 0; i < 20000; ++i) {
    const double q0 = draw(0), q2 = draw(2), q3 = draw(3);
    const double vx = g.link_mm[0] + g.link_mm[1] * std::cos(q2) + g.link_mm[2] * std::cos(q2 + q3);
    const double vy = g.link_mm[1] * std::sin(q2) + g.link_mm[2] * std::sin(q2 + q3);
    const double rho = std::hypot(vx, vy), beta = std::atan2(vy, vx);
    if (rho < h) continue;
    const double s = std::asin(h / rho);
    for (double q1 : {s - beta, kPi - s - beta}) {
      if (q1 < g.q_min[1] || q1 > g.q_max[1]) continue;
      ++exact;
      const Eigen::Vector3d t = k.forward({q0, q1, q2, q3});
      ASSERT_NEAR(t.z(), 0.0, 1e-9);
      ASSERT_GT(k.range_margin(t.head<2>()), -0.5) << g.name << " q " << q0 << " " << q1 << " " << q2 << " " << q3;
    }
  }
  EXPECT_GT(exact, 1000) << g.name;
}

// Points well inside the range are reachable (round trip exact, within limits); points
// well outside are not, and leave q untouched.
void expect_margin_decides_inverse(const FingerKinematics& k, std::mt19937& rng) {
  int inside = 0, outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 p = sample_around(k, rng);
    const double m = k.range_margin(p);
    JointVec q{9, 9, 9, 9};
    const bool ok = k.inverse(p, q);
    if (m > 0.5) {
      ++inside;
      ASSERT_TRUE(ok) << k.geometry().name << " at " << p.transpose() << ", margin " << m;
      EXPECT_TRUE(within_limits(k.geometry(), q));
      EXPECT_LT((k.forward(q) - Eigen::Vector3d(p.x(), p.y(), 0)).norm(), 1e-6);
    } else if (m < -0.5) {
      ++outside;
      EXPECT_FALSE(ok) << k.geometry().name << " at " << p.transpose() << ", margin " << m;
      EXPECT_EQ(q[0], 9.0);  // untouched
    }
  }
  EXPECT_GT(inside, 300);
  EXPECT_GT(outside, 300);
}

TEST(FingerKinematics, RangeContainsEveryTipOfSampledJointSpace) {
  std::mt19937 rng(13);
  for (int f = 0; f < 4; ++f) expect_joint_space_inside_range(hand().finger(f), hand().geometry().base_height_mm, rng);
}

TEST(FingerKinematics, MarginDecidesInverseKinematics) {
  std::mt19937 rng(14);
  for (int f = 0; f < 4; ++f) expect_margin_decides_inverse(hand().finger(f), rng);
}

TEST(FingerKinematics, OtherGeometriesGetConsistentRanges) {
  // Not the default numbers: shorter proximal link, other limits and base height, a
  // comfortable posture off the heading. The range is found numerically; it must still
  // agree with joint space and the inverse kinematics.
  const double h = 45.0;
  FingerGeometry g;
  g.name = "test";
  g.base_mm = Vec2(10, -5);
  g.heading_rad = 0.4;
  g.link_mm = {50, 40, 30};
  g.q_min = {-0.3, -0.15, -0.15, -0.15};
  g.q_max = {0.5, 0.8, 1.5, 1.3};
  // Comfort: q0 = 0.2, q2 = 0.7, q3 = 0.6, q1 solved so the tip lies on the tip plane.
  const double q2 = 0.7, q3 = 0.6;
  const double vx = 50 + 40 * std::cos(q2) + 30 * std::cos(q2 + q3), vy = 40 * std::sin(q2) + 30 * std::sin(q2 + q3);
  g.q_comfort = {0.2, std::asin(h / std::hypot(vx, vy)) - std::atan2(vy, vx), q2, q3};
  const double r_c = std::sqrt(vx * vx + vy * vy - h * h);  // comfortable reach
  g.start_mm = g.base_mm + (r_c - 10) * Vec2(std::cos(0.6), std::sin(0.6));
  FingerKinematics k;
  ASSERT_NO_THROW(k = FingerKinematics(g, h));
  EXPECT_GT(k.r_min(), 5.0);
  EXPECT_LT(k.r_min(), r_c - 10);
  EXPECT_LT(k.r_max(), std::sqrt(120.0 * 120.0 - h * h) + 1e-9);
  EXPECT_NEAR((k.range_centre() - g.base_mm).norm(), r_c, 1e-9);
  JointVec q{};
  ASSERT_TRUE(k.inverse(k.range_centre(), q));
  for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(q[j], g.q_comfort[j], 1e-6);
  ASSERT_NO_THROW(FingerRange(k.range_centre(), k.range_polygon()));
  std::mt19937 rng(21);
  expect_joint_space_inside_range(k, h, rng);
  expect_margin_decides_inverse(k, rng);
}

TEST(FingerKinematics, InverseRejectsOutOfRangeTargets) {
  const FingerKinematics& k = hand().finger(0);
  const FingerGeometry& g = k.geometry();
  JointVec q{1, 2, 3, 4};
  EXPECT_FALSE(k.inverse(g.base_mm, q));                 // below the base: r = 0
  EXPECT_FALSE(k.inverse(g.base_mm + Vec2(0, 200), q));  // out of reach
  EXPECT_FALSE(k.inverse(g.base_mm + Vec2(60, 0), q));   // abduction beyond its limit
  EXPECT_FALSE(k.inverse(Vec2(std::nan(""), 0), q));
  EXPECT_EQ(q, (JointVec{1, 2, 3, 4}));
}

TEST(FingerKinematics, CentreIsTheComfortablePosture) {
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const FingerGeometry& g = k.geometry();
    const Eigen::Vector3d t = k.forward(g.q_comfort);
    EXPECT_NEAR(t.z(), 0.0, 1e-9) << g.name;
    EXPECT_NEAR((t.head<2>() - k.range_centre()).norm(), 0.0, 1e-12);
    JointVec q{};
    ASSERT_TRUE(k.inverse(k.range_centre(), q));
    for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(q[j], g.q_comfort[j], 1e-6) << g.name << " joint " << j;
    EXPECT_GT(k.range_margin(k.range_centre()), 20.0) << g.name;
    EXPECT_GE(k.range_margin(g.start_mm), 5.0) << g.name;
    JointVec qs{};
    EXPECT_TRUE(k.inverse(g.start_mm, qs)) << g.name;
  }
}

TEST(FingerKinematics, DistalLinkStandsUprightWhereTheChainAllows) {
  // A distal link leaning in (q1 + q2 + q3 > 90 degrees) puts the distal joint over the
  // object its fingertip touches, where a tall object's edge meets the link. From about
  // 68 mm out the chain can stand it upright, and the inverse kinematics then does (it
  // leans out by up to 10 degrees); nearer the base it leans in as little as about the
  // limits allow (at 60 mm the chain's least lean is about 102 degrees).
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const FingerGeometry& g = k.geometry();
    for (double q0 : {-0.3, 0.0, 0.3}) {
      const Vec2 dir(std::cos(g.heading_rad + q0), std::sin(g.heading_rad + q0));
      for (double r = 72.0; r <= k.r_max() - 2.0; r += 2.0) {
        JointVec q{};
        ASSERT_TRUE(k.inverse(g.base_mm + r * dir, q)) << g.name << " r " << r;
        const double lean_deg = (q[1] + q[2] + q[3]) * 180.0 / kPi;
        EXPECT_LE(lean_deg, 90.5) << g.name << " r " << r << " q0 " << q0;
      }
      JointVec q{};
      ASSERT_TRUE(k.inverse(g.base_mm + 60.0 * dir, q)) << g.name;
      EXPECT_LT((q[1] + q[2] + q[3]) * 180.0 / kPi, 106.0) << g.name << " at 60 mm";
    }
  }
}

TEST(FingerKinematics, DefaultLayoutMatchesThePlannersHand) {
  const HandGeometry& hg = hand().geometry();
  EXPECT_DOUBLE_EQ(hg.tip_radius_mm, 6.0);
  EXPECT_DOUBLE_EQ(hg.tip_plane_height_mm, 12.0);
  EXPECT_DOUBLE_EQ(hg.base_height_mm, 50.0);
  // The planner's default ranges (Hand::for_frame) for the nominal 640x480 camera at
  // 4 px/mm, centred on the hand: starts and centres in millimetres.
  const Hand planner = Hand::for_frame(0, 0, 640, 480);
  const auto to_mm = [](const Vec2& px) { return Vec2((px.x() - 320) / 4.0, (px.y() - 240) / 4.0); };
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const FingerGeometry& g = k.geometry();
    const Finger& pf = planner.fingers[static_cast<std::size_t>(f)];
    EXPECT_EQ(g.name, pf.name);
    EXPECT_LT((g.start_mm - to_mm(pf.start)).norm(), 3.0) << g.name;
    EXPECT_LT((k.range_centre() - to_mm(pf.range.centre())).norm(), 8.0) << g.name;
    // The base lies outward behind the start, the heading points inward.
    const Vec2 heading(std::cos(g.heading_rad), std::sin(g.heading_rad));
    EXPECT_GT(g.base_mm.norm(), g.start_mm.norm() + 15) << g.name;
    EXPECT_GT(heading.dot(-g.base_mm.normalized()), std::cos(10 * kPi / 180)) << g.name;
    // Clearly away from the point below the base.
    EXPECT_GT(k.r_min(), 10.0) << g.name;
    EXPECT_LT(k.range_margin(g.base_mm), -10.0) << g.name;
    // From the start inward to 20 mm past the centre, inside.
    const Vec2 dir = (k.range_centre() - g.start_mm).normalized();
    const double len = (k.range_centre() - g.start_mm).norm() + 20.0;
    for (double s = 0; s <= len; s += 0.5)
      EXPECT_GT(k.range_margin(g.start_mm + s * dir), 1.0) << g.name << " at " << s;
    // Lateral extent at the centre.
    const FingerRange fr(k.range_centre(), k.range_polygon());
    const Vec2 lat(-dir.y(), dir.x());
    for (double sgn : {-1.0, 1.0}) {
      const double e = fr.extent(sgn * lat.x(), sgn * lat.y());
      EXPECT_GT(e, 25.0) << g.name;
      EXPECT_LT(e, 38.0) << g.name;
    }
    // Flexion and abduction limits of the stated kind.
    EXPECT_NEAR(g.q_max[0], -g.q_min[0], 1e-12);
    EXPECT_GE(g.q_max[0], 20 * kPi / 180);
    EXPECT_LE(g.q_max[0], 30 * kPi / 180);
    for (std::size_t j = 1; j < 4; ++j) {
      EXPECT_NEAR(g.q_min[j], -10 * kPi / 180, 1e-12);
      EXPECT_LE(g.q_max[j], 100 * kPi / 180 + 1e-12);
    }
  }
}

TEST(FingerKinematics, FingerRangeAcceptsEachRange) {
  const Hand planner = Hand::for_frame(0, 0, 640, 480);
  const double planner_sign = signed_area(planner.fingers[0].range.polygon());
  std::mt19937 rng(15);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const Polygon& poly = k.range_polygon();
    EXPECT_GE(poly.size(), 64u);
    EXPECT_LE(poly.size(), 96u);
    EXPECT_LT(signed_area(poly), 0.0);  // counter-clockwise as displayed
    EXPECT_GT(signed_area(poly) * planner_sign, 0.0);
    EXPECT_EQ(find_self_intersection(poly).first, -1);
    for (const Vec2& p : poly) {
      const double r = (p - k.geometry().base_mm).norm();
      EXPECT_LT(std::min(std::abs(r - k.r_min()), std::abs(r - k.r_max())), 1e-9);
    }
    FingerRange fr;
    ASSERT_NO_THROW(fr = FingerRange(k.range_centre(), poly)) << k.geometry().name;
    int checked = 0;
    for (int i = 0; i < 4000; ++i) {
      const Vec2 p = sample_around(k, rng);
      const double m = k.range_margin(p);
      if (std::abs(m) < 1.0) continue;
      ++checked;
      EXPECT_EQ(fr.contains(p), m > 0) << k.geometry().name << " at " << p.transpose() << ", margin " << m;
      EXPECT_EQ(point_in_polygon(poly, p), m > 0);
      // The analytic margin is the distance to the polygon, up to the arcs' chords.
      EXPECT_NEAR(std::abs(m), distance_to_polyline(poly, p), 0.02);
    }
    EXPECT_GT(checked, 3000);
  }
}

TEST(FingerKinematics, NearbyTargetsGiveNearbyJoints) {
  // Straight lines of targets 0.1 mm apart: the approach path (start, through the centre,
  // 20 mm beyond), a lateral line through the centre, the radial line along the heading
  // from r_min to 0.5 mm short of r_max (the straight finger at r_max is singular: joints
  // move as the square root of the distance to it, ~0.055 rad over its last 0.1 mm) and
  // random chords kept 2 mm inside the range.
  std::mt19937 rng(16);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const FingerGeometry& g = k.geometry();
    const Vec2 c = k.range_centre();
    const Vec2 dir = (c - g.start_mm).normalized(), lat(-dir.y(), dir.x());
    const Vec2 heading(std::cos(g.heading_rad), std::sin(g.heading_rad));
    std::vector<std::pair<Vec2, Vec2>> lines{
        {g.start_mm, c + 20 * dir},
        {c - 20 * lat, c + 20 * lat},
        {g.base_mm + k.r_min() * heading, g.base_mm + (k.r_max() - 0.5) * heading}};
    while (lines.size() < 10) {
      const Vec2 a = sample_in_sector(k, rng, 2.0), b = sample_in_sector(k, rng, 2.0);
      bool inside = true;
      for (double s = 0; s <= 1.0 && inside; s += 0.01) inside = k.range_margin(a + s * (b - a)) > 2.0;
      if (inside) lines.emplace_back(a, b);
    }
    double worst = 0;
    for (const auto& [a, b] : lines) {
      const int n = static_cast<int>(std::ceil((b - a).norm() / 0.1));
      JointVec prev{};
      ASSERT_TRUE(k.inverse(a, prev));
      for (int i = 1; i <= n; ++i) {
        JointVec q{};
        ASSERT_TRUE(k.inverse(a + (b - a) * (static_cast<double>(i) / n), q));
        for (std::size_t j = 0; j < 4; ++j) worst = std::max(worst, std::abs(q[j] - prev[j]));
        prev = q;
      }
    }
    EXPECT_LT(worst, 0.05) << g.name;
  }
}

TEST(FingerKinematics, InverseIsDeterministic) {
  const FingerKinematics& k = hand().finger(2);
  const Vec2 p = k.range_centre() + Vec2(7.3, -4.1);
  JointVec a{}, b{};
  ASSERT_TRUE(k.inverse(p, a));
  ASSERT_TRUE(k.inverse(p, b));
  EXPECT_EQ(a, b);
  const HandKinematics other;
  JointVec c{};
  ASSERT_TRUE(other.finger(2).inverse(p, c));
  EXPECT_EQ(a, c);
}

TEST(FingerKinematics, ClampToRangeGivesTheNearestPointOfTheRange) {
  std::mt19937 rng(17);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    for (int i = 0; i < 4000; ++i) {
      const Vec2 p = sample_around(k, rng);
      const Vec2 c = k.clamp_to_range(p);
      const double m = k.range_margin(p);
      EXPECT_GE(k.range_margin(c), -1e-9);
      if (m >= 0) {
        EXPECT_EQ(c, p);
      } else {
        EXPECT_NEAR((c - p).norm(), -m, 1e-9);  // the margin outside is the distance to the range
        EXPECT_LT(std::abs(k.range_margin(c)), 1e-9);
      }
    }
    // The base itself (no direction) clamps onto the inner arc.
    EXPECT_GE(k.range_margin(k.clamp_to_range(k.geometry().base_mm)), -1e-9);
  }
}

TEST(FingerKinematics, RangeMarginOfSimplePoints) {
  const FingerKinematics& k = hand().finger(0);  // thumb: base (0, 85), heading up the image
  const FingerGeometry& g = k.geometry();
  const double r0 = k.r_min(), r1 = k.r_max();
  const Vec2 up(0, -1);
  const double mid = 0.5 * (r0 + r1);  // on the heading: the nearer of the arcs and the straight edges
  EXPECT_NEAR(k.range_margin(g.base_mm + mid * up), std::min(0.5 * (r1 - r0), mid * std::sin(g.q_max[0])), 1e-9);
  EXPECT_NEAR(k.range_margin(g.base_mm + (r1 + 3) * up), -3.0, 1e-9);
  EXPECT_NEAR(k.range_margin(g.base_mm + (r0 - 2) * up), -2.0, 1e-9);
  EXPECT_NEAR(k.range_margin(g.base_mm), -r0, 1e-9);
}

// The planner's range (execution.range_inset_mm): the sector's inward offset. Its vertices
// lie exactly `inset` inside the range, and a point is in it when it lies more than `inset`
// inside the range (up to the chords' sagitta along the arcs, under 0.3 mm).
TEST(FingerKinematics, InsetRangeIsTheInwardOffset) {
  std::mt19937 rng(11);
  for (int f = 0; f < 4; ++f) {
    const FingerKinematics& k = hand().finger(f);
    const Polygon same = k.range_polygon_inset(0.0);
    ASSERT_EQ(same.size(), k.range_polygon().size());
    for (std::size_t i = 0; i < same.size(); ++i) EXPECT_EQ(same[i], k.range_polygon()[i]);
    for (double inset : {1.0, 4.0, 10.0}) {
      const Polygon poly = k.range_polygon_inset(inset);
      for (const Vec2& v : poly) EXPECT_NEAR(k.range_margin(v), inset, 1e-9) << "finger " << f << " inset " << inset;
      EXPECT_TRUE(point_in_polygon(poly, k.range_centre()));
      int inside = 0, outside = 0;
      for (int n = 0; n < 4000; ++n) {
        const Vec2 p = sample_around(k, rng);
        const double m = k.range_margin(p);
        if (m > inset + 0.3) {
          EXPECT_TRUE(point_in_polygon(poly, p)) << "margin " << m;
          ++inside;
        } else if (m < inset - 0.05) {
          EXPECT_FALSE(point_in_polygon(poly, p)) << "margin " << m;
          ++outside;
        }
      }
      EXPECT_GT(inside, 100);
      EXPECT_GT(outside, 100);
    }
    EXPECT_THROW(k.range_polygon_inset(-1.0), InputError);
    EXPECT_THROW(k.range_polygon_inset(std::nan("")), InputError);
    EXPECT_THROW(k.range_polygon_inset(k.range_margin(k.range_centre())), InputError);
  }
}

TEST(FingerKinematics, BadGeometryThrows) {
  const double h = 50.0;
  FingerGeometry g = default_finger(1);
  EXPECT_NO_THROW(FingerKinematics(g, h));
  g.link_mm[1] = 0;
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "link lengths");
  g = default_finger(1);
  g.link_mm[2] = std::nan("");
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "link lengths");
  g = default_finger(1);
  std::swap(g.q_min[2], g.q_max[2]);
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "empty limits");
  g = default_finger(1);
  g.q_min[0] = -2.0, g.q_max[0] = 2.0;
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "abduction span");
  g = default_finger(1);
  g.q_comfort[2] += 0.1;  // tip leaves the plane
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "off the tip plane");
  g = default_finger(1);
  g.q_comfort[3] = g.q_max[3] + 0.1;
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "outside its limits");
  g = default_finger(1);
  g.start_mm = g.base_mm + Vec2(1, 1);
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "start lies outside");
  g = default_finger(1);
  g.q_max[1] = 100 * kPi / 180, g.q_max[2] = 100 * kPi / 180;  // the tip can reach below the base
  VG_EXPECT_THROW_MSG(FingerKinematics(g, h), InputError, "below the base");
  g = default_finger(1);
  VG_EXPECT_THROW_MSG(FingerKinematics(g, 0.0), InputError, "base height");
  HandGeometry hg = default_hand_geometry();
  hg.tip_radius_mm = 0;
  VG_EXPECT_THROW_MSG(HandKinematics{hg}, InputError, "tip radius");
  hg = default_hand_geometry();
  hg.tip_plane_height_mm = 3;
  VG_EXPECT_THROW_MSG(HandKinematics{hg}, InputError, "tip plane");
  hg = default_hand_geometry();
  hg.fingers[3].link_mm[0] = -5;
  VG_EXPECT_THROW_MSG(HandKinematics{hg}, InputError, "ring");
}

TEST(HandKinematics, ConstructsTheFourFingers) {
  const HandKinematics& k = hand();
  const HandGeometry& g = k.geometry();
  for (int f = 0; f < 4; ++f) {
    EXPECT_EQ(k.finger(f).geometry().name, g.fingers[static_cast<std::size_t>(f)].name);
    EXPECT_EQ(k.finger(f).geometry().base_mm, g.fingers[static_cast<std::size_t>(f)].base_mm);
  }
  // A default-constructed finger answers without crashing and reaches nothing.
  const FingerKinematics empty;
  JointVec q{};
  EXPECT_FALSE(empty.inverse(Vec2(1, 1), q));
}

TEST(FingerPosture, SolvesAGeometryWhoseRangeIsNotAPlanningRange) {
  // A plant's true finger (links a few per cent off the model's) may reach the point below
  // its base: no planning range, but it must still be posed, and agree with the range-checked
  // inverse where there is one.
  const double h = default_hand_geometry().base_height_mm;
  FingerGeometry g = default_finger(1);
  const FingerKinematics k(g, h);
  JointVec q{}, q_ref{};
  ASSERT_TRUE(k.inverse(g.start_mm, q_ref));
  ASSERT_TRUE(solve_finger_posture(g, h, g.start_mm, q));
  for (std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(q[j], q_ref[j], 1e-12);
  EXPECT_LT((finger_forward(g, h, q) - k.forward(q)).norm(), 1e-12);

  g.q_max[1] = 100 * kPi / 180, g.q_max[2] = 100 * kPi / 180;  // the tip can reach below the base
  EXPECT_THROW(FingerKinematics(g, h), InputError);
  const std::vector<Vec2> points = {g.start_mm, Vec2(g.base_mm + 0.5 * (g.start_mm - g.base_mm)),
                                    Vec2(g.base_mm + 0.05 * (g.start_mm - g.base_mm))};
  for (const Vec2& p : points) {
    ASSERT_TRUE(solve_finger_posture(g, h, p, q));
    const Eigen::Vector3d t = finger_forward(g, h, q);
    EXPECT_LT((t.head<2>() - p).norm(), 1e-6);
    EXPECT_NEAR(t.z(), 0.0, 1e-6);
    for (std::size_t j = 0; j < 4; ++j) {
      EXPECT_GE(q[j], g.q_min[j] - 1e-9);
      EXPECT_LE(q[j], g.q_max[j] + 1e-9);
    }
  }
  EXPECT_FALSE(solve_finger_posture(g, h, g.base_mm, q));  // no abduction angle
  const double reach = g.link_mm[0] + g.link_mm[1] + g.link_mm[2];
  EXPECT_FALSE(
      solve_finger_posture(g, h, g.base_mm + (reach + 5) * (g.start_mm - g.base_mm).normalized(), q));  // out of reach
}
