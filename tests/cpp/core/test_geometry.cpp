// Planar geometry helpers: sign conventions, centroids, containment, distances, the
// periodic arithmetic of s, the convex hull and the convex decomposition (the paper
// objects' decompositions are tested with the plant, sim/test_plant.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include "../test_support.h"
#include "core/errors.h"
#include "core/geometry.h"

using namespace vgrasp;

namespace {
// L-shape: [0,2]x[0,6] united with [2,6]x[4,6] (the long arm along the bottom, y down);
// area 20, centroid ((12*1 + 8*4)/20, (12*3 + 8*5)/20) = (2.2, 3.8). Vertices run
// counter-clockwise as displayed: down the left side first.
Polygon l_shape() { return {{0, 0}, {0, 6}, {6, 6}, {6, 4}, {2, 4}, {2, 0}}; }
}  // namespace

TEST(Geometry, SignedAreaCcwAsDisplayedIsNegative) {
  // (0,0) -> (0,10) -> (10,10) -> (10,0): down the left side, along the bottom, up the
  // right side: counter-clockwise on a y-down display.
  const Polygon ccw{{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  EXPECT_DOUBLE_EQ(signed_area(ccw), -100.0);
  Polygon cw(ccw.rbegin(), ccw.rend());
  EXPECT_DOUBLE_EQ(signed_area(cw), 100.0);
  EXPECT_LT(signed_area(regular_polygon(7, 3.0)), 0.0);
  EXPECT_LT(signed_area(test::circle_polygon(Vec2(5, 5), 2.0, 50)), 0.0);
  // Triangle with legs 6 and 3.
  EXPECT_DOUBLE_EQ(std::abs(signed_area({{0, 0}, {6, 0}, {0, 3}})), 9.0);
  EXPECT_DOUBLE_EQ(signed_area(Polygon{}), 0.0);
}

TEST(Geometry, AreaCentroidOfKnownPolygons) {
  const Vec2 t = area_centroid({{0, 0}, {6, 0}, {0, 3}});
  EXPECT_NEAR(t.x(), 2.0, 1e-12);
  EXPECT_NEAR(t.y(), 1.0, 1e-12);

  const Polygon l = l_shape();
  EXPECT_DOUBLE_EQ(signed_area(l), -20.0);
  Vec2 c = area_centroid(l);
  EXPECT_NEAR(c.x(), 2.2, 1e-12);
  EXPECT_NEAR(c.y(), 3.8, 1e-12);

  // Independent of orientation and starting vertex.
  Polygon r(l.rbegin(), l.rend());
  std::rotate(r.begin(), r.begin() + 2, r.end());
  c = area_centroid(r);
  EXPECT_NEAR(c.x(), 2.2, 1e-12);
  EXPECT_NEAR(c.y(), 3.8, 1e-12);

  // Well conditioned far from the origin.
  Polygon far = l;
  for (Vec2& p : far) p += Vec2(1e6, -3e6);
  c = area_centroid(far);
  EXPECT_NEAR(c.x(), 1e6 + 2.2, 1e-6);
  EXPECT_NEAR(c.y(), -3e6 + 3.8, 1e-6);
}

TEST(Geometry, AreaCentroidRejectsDegenerate) {
  EXPECT_THROW(area_centroid({{0, 0}, {1, 1}}), InputError);
  EXPECT_THROW(area_centroid({{0, 0}, {1, 1}, {2, 2}}), InputError);
  EXPECT_THROW(area_centroid(Polygon{}), InputError);
}

TEST(Geometry, PointInPolygon) {
  const Polygon l = l_shape();
  EXPECT_TRUE(point_in_polygon(l, Vec2(1, 1)));
  EXPECT_TRUE(point_in_polygon(l, Vec2(1, 5)));
  EXPECT_TRUE(point_in_polygon(l, Vec2(5, 5)));
  EXPECT_FALSE(point_in_polygon(l, Vec2(4, 2)));  // the notch [2,6]x[0,4]
  EXPECT_FALSE(point_in_polygon(l, Vec2(-0.1, 3)));
  EXPECT_FALSE(point_in_polygon(l, Vec2(3, 6.1)));
  EXPECT_FALSE(point_in_polygon(l, Vec2(100, 100)));
  // Same answer for either orientation.
  Polygon r(l.rbegin(), l.rend());
  EXPECT_TRUE(point_in_polygon(r, Vec2(5, 5)));
  EXPECT_FALSE(point_in_polygon(r, Vec2(4, 2)));
  // A circle.
  const Polygon circ = test::circle_polygon(Vec2(0, 0), 10, 360);
  EXPECT_TRUE(point_in_polygon(circ, Vec2(9.9, 0.3)));
  EXPECT_FALSE(point_in_polygon(circ, Vec2(7.2, 7.2)));
}

TEST(Geometry, DistanceToPolyline) {
  const Polygon sq{{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(5, 5)), 5.0);
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(2, 5)), 2.0);
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(13, 14)), 5.0);  // nearest is the corner (10, 10)
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(5, -3)), 3.0);
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(10, 7)), 0.0);
  // The closing edge (10,0) -> (0,0) counts.
  EXPECT_DOUBLE_EQ(distance_to_polyline(sq, Vec2(5, 0.5)), 0.5);
  EXPECT_DOUBLE_EQ(perimeter(sq), 40.0);
  EXPECT_NEAR(perimeter(l_shape()), 24.0, 1e-12);
}

