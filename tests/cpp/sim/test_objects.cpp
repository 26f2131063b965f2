// The nine test objects and the camera-like renderer.
#include <gtest/gtest.h>

#include <set>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"

using namespace vgrasp;

TEST(Objects, NineNames) {
  const std::vector<std::string> expect = {"cross",  "circle", "hexagon",   "pentagon", "pie_slice",
                                           "square", "star",   "trapezoid", "triangle"};
  EXPECT_EQ(object_names(), expect);
  EXPECT_EQ(std::set<std::string>(expect.begin(), expect.end()).size(), 9u);
}

TEST(Objects, UnknownNameListsTheKnownOnes) {
  try {
    object_spec("dodecahedron");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("dodecahedron"), std::string::npos) << msg;
    for (const std::string& n : object_names()) EXPECT_NE(msg.find(n), std::string::npos) << n << " not in: " << msg;
  }
  EXPECT_THROW(object_spec(""), InputError);
  EXPECT_THROW(object_spec("Square"), InputError);
}

TEST(Objects, OutlinesCentredAndCounterClockwise) {
  for (const std::string& n : object_names()) {
    SCOPED_TRACE(n);
    const ObjectSpec o = object_spec(n);
    EXPECT_EQ(o.name, n);
    ASSERT_GE(o.outline_mm.size(), 3u);
    const Vec2 c = area_centroid(o.outline_mm);
    EXPECT_NEAR(c.x(), 0.0, 1e-9);
    EXPECT_NEAR(c.y(), 0.0, 1e-9);
    EXPECT_LT(signed_area(o.outline_mm), 0.0) << "not counter-clockwise as displayed";
    EXPECT_TRUE(point_in_polygon(o.outline_mm, Vec2(0, 0))) << "centroid outside the object";
    EXPECT_GT(o.height_mm, 0);
    EXPECT_GT(o.mass_g, 0);
    EXPECT_GT(o.friction, 0);
    // Size: fits a 640x480 image at the default 4 px/mm with room for the fingers.
    for (const Vec2& p : o.outline_mm) {
      EXPECT_LT(std::abs(p.x()), 60.0);
      EXPECT_LT(std::abs(p.y()), 45.0);
    }
  }
  // A few known dimensions.
  EXPECT_NEAR(std::abs(signed_area(object_spec("square").outline_mm)), 42.0 * 42.0, 1e-9);
  const ObjectSpec circle = object_spec("circle");
  for (const Vec2& p : circle.outline_mm) EXPECT_NEAR(p.norm(), 24.0, 1e-9);
  EXPECT_EQ(object_spec("hexagon").outline_mm.size(), 6u);
  EXPECT_EQ(object_spec("pentagon").outline_mm.size(), 5u);
  EXPECT_EQ(object_spec("triangle").outline_mm.size(), 3u);
  EXPECT_EQ(object_spec("star").outline_mm.size(), 10u);
  EXPECT_EQ(object_spec("cross").outline_mm.size(), 12u);
}

TEST(Objects, RegularPolygon) {
  const Polygon p = regular_polygon(8, 5.0, 0.2);
  ASSERT_EQ(p.size(), 8u);
  for (const Vec2& v : p) EXPECT_NEAR(v.norm(), 5.0, 1e-12);
  EXPECT_LT(signed_area(p), 0.0);
  EXPECT_NEAR(std::abs(signed_area(p)), 0.5 * 8 * 25 * std::sin(2 * test::kPi / 8), 1e-9);
}

TEST(Render, SizesAndChannels) {
  const Polygon sq = object_spec("square").outline_mm;
  RenderParams prm;
  RenderedObject a = render_object(sq, prm);
  EXPECT_EQ(a.image.rows, 480);
  EXPECT_EQ(a.image.cols, 640);
  EXPECT_EQ(a.image.type(), CV_8UC3);
  prm.colour = false;
  prm.width = 320;
  prm.height = 200;
  prm.px_per_mm = 2;
  a = render_object(sq, prm);
  EXPECT_EQ(a.image.rows, 200);
  EXPECT_EQ(a.image.cols, 320);
  EXPECT_EQ(a.image.type(), CV_8UC1);
}

