// Hand model: finger ranges (extent r(theta), ratio rho) and the default layout.
#include <gtest/gtest.h>

#include "../test_support.h"
#include "core/config.h"
#include "core/errors.h"
#include "hand/hand_model.h"

using namespace vgrasp;
using vgrasp::test::kPi;
using vgrasp::test::square_polygon;

TEST(FingerRange, SquareExtentsAlongAxesAndDiagonals) {
  const FingerRange r(Vec2(0, 0), square_polygon(Vec2(0, 0), 10));
  EXPECT_NEAR(r.extent(1, 0), 10.0, 1e-9);
  EXPECT_NEAR(r.extent(-1, 0), 10.0, 1e-9);
  EXPECT_NEAR(r.extent(0, 1), 10.0, 1e-9);
  EXPECT_NEAR(r.extent(0, -1), 10.0, 1e-9);
  const double diag = 10.0 * std::sqrt(2.0);
  EXPECT_NEAR(r.extent(1, 1), diag, 1e-2);
  EXPECT_NEAR(r.extent(-1, 1), diag, 1e-2);
  EXPECT_NEAR(r.extent(-1, -1), diag, 1e-2);
  EXPECT_NEAR(r.extent(1, -1), diag, 1e-2);
  // Only the direction matters.
  EXPECT_NEAR(r.extent(0.001, 0), 10.0, 1e-9);
  EXPECT_NEAR(r.extent(300, 300), diag, 1e-2);
  // Every direction: r(theta) = 10 / max(|cos|, |sin|).
  for (int k = 0; k < 3600; ++k) {
    const double a = 2 * kPi * k / 3600.0;
    const double c = std::cos(a), s = std::sin(a);
    ASSERT_NEAR(r.extent(c, s), 10.0 / std::max(std::abs(c), std::abs(s)), 1e-2) << a;
  }
}

TEST(FingerRange, OffCentreExtents) {
  // Centre (3, -4) inside the square [-10, 10]^2 (y down: +y is down).
  const FingerRange r(Vec2(3, -4), square_polygon(Vec2(0, 0), 10));
  EXPECT_NEAR(r.extent(1, 0), 7.0, 1e-9);
  EXPECT_NEAR(r.extent(-1, 0), 13.0, 1e-9);
  EXPECT_NEAR(r.extent(0, 1), 14.0, 1e-9);
  EXPECT_NEAR(r.extent(0, -1), 6.0, 1e-9);
  EXPECT_NEAR(r.extent(1, -1), 6.0 * std::sqrt(2.0), 1e-2);  // hits the top edge y = -10 at (9, -10)
}

TEST(FingerRange, NonConvexRangeUsesFirstCrossing) {
  // L-shape: [0,2]x[0,6] united with [2,6]x[4,6] (the long arm along the bottom, y down).
  const Polygon l{{0, 0}, {0, 6}, {6, 6}, {6, 4}, {2, 4}, {2, 0}};
  // From (1, 3) to the right the first crossing is the inner side x = 2, not x = 6.
  const FingerRange r(Vec2(1, 3), l);
  EXPECT_NEAR(r.extent(1, 0), 1.0, 1e-9);
  EXPECT_NEAR(r.extent(-1, 0), 1.0, 1e-9);
  EXPECT_NEAR(r.extent(0, -1), 3.0, 1e-9);
  EXPECT_NEAR(r.extent(0, 1), 3.0, 1e-9);
  // From (1, 5), inside the bottom arm, the right side is at x = 6.
  const FingerRange r2(Vec2(1, 5), l);
  EXPECT_NEAR(r2.extent(1, 0), 5.0, 1e-9);
  EXPECT_NEAR(r2.extent(0, 1), 1.0, 1e-9);
}

TEST(FingerRange, CircleExtentIsTheRadius) {
  const Vec2 d(100, 200);
  const FingerRange r(d, vgrasp::test::circle_polygon(d, 50, 720));
  for (int k = 0; k < 360; ++k) {
    const double a = 2 * kPi * k / 360.0;
    ASSERT_NEAR(r.extent(std::cos(a), std::sin(a)), 50.0, 0.01) << k;
  }
}