TEST(Geometry, Wrap01EdgeCases) {
  EXPECT_EQ(wrap01(0.0), 0.0);
  EXPECT_EQ(wrap01(1.0), 0.0);
  EXPECT_EQ(wrap01(0.5), 0.5);
  EXPECT_EQ(wrap01(-0.5), 0.5);
  EXPECT_EQ(wrap01(2.25), 0.25);
  EXPECT_EQ(wrap01(-2.25), 0.75);
  EXPECT_EQ(wrap01(-1.0), 0.0);
  const double tiny = wrap01(-1e-18);  // 1 - 1e-18 rounds to 1.0, which must wrap to 0
  EXPECT_GE(tiny, 0.0);
  EXPECT_LT(tiny, 1.0);
  EXPECT_EQ(tiny, 0.0);
  const double below_one = std::nextafter(1.0, 0.0);
  EXPECT_EQ(wrap01(below_one), below_one);
  const double neg = wrap01(-std::numeric_limits<double>::denorm_min());
  EXPECT_GE(neg, 0.0);
  EXPECT_LT(neg, 1.0);
}

TEST(Geometry, Wrap01HugeValuesStayInRange) {
  // "Wraps a value into [0, 1)" holds for any finite value, not only for |s| < 2^63.
  EXPECT_EQ(wrap01(1e15 + 0.25), 0.25);
  EXPECT_EQ(wrap01(-1e15 - 0.25), 0.75);
  for (double s : {1e19, -1e19, 1e300, -1e300, 9.3e18, -9.3e18}) {
    const double w = wrap01(s);
    EXPECT_GE(w, 0.0) << s;
    EXPECT_LT(w, 1.0) << s;
    const double d = periodic_diff(s, 0.25);
    EXPECT_GE(d, -0.5) << s;
    EXPECT_LT(d, 0.5) << s;
  }
}

TEST(Geometry, Wrap01RandomValuesStayInRange) {
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> d(-50.0, 50.0);
  for (int i = 0; i < 100000; ++i) {
    const double s = d(gen);
    const double w = wrap01(s);
    ASSERT_GE(w, 0.0) << s;
    ASSERT_LT(w, 1.0) << s;
    const double k = s - w;  // an integer
    ASSERT_NEAR(k, std::round(k), 1e-9) << s;
  }
}

TEST(Geometry, PeriodicDiffEdgeCases) {
  // Range [-0.5, 0.5): exactly half a turn maps to -0.5 whichever way round.
  EXPECT_EQ(periodic_diff(0.5, 0.0), -0.5);
  EXPECT_EQ(periodic_diff(0.0, 0.5), -0.5);
  EXPECT_EQ(periodic_diff(-0.5, 0.0), -0.5);
  EXPECT_EQ(periodic_diff(0.75, 0.25), -0.5);
  EXPECT_EQ(periodic_diff(1.0, 0.0), 0.0);
  EXPECT_EQ(periodic_diff(0.25, 0.0), 0.25);
  EXPECT_EQ(periodic_diff(0.0, 0.25), -0.25);
  EXPECT_NEAR(periodic_diff(0.95, 0.05), -0.1, 1e-12);
  EXPECT_NEAR(periodic_diff(0.05, 0.95), 0.1, 1e-12);
  EXPECT_NEAR(periodic_diff(0.02, 0.1), -0.08, 1e-12);
  EXPECT_NEAR(periodic_diff(-1e-18, 0.0), 0.0, 1e-15);
  EXPECT_NEAR(periodic_diff(3.3, 0.1), 0.2, 1e-12);
}

TEST(Geometry, PeriodicDiffRandomProperties) {
  std::mt19937_64 gen(11);
  std::uniform_real_distribution<double> d(-3.0, 3.0);
  for (int i = 0; i < 100000; ++i) {
    const double a = d(gen), b = d(gen);
    const double p = periodic_diff(a, b);
    ASSERT_GE(p, -0.5) << a << " " << b;
    ASSERT_LT(p, 0.5) << a << " " << b;
    // b + diff lands on a (modulo 1).
    const double back = periodic_diff(b + p, a);
    ASSERT_NEAR(back, 0.0, 1e-12) << a << " " << b;
  }
}

