// §4 contour: sub-pixel accuracy against the renderer's true outline, the conventions
// of s (start, direction), outward normals, Contour::from_outline, bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"
#include "vision/contour.h"
#include "vision/image_io.h"
#include "vision/segmentation.h"

using namespace vgrasp;
using vgrasp::test::Analysed;
using vgrasp::test::angle_deg;
using vgrasp::test::distance_stats;
using vgrasp::test::nearest_edge;
using vgrasp::test::render_and_analyse;

namespace {

/// Checks every convention of a contour extracted from a rendered object.
void check_conventions(const Contour& c, const Polygon& truth) {
  ASSERT_GE(c.size(), 16u);
  ASSERT_EQ(c.points().size(), c.normals().size());
  // Counter-clockwise as displayed: negative signed area in the y-down frame.
  EXPECT_LT(signed_area(c.points()), 0.0);
  // s = 0 at the smallest y, then the smallest x.
  const Vec2 p0 = c.points()[0];
  for (const Vec2& p : c.points()) {
    ASSERT_LE(p0.y(), p.y());
    if (p.y() == p0.y()) {
      ASSERT_LE(p0.x(), p.x());
    }
  }
  EXPECT_EQ(c.point_at(0.0), p0);
  // Unit normals pointing out of the object.
  int inside = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    ASSERT_NEAR(c.normals()[k].norm(), 1.0, 1e-9) << k;
    if (point_in_polygon(truth, c.points()[k] + 3.0 * c.normals()[k])) ++inside;
  }
  EXPECT_EQ(inside, 0) << "normals pointing into the object";
  // Length and radii.
  EXPECT_NEAR(c.length(), perimeter(c.points()), 0.02 * c.length());
  double L = 0, l = std::numeric_limits<double>::infinity();
  for (const Vec2& p : c.points()) {
    L = std::max(L, (p - c.centroid()).norm());
    l = std::min(l, (p - c.centroid()).norm());
  }
  EXPECT_DOUBLE_EQ(c.max_radius(), L);
  EXPECT_DOUBLE_EQ(c.min_radius(), l);
}

void check_square_normals(const Analysed& a) {
  std::vector<double> errs;
  for (std::size_t k = 0; k < a.contour.size(); ++k) {
    Vec2 n;
    double corner;
    nearest_edge(a.ro.outline_px, a.contour.points()[k], n, corner);
    if (corner <= 5.0) continue;
    errs.push_back(angle_deg(a.contour.normals()[k], n));
  }
  ASSERT_GT(errs.size(), a.contour.size() / 2);
  EXPECT_LT(*std::max_element(errs.begin(), errs.end()), 3.0);
  EXPECT_LT(vgrasp::test::median(errs), 1.0);
}

}  // namespace

TEST(ContourExtraction, SquareSubPixelAccuracy) {
  const Analysed a = render_and_analyse(object_spec("square").outline_mm);
  const auto st = distance_stats(a.contour.points(), a.ro.outline_px);
  std::printf("square: mean contour error %.4f px, max %.4f px, %zu samples\n", st.mean, st.max, a.contour.size());
  EXPECT_LE(st.mean, 0.5);
  EXPECT_LE(st.mean, 0.15);  // much better than the requirement is expected
  EXPECT_LT(st.max, 1.5);
  check_conventions(a.contour, a.ro.outline_px);
  check_square_normals(a);
  // The true perimeter is 4 * 168 px; the blur rounds the corners off a little.
  EXPECT_NEAR(a.contour.length(), 4 * 168.0, 0.01 * 4 * 168.0);
}

TEST(ContourExtraction, RotatedSquareNormals) {
  RenderParams prm;
  prm.angle_rad = 0.35;
  const Analysed a = render_and_analyse(object_spec("square").outline_mm, prm);
  const auto st = distance_stats(a.contour.points(), a.ro.outline_px);
  EXPECT_LE(st.mean, 0.5);
  EXPECT_LT(st.max, 1.5);
  check_conventions(a.contour, a.ro.outline_px);
  check_square_normals(a);
}

