// §4 segmentation: seeded flood fill, median filter, centre of mass; bad inputs.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "../test_support.h"
#include "core/errors.h"
#include "sim/objects.h"
#include "vision/image_io.h"
#include "vision/segmentation.h"

using namespace vgrasp;

namespace {

struct SegCase {
  const char* object;
  double angle;
  bool dark;
  bool colour;
};

void check_segmentation(const SegCase& c) {
  SCOPED_TRACE(std::string(c.object) + " angle " + std::to_string(c.angle) + (c.dark ? " dark" : " light") +
               (c.colour ? " colour" : " grey"));
  RenderParams prm;
  prm.angle_rad = c.angle;
  prm.dark_object = c.dark;
  prm.colour = c.colour;
  const RenderedObject ro = render_object(object_spec(c.object).outline_mm, prm);
  const cv::Mat grey = to_grey(ro.image);
  Segmenter segmenter;
  const Segmentation& seg = segmenter.segment(grey, ro.centroid_px);

  // Centre of mass within half a pixel of the true area centroid.
  EXPECT_LT((seg.centroid - ro.centroid_px).norm(), 0.5)
      << "centroid " << seg.centroid.transpose() << " true " << ro.centroid_px.transpose();

  // Area close to the true area (the edge pixels are split by the flood tolerance).
  const double true_area = std::abs(signed_area(ro.outline_px));
  EXPECT_NEAR(static_cast<double>(seg.area_px), true_area, 0.02 * true_area);
  EXPECT_EQ(seg.area_px, cv::countNonZero(seg.mask));

  // The mask: full image size, 0/255, inside the true outline up to the boundary pixels.
  ASSERT_EQ(seg.mask.size(), grey.size());
  ASSERT_EQ(seg.mask.type(), CV_8UC1);
  double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
  for (const Vec2& p : ro.outline_px) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const cv::Rect box = cv::Rect(cv::Point(static_cast<int>(x0) - 3, static_cast<int>(y0) - 3),
                                cv::Point(static_cast<int>(x1) + 4, static_cast<int>(y1) + 4)) &
                       cv::Rect(0, 0, grey.cols, grey.rows);
  EXPECT_EQ(cv::countNonZero(seg.mask(box)), cv::countNonZero(seg.mask)) << "mask pixels far outside the object";
  int wrong = 0;
  for (int y = box.y; y < box.y + box.height; ++y)
    for (int x = box.x; x < box.x + box.width; ++x) {
      const uchar m = seg.mask.at<uchar>(y, x);
      ASSERT_TRUE(m == 0 || m == 255);
      const Vec2 p(x, y);
      const double d = distance_to_polyline(ro.outline_px, p);
      if (d < 1.0) continue;  // boundary pixels may go either way
      double corner = 1e300;
      for (const Vec2& v : ro.outline_px) corner = std::min(corner, (v - p).norm());
      if (corner < 3.0) continue;  // the median filter rounds corners off
      if ((m != 0) != point_in_polygon(ro.outline_px, p)) ++wrong;
    }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(seg.bbox, cv::boundingRect(seg.mask));
  EXPECT_EQ(seg.seed_grey, grey.at<uchar>(static_cast<int>(std::lround(ro.centroid_px.y())),
                                          static_cast<int>(std::lround(ro.centroid_px.x()))));
}

RenderedObject square_image() { return render_object(object_spec("square").outline_mm); }

}  // namespace

TEST(Segmentation, SquareCentroidWithinHalfPixel) { check_segmentation({"square", 0.0, true, true}); }
TEST(Segmentation, RotatedSquareCentroidWithinHalfPixel) { check_segmentation({"square", 0.3, true, false}); }
TEST(Segmentation, CircleCentroidWithinHalfPixel) { check_segmentation({"circle", 0.0, true, true}); }
TEST(Segmentation, LightCircleOnDarkTable) { check_segmentation({"circle", 0.0, false, false}); }
TEST(Segmentation, LightSquareOnDarkTable) { check_segmentation({"square", 0.5, false, true}); }

TEST(Segmentation, OffCentreObject) {
  RenderParams prm;
  prm.centre_x = 180.25;
  prm.centre_y = 300.75;
  const RenderedObject ro = render_object(object_spec("circle").outline_mm, prm);
  EXPECT_EQ(ro.centroid_px, Vec2(180.25, 300.75));
  Segmenter segmenter;
  const Segmentation& seg = segmenter.segment(to_grey(ro.image), ro.centroid_px + Vec2(20, -15));  // any seed inside
  EXPECT_LT((seg.centroid - ro.centroid_px).norm(), 0.5);
}

TEST(Segmentation, SegmenterIsReusable) {
  Segmenter segmenter;
  const RenderedObject a = render_object(object_spec("square").outline_mm);
  const RenderedObject b = render_object(object_spec("circle").outline_mm);
  const Vec2 ca = segmenter.segment(to_grey(a.image), a.centroid_px).centroid;
  const Vec2 cb = segmenter.segment(to_grey(b.image), b.centroid_px).centroid;
  const Vec2 ca2 = segmenter.segment(to_grey(a.image), a.centroid_px).centroid;
  EXPECT_EQ(ca, ca2);
  EXPECT_LT((cb - b.centroid_px).norm(), 0.5);
}