TEST(FingerRange, RatioAndContains) {
  const FingerRange r(Vec2(0, 0), square_polygon(Vec2(0, 0), 10));
  EXPECT_EQ(r.ratio(Vec2(0, 0)), 0.0);
  EXPECT_NEAR(r.ratio(Vec2(5, 0)), 0.5, 1e-12);
  EXPECT_NEAR(r.ratio(Vec2(0, -2.5)), 0.25, 1e-12);
  EXPECT_NEAR(r.ratio(Vec2(10, 0)), 1.0, 1e-12);
  EXPECT_NEAR(r.ratio(Vec2(10, 5)), 1.0, 1e-3);
  EXPECT_NEAR(r.ratio(Vec2(-10, -10)), 1.0, 1e-3);
  EXPECT_NEAR(r.ratio(Vec2(20, 0)), 2.0, 1e-12);
  EXPECT_TRUE(r.contains(Vec2(0, 0)));
  EXPECT_TRUE(r.contains(Vec2(9.9, 0)));
  EXPECT_TRUE(r.contains(Vec2(-9.9, 9.8)));
  EXPECT_FALSE(r.contains(Vec2(10.1, 0)));
  EXPECT_FALSE(r.contains(Vec2(10, 0)));  // on the boundary: rho = 1 is not inside
  EXPECT_FALSE(r.contains(Vec2(0, 30)));
  EXPECT_EQ(r.centre(), Vec2(0, 0));
  EXPECT_EQ(r.polygon().size(), 4u);
}

TEST(FingerRange, RejectsBadRanges) {
  VG_EXPECT_THROW_MSG(FingerRange(Vec2(50, 50), square_polygon(Vec2(0, 0), 10)), InputError, "outside");
  EXPECT_THROW(FingerRange(Vec2(0, 0), {{0, 0}, {1, 1}}), InputError);
  EXPECT_THROW(FingerRange(Vec2(1, 1), {{0, 0}, {1, 1}, {2, 2}}), InputError);
}

// ---------------------------------------------------------------------------------
// Hand::for_frame

TEST(HandLayout, DefaultLayoutFor640x480) {
  const Hand h = Hand::for_frame(0, 0, 640, 480);
  ASSERT_EQ(h.fingers.size(), 4u);
  for (int i = 0; i < 4; ++i)
    EXPECT_EQ(h.fingers[static_cast<std::size_t>(i)].name, kFingerNames[static_cast<std::size_t>(i)]);
  const Vec2 thumb = h.fingers[0].start, index = h.fingers[1].start, middle = h.fingers[2].start,
             ring = h.fingers[3].start;
  // Thumb at the bottom centre, middle at the top centre.
  EXPECT_DOUBLE_EQ(thumb.x(), 320.0);
  EXPECT_GT(thumb.y(), 0.9 * 480);
  EXPECT_LE(thumb.y(), 480.0);
  EXPECT_DOUBLE_EQ(middle.x(), 320.0);
  EXPECT_LT(middle.y(), 0.1 * 480);
  EXPECT_GE(middle.y(), 0.0);
  // Index top right, ring top left, mirror images of each other.
  EXPECT_GT(index.x(), 0.75 * 640);
  EXPECT_LT(index.y(), 0.25 * 480);
  EXPECT_LT(ring.x(), 0.25 * 640);
  EXPECT_LT(ring.y(), 0.25 * 480);
  EXPECT_NEAR(index.x() + ring.x(), 640.0, 1e-9);
  EXPECT_NEAR(index.y(), ring.y(), 1e-9);
  // Range centres: thumb below the frame's centre, middle above, index right, ring left.
  const Vec2 c(320, 240);
  EXPECT_GT(h.fingers[0].range.centre().y(), c.y());
  EXPECT_LT(h.fingers[2].range.centre().y(), c.y());
  EXPECT_GT(h.fingers[1].range.centre().x(), c.x());
  EXPECT_LT(h.fingers[3].range.centre().x(), c.x());
  // Tip radius: 2.5% of the smaller side.
  for (const Finger& f : h.fingers) EXPECT_DOUBLE_EQ(f.tip_radius, 0.025 * 480);
  EXPECT_EQ(h.force_limit, 1.0);
  // Each range contains its centre and lies within the frame's neighbourhood.
  for (const Finger& f : h.fingers) {
    EXPECT_TRUE(f.range.contains(f.range.centre())) << f.name;
    EXPECT_EQ(f.range.ratio(f.range.centre()), 0.0);
    for (const Vec2& p : f.range.polygon()) {
      EXPECT_GT(p.x(), -0.1 * 640) << f.name;
      EXPECT_LT(p.x(), 1.1 * 640) << f.name;
    }
  }
}

TEST(HandLayout, StartsMayLieOutsideTheirRanges) {
  // The defaults already put each start outside its range (the finger travels in).
  const Hand h = Hand::for_frame(0, 0, 640, 480);
  for (const Finger& f : h.fingers) EXPECT_FALSE(f.range.contains(f.start)) << f.name;
  // And a start far away is accepted too.
  HandConfig cfg;
  cfg.fingers[1].start_px = Vec2(5000, -5000);
  EXPECT_NO_THROW(Hand::for_frame(0, 0, 640, 480, cfg));
}

