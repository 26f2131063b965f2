#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "vision/morphology.h"

using namespace vgrasp;

// The row-wise ellipse filter gives cv::erode / cv::dilate's pixels exactly, on regions of
// interest anywhere in the parent (touching its edges too), on binary masks and on grey noise.
TEST(EllipseMorphology, MatchesOpenCV) {
  cv::RNG rng(3);
  EllipseMorphology m;
  int cases = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int W = 20 + rng.uniform(0, 60), H = 20 + rng.uniform(0, 60);
    cv::Mat img(H, W, CV_8UC1);
    if (trial % 2 == 0) {  // a blob mask with holes and spurs
      img.setTo(0);
      for (int c = 0; c < 6; ++c)
        cv::circle(img, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(2, 15), cv::Scalar(255), -1);
      for (int c = 0; c < 30; ++c) img.at<uchar>(rng.uniform(0, H), rng.uniform(0, W)) ^= 255;
    } else {
      rng.fill(img, cv::RNG::UNIFORM, 0, 256);
    }
    const int x0 = rng.uniform(0, W / 2), y0 = rng.uniform(0, H / 2);
    const cv::Rect roi(x0, y0, rng.uniform(1, W - x0 + 1), rng.uniform(1, H - y0 + 1));
    for (int k : {1, 3, 5, 7, 11, 13}) {
      const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
      for (bool erode : {true, false}) {
        cv::Mat ref, ours;
        if (erode)
          cv::erode(img(roi), ref, kernel);
        else
          cv::dilate(img(roi), ref, kernel);
        m.apply(img, roi, k, erode, ours);
        ASSERT_EQ(ours.size(), ref.size());
        ASSERT_EQ(cv::norm(ours, ref, cv::NORM_INF), 0.0) << "trial " << trial << " k " << k << " erode " << erode;
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 40 * 6 * 2);
}

// The chamfer distance is OpenCV's (DIST_L2, DIST_MASK_3) value for value.
TEST(ChamferDistance, MatchesOpenCV) {
  cv::RNG rng(5);
  std::vector<std::int32_t> scratch;
  for (int trial = 0; trial < 30; ++trial) {
    const int W = 5 + rng.uniform(0, 90), H = 5 + rng.uniform(0, 90);
    cv::Mat src(H, W, CV_8UC1, cv::Scalar(0));
    for (int c = 0; c < 1 + trial % 5; ++c)
      cv::circle(src, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(0, 20), cv::Scalar(255), -1);
    for (int c = 0; c < trial; ++c) src.at<uchar>(rng.uniform(0, H), rng.uniform(0, W)) = 255;
    cv::Mat zero_on_sources, ref, ours;
    cv::bitwise_not(src, zero_on_sources);
    cv::distanceTransform(zero_on_sources, ref, cv::DIST_L2, cv::DIST_MASK_3, CV_32F);
    chamfer_distance(src, ours, scratch);
    int compared = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const float r = ref.at<float>(y, x);
        if (r > 1000.f) continue;  // only an image without sources is this far
        ASSERT_EQ(static_cast<float>(ours.at<std::int32_t>(y, x)) * (1.f / kChamferOne), r)
            << "trial " << trial << " at " << x << "," << y;
        ++compared;
      }
    EXPECT_EQ(compared, W * H) << trial;
  }
}

// The majority filter is cv::medianBlur on 0/255 masks, pixel for pixel, for every window
// (the byte-count path up to 15 px, the running sum above), thin masks and masks with
// pixels on every border included.
TEST(MajorityFilter, MatchesMedianBlur) {
  cv::RNG rng(11);
  std::vector<unsigned char> scratch;
  int cases = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int W = 1 + rng.uniform(0, 80), H = 1 + rng.uniform(0, 80);
    cv::Mat src(H, W, CV_8UC1, cv::Scalar(0));
    for (int c = 0; c < 1 + trial % 6; ++c)
      cv::circle(src, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(0, 25), cv::Scalar(255), -1);
    for (int c = 0; c < 3 * trial; ++c) src.at<uchar>(rng.uniform(0, H), rng.uniform(0, W)) ^= 255;
    for (int k : {1, 3, 5, 7, 9, 15, 17, 31}) {
      cv::Mat ref, ours;
      if (k <= 5 || (W >= k && H >= k)) {  // medianBlur's larger windows need 8-bit images of at least the window
        cv::medianBlur(src, ref, k);
      } else {
        continue;
      }
      majority_filter(src, ours, k, scratch);
      ASSERT_EQ(cv::norm(ours, ref, cv::NORM_INF), 0.0) << "trial " << trial << " k " << k << " " << W << "x" << H;
      ++cases;
    }
  }
  EXPECT_GT(cases, 150);
  cv::Mat bad(4, 4, CV_8UC1, cv::Scalar(0)), out;
  EXPECT_THROW(majority_filter(bad, out, 4, scratch), InputError);
}