TEST(Segmentation, ConfigurationVariants) {
  const RenderedObject ro = render_object(object_spec("pentagon").outline_mm);
  const cv::Mat grey = to_grey(ro.image);
  Segmenter def;
  const long long area = def.segment(grey, ro.centroid_px).area_px;
  for (int variant = 0; variant < 4; ++variant) {
    SCOPED_TRACE(variant);
    VisionConfig cfg;
    if (variant == 0) {  // neighbour to neighbour: a small tolerance, or it leaks through the blurred edge
      cfg.flood_range = "floating";
      cfg.flood_tolerance = 12;
    }
    if (variant == 1) cfg.connectivity = 8;
    if (variant == 2) cfg.median_size = 1;
    if (variant == 3) cfg.flood_tolerance = 80;
    Segmenter s(cfg);
    const Segmentation& seg = s.segment(grey, ro.centroid_px);
    EXPECT_LT((seg.centroid - ro.centroid_px).norm(), 0.5);
    EXPECT_NEAR(static_cast<double>(seg.area_px), static_cast<double>(area), 0.02 * static_cast<double>(area));
  }
  // A tolerance of 0 on a noisy image grows (almost) nothing from the seed.
  VisionConfig tight;
  tight.flood_tolerance = 0;
  Segmenter s(tight);
  EXPECT_THROW(s.segment(grey, ro.centroid_px), InputError);
}

TEST(Segmentation, SeedOutsideImage) {
  const cv::Mat grey = to_grey(square_image().image);
  Segmenter segmenter;
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(-1, 100)), InputError, "outside");
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(640, 100)), InputError, "outside");
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(100, 480)), InputError, "outside");
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(100, -3.7)), InputError, "outside");
  EXPECT_THROW(segmenter.segment(grey, Vec2(std::nan(""), 100)), InputError);
}

TEST(Segmentation, SeedOnBackground) {
  const cv::Mat grey = to_grey(square_image().image);
  Segmenter segmenter;
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(10, 10)), InputError, "background");
  VG_EXPECT_THROW_MSG(segmenter.segment(grey, Vec2(630, 470)), InputError, "background");
}

TEST(Segmentation, ObjectCutByTheImageBorderIsRefused) {
  RenderParams prm;
  prm.centre_x = 30;  // radius 96 px: the disk runs off the left edge
  const RenderedObject ro = render_object(object_spec("circle").outline_mm, prm);
  Segmenter segmenter;
  EXPECT_THROW(segmenter.segment(to_grey(ro.image), Vec2(40, 240)), InputError);
}

TEST(Segmentation, RegionTooSmall) {
  const RenderedObject ro = square_image();
  VisionConfig cfg;
  cfg.min_area_px = 1000000;
  Segmenter segmenter(cfg);
  VG_EXPECT_THROW_MSG(segmenter.segment(to_grey(ro.image), ro.centroid_px), InputError, "min_area_px");
  // A tiny object on the default threshold.
  RenderParams prm;
  prm.px_per_mm = 0.3;  // 42 mm -> 12.6 px: about 160 px of area < 400
  const RenderedObject small = render_object(object_spec("square").outline_mm, prm);
  Segmenter def;
  EXPECT_THROW(def.segment(to_grey(small.image), small.centroid_px), InputError);
}

TEST(Segmentation, EmptyAndWrongTypeImages) {
  Segmenter segmenter;
  VG_EXPECT_THROW_MSG(segmenter.segment(cv::Mat(), Vec2(0, 0)), InputError, "grey");
  const RenderedObject ro = square_image();  // RGB
  EXPECT_THROW(segmenter.segment(ro.image, ro.centroid_px), InputError);
  cv::Mat wide;
  to_grey(ro.image).convertTo(wide, CV_16U);
  EXPECT_THROW(segmenter.segment(wide, ro.centroid_px), InputError);
  cv::Mat f;
  to_grey(ro.image).convertTo(f, CV_32F);
  EXPECT_THROW(segmenter.segment(f, ro.centroid_px), InputError);
}

TEST(ToGrey, ConvertsAndRejects) {
  const RenderedObject ro = square_image();
  const cv::Mat g = to_grey(ro.image);
  ASSERT_EQ(g.type(), CV_8UC1);
  ASSERT_EQ(g.size(), ro.image.size());
  // RGB order: a pure red pixel has the luma of red (0.299), not of blue (0.114).
  cv::Mat red(4, 4, CV_8UC3, cv::Scalar(255, 0, 0));
  EXPECT_NEAR(to_grey(red).at<uchar>(0, 0), 76, 1);
  EXPECT_NEAR(to_grey(red, false).at<uchar>(0, 0), 29, 1);
  cv::Mat rgba(4, 4, CV_8UC4, cv::Scalar(255, 0, 0, 255));
  EXPECT_NEAR(to_grey(rgba).at<uchar>(0, 0), 76, 1);
  const cv::Mat grey_in(3, 3, CV_8UC1, cv::Scalar(9));
  EXPECT_EQ(to_grey(grey_in).at<uchar>(1, 1), 9);
  EXPECT_THROW(to_grey(cv::Mat()), InputError);
  EXPECT_THROW(to_grey(cv::Mat(4, 4, CV_8UC2, cv::Scalar(0))), InputError);
  EXPECT_THROW(to_grey(cv::Mat(4, 4, CV_16UC1, cv::Scalar(0))), InputError);
  EXPECT_THROW(to_grey(cv::Mat(4, 4, CV_32FC3, cv::Scalar(0))), InputError);
}