TEST(Geometry, SelfIntersection) {
  using vgrasp::find_self_intersection;
  const vgrasp::Polygon square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  EXPECT_EQ(find_self_intersection(square).first, -1);
  const vgrasp::Polygon bowtie{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
  const auto hit = find_self_intersection(bowtie);
  EXPECT_EQ(hit.first, 0);
  EXPECT_EQ(hit.second, 2);
  // collinear vertices on an edge are not a crossing; a vertex touching another edge is
  const vgrasp::Polygon with_midpoints{{0, 0}, {5, 0}, {10, 0}, {10, 10}, {5, 10}, {0, 10}};
  EXPECT_EQ(find_self_intersection(with_midpoints).first, -1);
  const vgrasp::Polygon touching{{0, 0}, {10, 0}, {10, 10}, {5, 0}, {0, 10}};
  EXPECT_GE(find_self_intersection(touching).first, 0);
}

TEST(Geometry, CrossIsTwiceTheSignedTriangleArea) {
  const Vec2 o(1, 1), a(4, 1), b(1, 3);
  EXPECT_DOUBLE_EQ(cross(o, a, b), 6.0);  // counter-clockwise with y up: positive
  EXPECT_DOUBLE_EQ(cross(o, b, a), -6.0);
  EXPECT_DOUBLE_EQ(cross(o, a, b), 2.0 * signed_area({o, a, b}));
  EXPECT_DOUBLE_EQ(cross(o, a, Vec2(7, 1)), 0.0);  // collinear
}

// --- convex hull ----------------------------------------------------------------------------

TEST(ConvexHull, SquareWithInnerEdgeAndRepeatedPoints) {
  // Corners in a scrambled order, points inside, midpoints on the edges, a repeat.
  const Polygon pts = {{10, 10}, {5, 5}, {0, 10}, {5, 0}, {0, 0}, {10, 0}, {2, 7}, {10, 5}, {0, 0}, {5, 10}};
  const Polygon h = convex_hull(pts);
  const Polygon expected = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  ASSERT_EQ(h.size(), expected.size());
  for (std::size_t i = 0; i < h.size(); ++i) EXPECT_EQ(h[i], expected[i]) << i;
  EXPECT_DOUBLE_EQ(signed_area(h), 100.0);
}

TEST(ConvexHull, FewerThanThreePointsComeBackSorted) {
  EXPECT_TRUE(convex_hull({}).empty());
  const Polygon two = convex_hull({{3, 1}, {-2, 4}});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], Vec2(-2, 4));
  EXPECT_EQ(two[1], Vec2(3, 1));
}

TEST(ConvexHull, RandomPointsAreAllInsideAConvexPositiveHullOfThemselves) {
  std::mt19937_64 gen(5);
  std::normal_distribution<double> d(0.0, 30.0);
  for (int trial = 0; trial < 200; ++trial) {
    Polygon pts(3 + static_cast<std::size_t>(trial % 40));
    for (Vec2& p : pts) p = Vec2(d(gen), d(gen));
    const Polygon h = convex_hull(pts);
    ASSERT_GE(h.size(), 3u);
    EXPECT_GT(signed_area(h), 0.0);
    const std::size_t n = h.size();
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_GT(cross(h[i], h[(i + 1) % n], h[(i + 2) % n]), 0.0) << "not strictly convex at " << i;
      EXPECT_NE(std::find(pts.begin(), pts.end(), h[i]), pts.end()) << "a hull vertex is not an input point";
    }
    for (const Vec2& p : pts)
      for (std::size_t i = 0; i < n; ++i) ASSERT_GE(cross(h[i], h[(i + 1) % n], p), -1e-9) << "a point outside";
  }
}

// --- outline cleaning and convex decomposition ----------------------------------------------

TEST(CleanOutline, DropsRepeatsAndStraightVerticesAndTurnsItPositive) {
  // A clockwise (y-up) square with a repeated corner, a straight vertex and the first
  // point repeated at the end.
  const Polygon p = clean_outline({{0, 0}, {0, 10}, {0, 10}, {10, 10}, {10, 5}, {10, 0}, {0, 0}}, "test");
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(p), 100.0);
  VG_EXPECT_THROW_MSG(clean_outline({{0, 0}, {10, 10}, {10, 0}, {0, 10}}, "my outline"), InputError,
                      "my outline: the outline intersects itself");
}

TEST(ConvexDecomposition, EitherOrientationAndCleanedInput) {
  // An L shape, clockwise in the y-up sense, with a duplicated vertex and a straight one.
  const Polygon l = {{0, 0}, {0, 20}, {10, 20}, {10, 10}, {10, 10}, {20, 10}, {30, 10}, {30, 0}};
  const std::vector<Polygon> pieces = convex_decomposition(l);
  EXPECT_EQ(pieces.size(), 2u);
  double area = 0;
  for (const Polygon& p : pieces) area += signed_area(p);
  EXPECT_NEAR(area, 400.0, 1e-9);
  Polygon reversed(l.rbegin(), l.rend());
  double area_r = 0;
  for (const Polygon& p : convex_decomposition(reversed)) area_r += signed_area(p);
  EXPECT_NEAR(area_r, 400.0, 1e-9);
}