TEST(HandLayout, FrameOffsetShiftsEverything) {
  const Hand a = Hand::for_frame(0, 0, 640, 480);
  const Hand b = Hand::for_frame(100, 50, 640, 480);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_LT((b.fingers[i].start - a.fingers[i].start - Vec2(100, 50)).norm(), 1e-9);
    EXPECT_LT((b.fingers[i].range.centre() - a.fingers[i].range.centre() - Vec2(100, 50)).norm(), 1e-9);
    EXPECT_NEAR(b.fingers[i].range.extent(1, 0.3), a.fingers[i].range.extent(1, 0.3), 1e-9);
  }
}

TEST(HandLayout, TipRadiusScalesWithSmallerSide) {
  EXPECT_DOUBLE_EQ(Hand::for_frame(0, 0, 200, 800).fingers[2].tip_radius, 0.025 * 200);
  EXPECT_DOUBLE_EQ(Hand::for_frame(0, 0, 1000, 400).fingers[0].tip_radius, 0.025 * 400);
}

TEST(HandLayout, OverridesApplied) {
  HandConfig cfg;
  cfg.force_limit = 1.6;
  cfg.tip_radius_px = 7.5;
  cfg.fingers[0].tip_radius_px = 9.0;
  cfg.fingers[1].start_px = Vec2(610, 20);
  cfg.fingers[1].range_centre_px = Vec2(420, 150);
  cfg.fingers[1].range_polygon_px = square_polygon(Vec2(420, 150), 40);
  cfg.fingers[3].range_centre_px = Vec2(200, 170);
  const Hand h = Hand::for_frame(0, 0, 640, 480, cfg);
  EXPECT_EQ(h.force_limit, 1.6);
  EXPECT_EQ(h.fingers[0].tip_radius, 9.0);
  EXPECT_EQ(h.fingers[1].tip_radius, 7.5);
  EXPECT_EQ(h.fingers[2].tip_radius, 7.5);
  EXPECT_EQ(h.fingers[1].start, Vec2(610, 20));
  EXPECT_EQ(h.fingers[1].range.centre(), Vec2(420, 150));
  EXPECT_NEAR(h.fingers[1].range.extent(1, 0), 40.0, 1e-9);
  EXPECT_NEAR(h.fingers[1].range.extent(0, -1), 40.0, 1e-9);
  EXPECT_EQ(h.fingers[1].range.polygon().size(), 4u);
  // A moved centre without a polygon moves the default range with it.
  const Hand def = Hand::for_frame(0, 0, 640, 480);
  EXPECT_EQ(h.fingers[3].range.centre(), Vec2(200, 170));
  EXPECT_NEAR(h.fingers[3].range.extent(1, 0), def.fingers[3].range.extent(1, 0), 1e-9);
  // Untouched fingers keep the default layout.
  EXPECT_EQ(h.fingers[2].start, def.fingers[2].start);
  EXPECT_EQ(h.fingers[2].range.centre(), def.fingers[2].range.centre());
}

TEST(HandLayout, RangeScaleScalesExtents) {
  HandConfig cfg;
  cfg.range_scale = 2.0;
  const Hand a = Hand::for_frame(0, 0, 640, 480);
  const Hand b = Hand::for_frame(0, 0, 640, 480, cfg);
  for (std::size_t i = 0; i < 4; ++i)
    for (int k = 0; k < 16; ++k) {
      const double t = 2 * kPi * k / 16;
      EXPECT_NEAR(b.fingers[i].range.extent(std::cos(t), std::sin(t)),
                  2.0 * a.fingers[i].range.extent(std::cos(t), std::sin(t)), 1e-6);
    }
}

TEST(HandLayout, InconsistentOverrideNamesTheFinger) {
  HandConfig cfg;
  cfg.fingers[2].range_polygon_px = square_polygon(Vec2(100, 100), 10);
  cfg.fingers[2].range_centre_px = Vec2(300, 300);
  VG_EXPECT_THROW_MSG(Hand::for_frame(0, 0, 640, 480, cfg), ConfigError, "hand.middle");
  // The polygon alone, away from the default centre, is inconsistent too.
  HandConfig cfg2;
  cfg2.fingers[0].range_polygon_px = square_polygon(Vec2(10, 10), 5);
  VG_EXPECT_THROW_MSG(Hand::for_frame(0, 0, 640, 480, cfg2), ConfigError, "hand.thumb");
}

TEST(HandLayout, RejectsEmptyFrame) {
  EXPECT_THROW(Hand::for_frame(0, 0, 0, 480), Error);
  EXPECT_THROW(Hand::for_frame(0, 0, 640, -1), Error);
}
