// The vision pipeline's multi-resolution path (vision.working_size_px): the reduction
// factor, block means, results identical to the bit at or below the working size, and
// contour, centre of mass and area of a large render against the true outline.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "../test_support.h"
#include "core/errors.h"
#include "grasp/planner.h"
#include "sim/objects.h"
#include "vision/contour.h"
#include "vision/image_io.h"
#include "vision/pipeline.h"
#include "vision/segmentation.h"

using namespace vgrasp;
using vgrasp::test::angle_deg;
using vgrasp::test::distance_stats;
using vgrasp::test::median;
using vgrasp::test::nearest_edge;

namespace {

/// The reference block mean: each block's pixels summed in 64 bits, rounded half up.
cv::Mat naive_block_mean(const cv::Mat& g, int f) {
  const int w = (g.cols + f - 1) / f, h = (g.rows + f - 1) / f;
  cv::Mat out(h, w, CV_8UC1);
  for (int by = 0; by < h; ++by)
    for (int bx = 0; bx < w; ++bx) {
      std::uint64_t s = 0, n = 0;
      for (int y = by * f; y < std::min(g.rows, by * f + f); ++y)
        for (int x = bx * f; x < std::min(g.cols, bx * f + f); ++x) {
          s += g.at<uchar>(y, x);
          ++n;
        }
      out.at<uchar>(by, bx) = static_cast<uchar>((2 * s + n) / (2 * n));
    }
  return out;
}

cv::Mat random_grey(int rows, int cols, unsigned seed) {
  cv::Mat g(rows, cols, CV_8UC1);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < cols; ++x) g.at<uchar>(y, x) = static_cast<uchar>(u(rng));
  return g;
}

bool same_mat(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

/// One scene rendered at `scale` times the 640x480 camera's resolution (grey).
struct Scene {
  RenderedObject ro;
  cv::Mat grey;
};

const Scene& scene(const std::string& object, int scale) {
  static std::map<std::pair<std::string, int>, Scene> cache;
  auto it = cache.find({object, scale});
  if (it != cache.end()) return it->second;
  RenderParams prm;
  prm.width = 640 * scale;
  prm.height = 480 * scale;
  prm.px_per_mm = 4.0 * scale;
  prm.angle_rad = 0.3;
  prm.colour = false;
  Scene s;
  s.ro = render_object(object_spec(object).outline_mm, prm);
  s.grey = s.ro.image;
  return cache.emplace(std::make_pair(object, scale), std::move(s)).first->second;
}

}  // namespace

TEST(ReductionFactor, LargestIntegerFactorThatKeepsTheWorkingSize) {
  EXPECT_EQ(reduction_factor(640, 480, 640), 1);
  EXPECT_EQ(reduction_factor(480, 640, 640), 1);
  EXPECT_EQ(reduction_factor(100, 80, 640), 1);
  EXPECT_EQ(reduction_factor(641, 480, 640), 1);
  EXPECT_EQ(reduction_factor(800, 600, 640), 1);  // never coarser than the working size
  EXPECT_EQ(reduction_factor(1279, 960, 640), 1);
  EXPECT_EQ(reduction_factor(1280, 960, 640), 2);
  EXPECT_EQ(reduction_factor(1919, 960, 640), 2);
  EXPECT_EQ(reduction_factor(3840, 2880, 640), 6);
  EXPECT_EQ(reduction_factor(2880, 3840, 640), 6);  // the larger side decides
  EXPECT_EQ(reduction_factor(3841, 2880, 640), 6);
  EXPECT_EQ(reduction_factor(3840, 2880, 1000), 3);
  EXPECT_EQ(reduction_factor(3840, 2880, 0), 1);  // 0: never reduce
  for (int side = 161; side < 5000; side += 37) {
    const int f = reduction_factor(side, 10, 160);
    EXPECT_GE(side / f, 160) << side;        // the level keeps the working size
    EXPECT_LT(side / (f + 1), 160) << side;  // and f + 1 would not
  }
}