TEST(ContourExtraction, CircleSubPixelAccuracyAndRadialNormals) {
  const Analysed a = render_and_analyse(object_spec("circle").outline_mm);
  const auto st = distance_stats(a.contour.points(), a.ro.outline_px);
  std::printf("circle: mean contour error %.4f px, max %.4f px, %zu samples\n", st.mean, st.max, a.contour.size());
  EXPECT_LE(st.mean, 0.5);
  EXPECT_LE(st.mean, 0.15);
  EXPECT_LT(st.max, 1.5);
  check_conventions(a.contour, a.ro.outline_px);
  std::vector<double> errs;
  for (std::size_t k = 0; k < a.contour.size(); ++k)
    errs.push_back(angle_deg(a.contour.normals()[k], a.contour.points()[k] - a.ro.centroid_px));
  EXPECT_LT(vgrasp::test::median(errs), 3.0);
  EXPECT_LT(*std::max_element(errs.begin(), errs.end()), 10.0);
  // Radius 24 mm at 4 px/mm; the contour's centroid is the segmentation's.
  EXPECT_NEAR(a.contour.max_radius(), 96.0, 1.0);
  EXPECT_NEAR(a.contour.min_radius(), 96.0, 1.0);
  EXPECT_EQ(a.contour.centroid(), a.seg.centroid);
  // s = 0 at the top of the circle; s = 1/4 at its left (counter-clockwise as displayed).
  // (On the flat top the noise moves the smallest-y sample by a pixel or two along x.)
  const Vec2 c = a.ro.centroid_px;
  EXPECT_LT((a.contour.point_at(0.0) - (c + Vec2(0, -96))).norm(), 3.0);
  EXPECT_LT((a.contour.point_at(0.25) - (c + Vec2(-96, 0))).norm(), 3.0);
  EXPECT_LT((a.contour.point_at(0.5) - (c + Vec2(0, 96))).norm(), 3.0);
  EXPECT_LT((a.contour.point_at(0.75) - (c + Vec2(96, 0))).norm(), 3.0);
}

TEST(ContourExtraction, AllObjectsAllRenderings) {
  for (const std::string& name : object_names()) {
    for (bool dark : {true, false}) {
      for (bool colour : {true, false}) {
        SCOPED_TRACE(name + (dark ? " dark-on-light" : " light-on-dark") + (colour ? " colour" : " grey"));
        RenderParams prm;
        prm.dark_object = dark;
        prm.colour = colour;
        Analysed a;
        ASSERT_NO_THROW(a = render_and_analyse(object_spec(name).outline_mm, prm));
        ASSERT_EQ(a.ro.image.channels(), colour ? 3 : 1);
        const auto st = distance_stats(a.contour.points(), a.ro.outline_px);
        if (dark && colour)
          std::printf("%-10s mean contour error %.4f px, max %.4f px, centroid error %.3f px\n", name.c_str(), st.mean,
                      st.max, (a.seg.centroid - a.ro.centroid_px).norm());
        EXPECT_LE(st.mean, 0.5);
        EXPECT_LT(signed_area(a.contour.points()), 0.0);
        EXPECT_LT((a.contour.centroid() - a.ro.centroid_px).norm(), 1.0);
        // The true outline is covered: every true vertex is near the contour (the blur cuts
        // sharp corners, the star's 36-degree points by up to ~3 px).
        for (const Vec2& v : a.ro.outline_px) EXPECT_LT(distance_to_polyline(a.contour.points(), v), 4.0);
        // Normals point outward (1 px out: concave corners allow no more for every sample).
        int inward = 0;
        for (std::size_t k = 0; k < a.contour.size(); ++k)
          if (point_in_polygon(a.ro.outline_px, a.contour.points()[k] + 1.0 * a.contour.normals()[k])) ++inward;
        EXPECT_LE(inward, static_cast<int>(a.contour.size() / 100)) << "normals pointing inward";
        if (dark) {
          EXPECT_LT(std::abs(a.contour.centroid().x() - a.ro.centroid_px.x()), 1.0);
        }
      }
    }
  }
}

