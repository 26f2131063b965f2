#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/errors.h"
#include "vision/morphology.h"

using namespace vgrasp;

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