TEST(BlockMean, MatchesTheReferenceIncludingPartialBlocks) {
  std::vector<std::uint16_t> scratch;
  cv::Mat out;
  for (int f : {1, 2, 3, 6, 7, 15, 16, 40}) {
    SCOPED_TRACE(f);
    for (const cv::Size sz : {cv::Size(37, 23), cv::Size(48, 36), cv::Size(5, 3), cv::Size(1, 40)}) {
      const cv::Mat g = random_grey(sz.height, sz.width, static_cast<unsigned>(f * 1000 + sz.width));
      block_mean(g, f, out, scratch);
      EXPECT_TRUE(same_mat(out, naive_block_mean(g, f))) << sz;
    }
  }
}

TEST(BlockMean, ExactValuesAndRounding) {
  // 3 x 5, f = 2: blocks {1,2,3,4} = 2.5 -> 3 (half up), {5,6,7,8}... and partial ones.
  const cv::Mat g = (cv::Mat_<uchar>(3, 5) << 1, 2, 5, 6, 9,  //
                     3, 4, 7, 8, 10,                          //
                     0, 255, 100, 101, 7);
  std::vector<std::uint16_t> scratch;
  cv::Mat out;
  block_mean(g, 2, out, scratch);
  ASSERT_EQ(out.rows, 2);
  ASSERT_EQ(out.cols, 3);
  EXPECT_EQ(out.at<uchar>(0, 0), 3);    // 10 / 4 = 2.5
  EXPECT_EQ(out.at<uchar>(0, 1), 7);    // 26 / 4 = 6.5
  EXPECT_EQ(out.at<uchar>(0, 2), 10);   // 19 / 2 = 9.5 (the last column's blocks are 1 wide)
  EXPECT_EQ(out.at<uchar>(1, 0), 128);  // 255 / 2 = 127.5
  EXPECT_EQ(out.at<uchar>(1, 1), 101);  // 201 / 2 = 100.5
  EXPECT_EQ(out.at<uchar>(1, 2), 7);    // one pixel
  // Constant images stay constant, at every factor, also where the sums pass 16 bits.
  const cv::Mat white(300, 610, CV_8UC1, cv::Scalar(255));  // 257 rows of 255: 65535
  for (int f : {2, 15, 16, 257, 258, 300, 700}) {
    block_mean(white, f, out, scratch);
    EXPECT_EQ(out.cols, (610 + f - 1) / f);
    EXPECT_EQ(cv::countNonZero(out != 255), 0) << f;
  }
}

TEST(BlockMean, RefusesBadInput) {
  std::vector<std::uint16_t> scratch;
  cv::Mat out;
  VG_EXPECT_THROW_MSG(block_mean(cv::Mat(), 2, out, scratch), InputError, "block_mean");
  VG_EXPECT_THROW_MSG(block_mean(cv::Mat(4, 4, CV_8UC3, cv::Scalar(0)), 2, out, scratch), InputError, "block_mean");
  VG_EXPECT_THROW_MSG(block_mean(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), 0, out, scratch), InputError, "block_mean");
}

TEST(VisionPipeline, AtOrBelowTheWorkingSizeIdenticalToSegmenterAndExtractor) {
  // 640 x 480 with the default working size, and a 1280 x 960 image with working_size_px = 0
  // and with working_size_px = 1280: the image is segmented as it is.
  struct Case {
    int scale, working;
  };
  for (const Case cs : {Case{1, 640}, Case{2, 0}, Case{2, 1280}}) {
    SCOPED_TRACE(cs.scale * 1000 + cs.working);
    const Scene& sc = scene("hexagon", cs.scale);
    VisionConfig cfg;
    cfg.working_size_px = cs.working;
    Segmenter segmenter(cfg);
    ContourExtractor extractor(cfg);
    const Segmentation seg = segmenter.segment(sc.grey, sc.ro.centroid_px);
    const Contour ref = extractor.extract(sc.grey, seg);
    VisionPipeline pipe(cfg);
    const Contour c = pipe.analyse(sc.grey, sc.ro.centroid_px);
    EXPECT_EQ(pipe.factor(), 1);
    ASSERT_EQ(c.size(), ref.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      ASSERT_EQ(c.points()[k], ref.points()[k]) << k;
      ASSERT_EQ(c.normals()[k], ref.normals()[k]) << k;
    }
    EXPECT_EQ(c.centroid(), ref.centroid());
    EXPECT_EQ(pipe.segmentation().area_px, seg.area_px);
    EXPECT_EQ(pipe.segmentation().centroid, seg.centroid);
    EXPECT_EQ(pipe.segmentation().bbox, seg.bbox);
    EXPECT_TRUE(same_mat(pipe.segmentation().mask, seg.mask));
    EXPECT_EQ(pipe.object_grey(), extractor.object_grey());
    EXPECT_EQ(pipe.background_grey(), extractor.background_grey());
  }
}