TEST(ConvexDecomposition, BadInput) {
  VG_EXPECT_THROW_MSG(convex_decomposition({}), InputError, "at least 3 distinct points");
  VG_EXPECT_THROW_MSG(convex_decomposition({{0, 0}, {1, 1}, {0, 0}, {1, 1}}), InputError, "at least 3 distinct points");
  VG_EXPECT_THROW_MSG(convex_decomposition({{0, 0}, {1, 1}, {2, 2}}), InputError, "no area");
  VG_EXPECT_THROW_MSG(convex_decomposition({{0, 0}, {10, 10}, {10, 0}, {0, 10}}), InputError, "intersects itself");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  VG_EXPECT_THROW_MSG(convex_decomposition({{0, 0}, {10, nan}, {10, 0}}), InputError, "non-finite");
}

TEST(ConvexDecomposition, RandomStarShapedPolygonsTileIntoConvexPieces) {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> radius(5.0, 50.0), jitter(0.0, 0.8);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 5 + trial % 30;
    Polygon outline;
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * test::kPi * (k + jitter(gen)) / n;
      const double r = radius(gen);
      outline.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    const std::vector<Polygon> pieces = convex_decomposition(outline);
    ASSERT_FALSE(pieces.empty());
    EXPECT_LE(pieces.size(), static_cast<std::size_t>(n - 2));  // at most the triangles
    double area = 0;
    for (const Polygon& piece : pieces) {
      ASSERT_GE(piece.size(), 3u);
      const std::size_t m = piece.size();
      for (std::size_t i = 0; i < m; ++i) {
        EXPECT_GE(cross(piece[(i + m - 1) % m], piece[i], piece[(i + 1) % m]), -1e-9) << "a piece is not convex";
        EXPECT_NE(std::find(outline.begin(), outline.end(), piece[i]), outline.end()) << "a new vertex";
      }
      area += signed_area(piece);
    }
    EXPECT_NEAR(area, std::abs(signed_area(outline)), 1e-9 * std::abs(signed_area(outline)));
  }
}

namespace vgrasp {
namespace {

TEST(Geometry, PointAtLengthWalksThePolyline) {
  const std::vector<Vec2> p{Vec2(0, 0), Vec2(3, 0), Vec2(3, 4)};
  EXPECT_DOUBLE_EQ(polyline_length(p), 7.0);
  EXPECT_TRUE(point_at_length(p, -1).isApprox(Vec2(0, 0)));
  EXPECT_TRUE(point_at_length(p, 1.5).isApprox(Vec2(1.5, 0)));
  EXPECT_TRUE(point_at_length(p, 5).isApprox(Vec2(3, 2)));
  EXPECT_TRUE(point_at_length(p, 70).isApprox(Vec2(3, 4)));
}

TEST(Geometry, ClosestApproachFollowsBothPointsInTime) {
  // Two routes through the same point, one reaching it at arc length 5, the other at 10:
  // moving together they never meet there (the nearer pass is 5 apart along a diagonal).
  const std::vector<Vec2> a{Vec2(-5, 0), Vec2(5, 0)};
  const std::vector<Vec2> b{Vec2(0, -10), Vec2(0, 10)};
  const double d = closest_approach(a, b, 0.01);
  // a(t) = (t - 5, 0), b(t) = (0, t - 10) for t <= 10 (a stops at (5, 0) after t = 10):
  // |a - b|^2 = (t - 5)^2 + (t - 10)^2, least at t = 7.5: 2 * 2.5^2.
  EXPECT_NEAR(d, std::sqrt(2 * 2.5 * 2.5), 1e-3);
  // Head on, the same speed: they meet half-way.
  EXPECT_NEAR(closest_approach({Vec2(0, 0), Vec2(10, 0)}, {Vec2(10, 0), Vec2(0, 0)}, 0.01), 0.0, 1e-9);
  // One waiting at its end while the other comes to it.
  EXPECT_NEAR(closest_approach({Vec2(0, 0)}, {Vec2(10, 0), Vec2(3, 0)}, 0.5), 3.0, 1e-9);
  EXPECT_TRUE(std::isinf(closest_approach({}, a, 1.0)));
  EXPECT_THROW(closest_approach(a, b, 0.0), InputError);
  EXPECT_THROW(closest_approach({Vec2(0, 0), Vec2(std::nan(""), 0)}, b, 1.0), InputError);  // no endless walk
}

}  // namespace
}  // namespace vgrasp