TEST(ContourExtraction, OuterBoundaryOfAnObjectWithAHole) {
  // The rendered disk (radius 96 px, grey 55 on 200) with a light hole of radius 25 px
  // painted in with exact (16x16 supersampled) coverage: the contour is the outer rim.
  RenderParams prm;
  prm.colour = false;
  RenderedObject ro = render_object(object_spec("circle").outline_mm, prm);
  const Vec2 c = ro.centroid_px, h = c + Vec2(35, -25);
  const double rh = 25;
  for (int y = static_cast<int>(h.y() - rh - 2); y <= static_cast<int>(h.y() + rh + 2); ++y)
    for (int x = static_cast<int>(h.x() - rh - 2); x <= static_cast<int>(h.x() + rh + 2); ++x) {
      int in = 0;
      for (int j = 0; j < 16; ++j)
        for (int i = 0; i < 16; ++i)
          if ((Vec2(x - 0.5 + (i + 0.5) / 16, y - 0.5 + (j + 0.5) / 16) - h).norm() < rh) ++in;
      const double a = in / 256.0;
      uchar& px = ro.image.at<uchar>(y, x);
      px = cv::saturate_cast<uchar>((1 - a) * px + a * 200.0);
    }
  // With vision.fill_holes off, the hole is not part of the region: the centre of mass
  // moves away from it. By default the hole is filled: the centre of mass is the disk's.
  VisionConfig keep_holes;
  keep_holes.fill_holes = false;
  Segmenter segmenter(keep_holes);
  const Segmentation& seg = segmenter.segment(ro.image, c - Vec2(40, -20));
  EXPECT_LT(seg.centroid.x(), c.x() - 1.0);
  EXPECT_GT(seg.centroid.y(), c.y() + 1.0);
  Segmenter filling;
  const Segmentation& filled = filling.segment(ro.image, c - Vec2(40, -20));
  EXPECT_LT((filled.centroid - c).norm(), 0.3);
  EXPECT_NEAR(static_cast<double>(filled.area_px), M_PI * 96 * 96, 0.01 * M_PI * 96 * 96);
  EXPECT_GT(filled.area_px, seg.area_px + 1800);  // the hole's pi * 25^2 = 1963 px
  ContourExtractor ex;
  const Contour contour = ex.extract(ro.image, seg);
  EXPECT_LT(signed_area(contour.points()), 0.0);
  const auto st = distance_stats(contour.points(), ro.outline_px);
  EXPECT_LE(st.mean, 0.5);
  EXPECT_LT(st.max, 1.5);
  for (const Vec2& p : contour.points()) ASSERT_GT((p - c).norm(), 90.0) << "a sample on the hole";
  EXPECT_EQ(contour.centroid(), seg.centroid);
}

