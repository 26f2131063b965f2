// Planar geometry helpers: sign conventions, centroids, containment, distances, the
// periodic arithmetic of s.
#include <gtest/gtest.h>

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
  EXPECT_FALSE(point_in_polygon(l, Vec2(4, 2)));   // the notch [2,6]x[0,4]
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