TEST(Render, TrueOutlineAndCentroid) {
  const ObjectSpec o = object_spec("trapezoid");
  RenderParams prm;
  const RenderedObject a = render_object(o.outline_mm, prm);
  // Default: centroid at the image centre, pixel centres at integers.
  EXPECT_EQ(a.centroid_px, Vec2(319.5, 239.5));
  ASSERT_EQ(a.outline_px.size(), o.outline_mm.size());
  for (std::size_t i = 0; i < o.outline_mm.size(); ++i)
    EXPECT_LT((a.outline_px[i] - (a.centroid_px + 4.0 * o.outline_mm[i])).norm(), 1e-9);
  EXPECT_LT((area_centroid(a.outline_px) - a.centroid_px).norm(), 1e-9);
  // Rotation and placement keep the area and move the centroid.
  prm.angle_rad = 0.7;
  prm.centre_x = 250;
  prm.centre_y = 200;
  const RenderedObject b = render_object(o.outline_mm, prm);
  EXPECT_EQ(b.centroid_px, Vec2(250, 200));
  EXPECT_LT((area_centroid(b.outline_px) - Vec2(250, 200)).norm(), 1e-9);
  EXPECT_NEAR(signed_area(b.outline_px), 16.0 * signed_area(o.outline_mm), 1e-6);
  // Rotation by +0.7 rad in the y-down frame: (1, 0) goes to (cos, sin).
  const Vec2 d = (b.outline_px[1] - b.outline_px[0]) / 4.0;
  const Vec2 e = o.outline_mm[1] - o.outline_mm[0];
  EXPECT_LT(
      (d - Vec2(std::cos(0.7) * e.x() - std::sin(0.7) * e.y(), std::sin(0.7) * e.x() + std::cos(0.7) * e.y())).norm(),
      1e-9);
}

TEST(Render, DarkOnLightAndReverse) {
  const Polygon sq = object_spec("square").outline_mm;
  RenderParams prm;
  prm.colour = false;
  const RenderedObject dark = render_object(sq, prm);
  prm.dark_object = false;
  const RenderedObject light = render_object(sq, prm);
  const cv::Point centre(320, 240), corner(20, 20);
  EXPECT_NEAR(dark.image.at<uchar>(centre), 55, 15);
  EXPECT_GT(dark.image.at<uchar>(corner), 130);
  EXPECT_GT(light.image.at<uchar>(centre), 170);
  EXPECT_LT(light.image.at<uchar>(corner), 80);
}

TEST(Render, CoverageMatchesArea) {
  // No noise, no blur, no vignette: the grey levels encode coverage, so their sum gives
  // the area (the lighting's small gradients are measured from the two plain images).
  const Polygon sq = object_spec("hexagon").outline_mm;
  RenderParams prm;
  prm.colour = false;
  prm.noise_sigma = 0;
  prm.blur_sigma_px = 0;
  prm.vignette = 0;
  prm.object_level = 0;  // object black: coverage = 1 - I / background
  const RenderedObject a = render_object(sq, prm);
  RenderParams bg = prm;
  bg.px_per_mm = 1e-3;  // a vanishing object: the plain table
  const RenderedObject plain = render_object(sq, bg);
  double covered = 0;
  for (int y = 0; y < a.image.rows; ++y)
    for (int x = 0; x < a.image.cols; ++x) {
      const double b = plain.image.at<uchar>(y, x);
      covered += 1.0 - a.image.at<uchar>(y, x) / b;
    }
  const double area_px = std::abs(signed_area(a.outline_px));
  EXPECT_NEAR(covered, area_px, 0.01 * area_px);
}

TEST(Render, DeterministicForTheSameSeed) {
  const Polygon star = object_spec("star").outline_mm;
  RenderParams prm;
  const RenderedObject a = render_object(star, prm);
  const RenderedObject b = render_object(star, prm);
  EXPECT_EQ(cv::norm(a.image, b.image, cv::NORM_INF), 0.0);
  prm.seed = 2;
  const RenderedObject c = render_object(star, prm);
  EXPECT_GT(cv::norm(a.image, c.image, cv::NORM_INF), 0.0);
  prm.colour = false;
  const RenderedObject g1 = render_object(star, prm), g2 = render_object(star, prm);
  EXPECT_EQ(cv::norm(g1.image, g2.image, cv::NORM_INF), 0.0);
}

TEST(Render, RejectsBadParameters) {
  const Polygon sq = object_spec("square").outline_mm;
  RenderParams prm;
  prm.width = 4;
  EXPECT_THROW(render_object(sq, prm), InputError);
  prm = RenderParams();
  prm.px_per_mm = 0;
  EXPECT_THROW(render_object(sq, prm), InputError);
  EXPECT_THROW(render_object({{0, 0}, {1, 1}}), InputError);
}