// The same scene at 640 x 480 and at 3840 x 2880 (six times the resolution): contour,
// centre of mass and area agree with the true outline, in full-resolution pixels.
class LargeImage : public ::testing::TestWithParam<std::string> {};

TEST_P(LargeImage, AgreesWithTheTrueOutline) {
  const std::string object = GetParam();
  std::size_t samples_small = 0;
  for (int scale : {1, 6}) {
    SCOPED_TRACE(scale);
    const Scene& sc = scene(object, scale);
    VisionPipeline pipe;
    const Contour c = pipe.analyse(sc.grey, sc.ro.centroid_px);
    EXPECT_EQ(pipe.factor(), scale);
    const Polygon& truth = sc.ro.outline_px;
    const Vec2 true_c = area_centroid(truth);
    const double true_a = std::abs(signed_area(truth));
    // Every contour sample near the true edge: within 1 px away from the corners; at a
    // corner a sample may lie on the chord between two samples either side of it (the
    // contour is a polygon with the samples the planner needs: 6 px apart at 6x, as 1 px
    // apart at 1x), which cuts a corner by a fraction of the spacing; at 1x the smoothing's
    // rounding of the corners is of the same size.
    const double spacing = c.length() / static_cast<double>(c.size());
    double max_far = 0, max_all = 0, mean = 0;
    for (const Vec2& p : c.points()) {
      const double dist = distance_to_polyline(truth, p);
      double corner = 1e300;
      for (const Vec2& v : truth) corner = std::min(corner, (p - v).norm());
      if (corner > 1.5 * spacing) max_far = std::max(max_far, dist);
      max_all = std::max(max_all, dist);
      mean += dist / static_cast<double>(c.size());
    }
    EXPECT_LT(max_far, 1.0) << "a contour sample away from the corners more than 1 px from the true edge";
    EXPECT_LT(max_all, scale == 1 ? 1.0 : 0.5 * spacing);
    EXPECT_LT(mean, 0.1);
    if (scale > 1) {
      // The refined outline itself (before resampling) lies on the true edge, corners too.
      const Polygon& refined = pipe.refined_outline();
      ASSERT_GT(refined.size(), c.size() / 2);
      EXPECT_LT(distance_stats(refined, truth).max, 0.5);
    } else {
      EXPECT_TRUE(pipe.refined_outline().empty());
    }
    EXPECT_LT((c.centroid() - true_c).norm(), 0.5);
    EXPECT_LT((pipe.segmentation().centroid - true_c).norm(), 0.5);
    EXPECT_NEAR(static_cast<double>(pipe.segmentation().area_px) / true_a, 1.0, 0.01);
    EXPECT_NEAR(std::abs(signed_area(c.points())) / true_a, 1.0, 0.01);
    // Normals: median angle to the true outward normal away from the corners.
    std::vector<double> errs;
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Vec2& p = c.points()[k];
      Vec2 n;
      double corner;
      nearest_edge(truth, p, n, corner);
      if (corner > 5.0 * scale) errs.push_back(angle_deg(c.normals()[k], n));
    }
    ASSERT_FALSE(errs.empty());
    EXPECT_LT(median(errs), 2.0);
    // The contour has the samples the planner needs, not six times as many.
    if (scale == 1) {
      samples_small = c.size();
    } else {
      EXPECT_NEAR(static_cast<double>(c.size()), static_cast<double>(samples_small), 0.03 * samples_small);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Objects, LargeImage, ::testing::Values("hexagon", "star"));

// A camera with six times the pixels and the same optics (blur 6x as wide, in its pixels),
// the object off-centre where the light falls off, dark on light and light on dark: the
// large image's contour, centre of mass and area, in the small image's pixels, are no
// worse than the 640 x 480 image's of the same scene.
struct SceneVariant {
  std::string object;
  bool dark;
};

class LargeImageVsSmall : public ::testing::TestWithParam<SceneVariant> {};

TEST_P(LargeImageVsSmall, NoWorseThanTheSmallImage) {
  const SceneVariant v = GetParam();
  struct Errors {
    double mean, max, centroid, area;
  };
  Errors e[2];
  for (int i = 0; i < 2; ++i) {
    const int scale = i == 0 ? 1 : 6;
    RenderParams prm;
    prm.width = 640 * scale;
    prm.height = 480 * scale;
    prm.px_per_mm = 4.0 * scale;
    prm.angle_rad = -0.5;
    prm.centre_x = 200.0 * scale;
    prm.centre_y = 170.0 * scale;
    prm.blur_sigma_px = 0.8 * scale;
    prm.dark_object = v.dark;
    prm.colour = false;
    prm.seed = 7;
    const RenderedObject ro = render_object(object_spec(v.object).outline_mm, prm);
    VisionPipeline pipe;
    const Contour c = pipe.analyse(ro.image, ro.centroid_px);
    ASSERT_EQ(pipe.factor(), scale);
    const auto d = distance_stats(c.points(), ro.outline_px);
    const double true_a = std::abs(signed_area(ro.outline_px));
    e[i] = {d.mean / scale, d.max / scale, (c.centroid() - area_centroid(ro.outline_px)).norm() / scale,
            std::abs(static_cast<double>(pipe.segmentation().area_px) / true_a - 1.0)};
  }
  SCOPED_TRACE(::testing::Message() << "640x480: mean " << e[0].mean << " max " << e[0].max << " centroid "
                                    << e[0].centroid << "; 3840x2880 in 640x480 px: mean " << e[1].mean << " max "
                                    << e[1].max << " centroid " << e[1].centroid);
  EXPECT_LT(e[1].mean, e[0].mean + 0.02);
  EXPECT_LT(e[1].max, e[0].max + 0.25);
  EXPECT_LT(e[1].centroid, e[0].centroid + 0.06);
  EXPECT_LT(e[1].centroid, 0.25);
  EXPECT_LT(e[1].area, std::min(0.01, e[0].area + 0.001));
}

INSTANTIATE_TEST_SUITE_P(Scenes, LargeImageVsSmall,
                         ::testing::Values(SceneVariant{"star", true}, SceneVariant{"star", false},
                                           SceneVariant{"cross", true}, SceneVariant{"cross", false}),
                         [](const ::testing::TestParamInfo<SceneVariant>& info) {
                           return info.param.object + (info.param.dark ? "_dark" : "_light");
                         });

TEST(VisionPipeline, LargeImageErrorsSpeakOfTheImage) {
  const Scene& sc = scene("hexagon", 6);
  VisionPipeline pipe;
  VG_EXPECT_THROW_MSG(pipe.analyse(sc.grey, Vec2(5000, 10)), InputError, "lies outside the 3840x2880 image");
  VG_EXPECT_THROW_MSG(pipe.analyse(sc.grey, Vec2(3839.6, 10)), InputError, "lies outside the 3840x2880 image");
  VG_EXPECT_THROW_MSG(pipe.analyse(sc.grey, Vec2(10, 10)), InputError, "reaches the image border");
  VG_EXPECT_THROW_MSG(pipe.analyse(sc.grey, Vec2(std::nan(""), 10)), InputError, "finite");
  // A valid call after the errors still works.
  EXPECT_GT(pipe.analyse(sc.grey, sc.ro.centroid_px).size(), 100u);
}

TEST(VisionPipeline, PlannerPlansOnALargeImage) {
  const Scene& sc = scene("hexagon", 6);
  Planner planner{Config{}};
  const PlanResult r = planner.plan_image(sc.grey, sc.ro.centroid_px);
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.frame[2], 3840.0);
  EXPECT_EQ(r.frame[3], 2880.0);
  EXPECT_NEAR(static_cast<double>(r.area_px) / std::abs(signed_area(sc.ro.outline_px)), 1.0, 0.01);
  EXPECT_LT((r.contour.centroid() - area_centroid(sc.ro.outline_px)).norm(), 0.5);
}