TEST(ContourExtraction, MeasuresGreyLevels) {
  ContourExtractor ex;
  const RenderedObject ro = render_object(object_spec("square").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Segmenter seg;
  ex.extract(grey, seg.segment(grey, ro.centroid_px));
  // Default rendering: object ~55, table ~200 near the centre (a little less with the vignette).
  EXPECT_NEAR(ex.object_grey(), 55.0, 8.0);
  EXPECT_NEAR(ex.background_grey(), 200.0, 20.0);
  EXPECT_GE(ex.raw_outline().size(), 100u);
}

TEST(ContourExtraction, BadInput) {
  const RenderedObject ro = render_object(object_spec("square").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Segmenter segmenter;
  const Segmentation seg = segmenter.segment(grey, ro.centroid_px);
  ContourExtractor ex;
  EXPECT_THROW(ex.extract(cv::Mat(), seg), InputError);
  EXPECT_THROW(ex.extract(ro.image, seg), InputError);  // colour, not grey
  cv::Mat half;
  cv::Mat(grey, cv::Rect(0, 0, 320, 240)).copyTo(half);
  EXPECT_THROW(ex.extract(half, seg), InputError);  // mask of another size
  // No contrast: a uniform image under a valid mask.
  const cv::Mat flat(grey.size(), CV_8UC1, cv::Scalar(128));
  VG_EXPECT_THROW_MSG(ex.extract(flat, seg), InputError, "grey levels");
}

// ---------------------------------------------------------------------------------
// Contour::from_outline

TEST(ContourFromOutline, ClockwiseInputIsReversedAndStartRotated) {
  // Clockwise as displayed (positive area), starting at the bottom-right corner.
  const Polygon cw{{10, 10}, {0, 10}, {0, 0}, {10, 0}};
  ASSERT_GT(signed_area(cw), 0.0);
  const Contour c = Contour::from_outline(cw, Vec2(5, 5), 1.0, 2.0);
  ASSERT_EQ(c.size(), 40u);
  EXPECT_LT(signed_area(c.points()), 0.0);
  // Smallest y is 0 for (0,0) and (10,0): the smaller x wins.
  EXPECT_EQ(c.points()[0], Vec2(0, 0));
  // Counter-clockwise as displayed from the top-left corner: down the left side.
  EXPECT_NEAR((c.points()[1] - Vec2(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point_at(0.125) - Vec2(0, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point_at(0.25) - Vec2(0, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point_at(0.5) - Vec2(10, 10)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point_at(0.625) - Vec2(10, 5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.point_at(0.875) - Vec2(5, 0)).norm(), 0.0, 1e-12);
  // Outward normals on each side.
  EXPECT_NEAR((c.normal_at(0.125) - Vec2(-1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.normal_at(0.375) - Vec2(0, 1)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.normal_at(0.625) - Vec2(1, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((c.normal_at(0.875) - Vec2(0, -1)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.length(), 40.0);
  EXPECT_EQ(c.centroid(), Vec2(5, 5));
  EXPECT_NEAR(c.max_radius(), 5.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(c.min_radius(), 5.0, 1e-12);
}

TEST(ContourFromOutline, SameContourWhateverStartAndDirection) {
  const Polygon base = vgrasp::test::circle_polygon(Vec2(50, 60), 30, 37, 0.3);
  const Contour ref = Contour::from_outline(base, Vec2(50, 60), 1.0, 6.0);
  for (int rot : {0, 5, 20}) {
    for (bool rev : {false, true}) {
      Polygon p = base;
      std::rotate(p.begin(), p.begin() + rot, p.end());
      if (rev) std::reverse(p.begin(), p.end());
      const Contour c = Contour::from_outline(p, Vec2(50, 60), 1.0, 6.0);
      ASSERT_EQ(c.size(), ref.size());
      for (std::size_t k = 0; k < c.size(); ++k) ASSERT_LT((c.points()[k] - ref.points()[k]).norm(), 1e-9) << k;
    }
  }
}

TEST(ContourFromOutline, ExplicitlyClosedOutlineAndDuplicates) {
  const Polygon open{{0, 0}, {0, 10}, {10, 10}, {10, 0}};
  const Polygon closed{{0, 0}, {0, 10}, {0, 10}, {10, 10}, {10, 0}, {0, 0}};
  const Contour a = Contour::from_outline(open, Vec2(5, 5), 1.0, 2.0);
  const Contour b = Contour::from_outline(closed, Vec2(5, 5), 1.0, 2.0);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_LT((a.points()[k] - b.points()[k]).norm(), 1e-12) << k;
    EXPECT_LT((a.normals()[k] - b.normals()[k]).norm(), 1e-12) << k;
  }
  EXPECT_DOUBLE_EQ(b.length(), 40.0);
}

TEST(ContourFromOutline, PointAtWrapsAndInterpolates) {
  const Contour c = Contour::from_outline(vgrasp::test::circle_polygon(Vec2(0, 0), 40, 100), Vec2(0, 0), 1.0, 6.0);
  for (double s : {0.0, 0.1, 0.25, 0.5, 0.999}) {  // s + 1 - 1 is s only up to rounding
    EXPECT_LT((c.point_at(s + 1.0) - c.point_at(s)).norm(), 1e-9) << s;
    EXPECT_LT((c.point_at(s - 1.0) - c.point_at(s)).norm(), 1e-9) << s;
    EXPECT_LT((c.point_at(s + 7.0) - c.point_at(s)).norm(), 1e-9) << s;
    EXPECT_LT((c.normal_at(s + 1.0) - c.normal_at(s)).norm(), 1e-9) << s;
  }
  EXPECT_EQ(c.point_at(1.25), c.point_at(0.25));  // exact in binary
  EXPECT_EQ(c.point_at(-0.75), c.point_at(0.25));
  EXPECT_EQ(c.point_at(1.0), c.point_at(0.0));
  const double N = static_cast<double>(c.size());
  for (std::size_t k = 0; k < c.size(); k += 7) EXPECT_LT((c.point_at(k / N) - c.points()[k]).norm(), 1e-9) << k;
  // Linear between samples.
  const Vec2 mid = c.point_at(3.5 / N);
  EXPECT_LT((mid - 0.5 * (c.points()[3] + c.points()[4])).norm(), 1e-9);
  // Just below 1 lies between the last sample and the first.
  const Vec2 end = c.point_at(std::nextafter(1.0, 0.0));
  EXPECT_LT((end - c.points()[0]).norm(), 1e-6);
  for (double s = 0; s < 1; s += 0.01) EXPECT_NEAR(c.normal_at(s).norm(), 1.0, 1e-12);
}

TEST(ContourFromOutline, UniformResampling) {
  const Polygon circ = vgrasp::test::circle_polygon(Vec2(100, 100), 50, 720);
  for (double spacing : {0.5, 1.0, 2.5}) {
    SCOPED_TRACE(spacing);
    const Contour c = Contour::from_outline(circ, Vec2(100, 100), spacing, 6.0);
    const double step = c.length() / static_cast<double>(c.size());
    EXPECT_NEAR(step, spacing, 0.01 * spacing);
    EXPECT_NEAR(c.length(), perimeter(circ), 1e-9);
    for (std::size_t k = 0; k < c.size(); ++k) {
      const double d = (c.points()[(k + 1) % c.size()] - c.points()[k]).norm();
      ASSERT_NEAR(d, step, 1e-3 * step) << k;
    }
    // Radial normals on a circle.
    for (std::size_t k = 0; k < c.size(); ++k)
      ASSERT_LT(angle_deg(c.normals()[k], c.points()[k] - Vec2(100, 100)), 0.05) << k;
  }
  // Square: uniform along the sides; a chord across a corner is shorter, never longer.
  const Contour sq = Contour::from_outline(vgrasp::test::square_polygon(Vec2(0, 0), 10.3), Vec2(0, 0), 1.0, 4.0);
  const double step = sq.length() / static_cast<double>(sq.size());
  for (std::size_t k = 0; k < sq.size(); ++k) {
    const double d = (sq.points()[(k + 1) % sq.size()] - sq.points()[k]).norm();
    ASSERT_LE(d, step + 1e-9);
    ASSERT_GE(d, step / std::sqrt(2.0) - 1e-9);
  }
}

TEST(ContourFromOutline, NormalWidthIsTheChordLength) {
  // Square of side 20, one sample per px, s = 0 at the corner (0, 0), then down the left
  // side. Sample 3 is 3 px below the corner. A chord of 4 px (samples 1..5) lies on the
  // side: normal (-1, 0). A chord of 10 px (samples -5..8) runs from (2, 0) on the top
  // side to (0, 8): tangent (-2, 8), normal (-8, -2) / sqrt(68).
  const Polygon sq{{0, 0}, {0, 20}, {20, 20}, {20, 0}};
  const Contour narrow = Contour::from_outline(sq, Vec2(10, 10), 1.0, 4.0);
  const Contour wide = Contour::from_outline(sq, Vec2(10, 10), 1.0, 10.0);
  ASSERT_EQ(narrow.size(), 80u);
  EXPECT_LT((narrow.points()[3] - Vec2(0, 3)).norm(), 1e-12);
  EXPECT_LT((narrow.normals()[3] - Vec2(-1, 0)).norm(), 1e-12);
  EXPECT_LT((wide.normals()[3] - Vec2(-8, -2) / std::sqrt(68.0)).norm(), 1e-12);
  // At the corner itself the chord is symmetric: the normal is the diagonal.
  EXPECT_LT((narrow.normals()[0] - Vec2(-1, -1) / std::sqrt(2.0)).norm(), 1e-12);
}

TEST(ContourFromOutline, RejectsBadOutlines) {
  EXPECT_THROW(Contour::from_outline({}, Vec2(0, 0), 1.0, 6.0), InputError);
  EXPECT_THROW(Contour::from_outline({{0, 0}, {1, 0}}, Vec2(0, 0), 1.0, 6.0), InputError);
  // Three points but only two distinct.
  EXPECT_THROW(Contour::from_outline({{0, 0}, {1, 0}, {1, 0}, {0, 0}}, Vec2(0, 0), 1.0, 6.0), InputError);
  // Non-finite values.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(Contour::from_outline({{0, 0}, {10, 0}, {nan, 10}}, Vec2(0, 0), 1.0, 6.0), InputError);
  EXPECT_THROW(Contour::from_outline({{0, 0}, {10, 0}, {10, inf}}, Vec2(0, 0), 1.0, 6.0), InputError);
  EXPECT_THROW(Contour::from_outline({{0, 0}, {10, 0}, {0, 10}}, Vec2(nan, 0), 1.0, 6.0), InputError);
  // Zero area.
  EXPECT_THROW(Contour::from_outline({{0, 0}, {5, 5}, {10, 10}}, Vec2(0, 0), 1.0, 6.0), InputError);
  // Spacing must be positive.
  EXPECT_THROW(Contour::from_outline({{0, 0}, {10, 0}, {0, 10}}, Vec2(0, 0), 0.0, 6.0), InputError);
  EXPECT_THROW(Contour::from_outline({{0, 0}, {10, 0}, {0, 10}}, Vec2(0, 0), -1.0, 6.0), InputError);
}
