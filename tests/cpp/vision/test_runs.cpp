// The run-length mask operations give the byte operations' pixels exactly: OpenCV's
// erode / dilate and flood fills, the chamfer distance's thresholds.
#include <gtest/gtest.h>

#include <cstdint>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "vision/morphology.h"
#include "vision/runs.h"

using namespace vgrasp;

namespace {

// Random masks: blobs with holes, spurs and single pixels (also on the image's edges), or
// noise, each made 0/255.
cv::Mat random_mask(cv::RNG& rng, int trial, int W, int H) {
  cv::Mat img(H, W, CV_8UC1, cv::Scalar(0));
  if (trial % 3 == 2) {
    rng.fill(img, cv::RNG::UNIFORM, 0, 2);
    img *= 255;
    return img;
  }
  for (int c = 0; c < 1 + trial % 6; ++c)
    cv::circle(img, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(1, 18), cv::Scalar(255), -1);
  for (int c = 0; c < 4; ++c)
    cv::circle(img, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(1, 5), cv::Scalar(0), -1);
  for (int c = 0; c < trial % 40; ++c) img.at<uchar>(rng.uniform(0, H), rng.uniform(0, W)) ^= 255;
  return img;
}

cv::Mat to_bytes(const RunMask& m) {
  cv::Mat out(m.height(), m.width(), CV_8UC1, cv::Scalar(0));
  m.paint(out);
  return out;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && (a.empty() || cv::countNonZero(a != b) == 0);
}

}  // namespace

// Runs from bytes and back, on widths around the 16- and 64-pixel blocks.
TEST(RunMask, BytesRoundTrip) {
  cv::RNG rng(1);
  for (int trial = 0; trial < 60; ++trial) {
    const int W = 1 + rng.uniform(0, 200), H = 1 + rng.uniform(0, 20);
    cv::Mat img = random_mask(rng, trial, W, H);
    if (trial % 5 == 0) img.setTo(255);
    cv::Mat grey(H, W, CV_8UC1);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 4);  // any non-zero value is set
    RunMask m;
    m.from_bytes(grey);
    EXPECT_TRUE(same(to_bytes(m), grey != 0)) << trial;
    m.from_bytes(img);
    ASSERT_TRUE(same(to_bytes(m), img)) << trial;
    const RunMoments mo = run_moments(m);
    const cv::Moments cm = cv::moments(img, true);
    EXPECT_EQ(mo.area, static_cast<long long>(cm.m00));
    EXPECT_EQ(mo.sum_x, static_cast<long long>(cm.m10));
    EXPECT_EQ(mo.sum_y, static_cast<long long>(cm.m01));
    if (mo.area > 0) {
      EXPECT_EQ(cv::Rect(mo.x_lo, mo.y_lo, mo.x_hi - mo.x_lo + 1, mo.y_hi - mo.y_lo + 1), cv::boundingRect(img));
    }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) ASSERT_EQ(m.test(x, y), img.at<uchar>(y, x) != 0);
    // A view into a larger image reads only its own pixels.
    cv::Mat big(H + 4, W + 9, CV_8UC1, cv::Scalar(255));
    img.copyTo(big(cv::Rect(3, 2, W, H)));
    m.from_bytes(big(cv::Rect(3, 2, W, H)));
    EXPECT_TRUE(same(to_bytes(m), img)) << trial;
    // Placed in a larger frame.
    m.from_bytes(img, 4, 1, W + 7, H + 3);
    cv::Mat framed(H + 3, W + 7, CV_8UC1, cv::Scalar(0));
    img.copyTo(framed(cv::Rect(4, 1, W, H)));
    EXPECT_TRUE(same(to_bytes(m), framed)) << trial;
  }
}

// Erosion and dilation by OpenCV's ellipses on a region of interest of the parent, as
// cv::erode / cv::dilate give them on that region (which read the parent around it).
TEST(RunMask, MorphologyMatchesOpenCV) {
  cv::RNG rng(3);
  RunScratch s;
  RunMask src, out;
  for (int trial = 0; trial < 60; ++trial) {
    const int W = 10 + rng.uniform(0, 90), H = 10 + rng.uniform(0, 90);
    const cv::Mat img = random_mask(rng, trial, W, H);
    const int x0 = rng.uniform(0, W / 2), y0 = rng.uniform(0, H / 2);
    const cv::Rect roi(x0, y0, rng.uniform(1, W - x0 + 1), rng.uniform(1, H - y0 + 1));
    for (int k : {1, 3, 5, 7, 11, 13, 17}) {
      const RowShape shape = ellipse_shape(k);
      const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(k, k));
      const int r = k / 2;
      const cv::Rect p = (roi + cv::Size(2 * r, 2 * r) - cv::Point(r, r)) & cv::Rect(0, 0, W, H);
      src.from_bytes(img(p));
      for (bool erode : {true, false}) {
        cv::Mat ref;
        if (erode) {
          cv::erode(img(roi), ref, kernel);
        } else {
          cv::dilate(img(roi), ref, kernel);
        }
        morph(src, shape, erode, roi.x - p.x, roi.y - p.y, roi.width, roi.height, out, s);
        ASSERT_TRUE(same(to_bytes(out), ref)) << "trial " << trial << " k " << k << " erode " << erode;
      }
    }
  }
}

// Any shape of centred rows (gaps between rows, empty rows at the ends, one row, none) as
// cv::erode / cv::dilate give it with the same kernel.
TEST(RunMask, AnyRowShapeMatchesOpenCV) {
  cv::RNG rng(4);
  RunScratch s;
  RunMask src, out;
  for (int trial = 0; trial < 150; ++trial) {
    const int W = 10 + rng.uniform(0, 70), H = 10 + rng.uniform(0, 70);
    const cv::Mat img = random_mask(rng, trial, W, H);
    const int r = rng.uniform(0, 6);
    RowShape shape(static_cast<std::size_t>(2 * r + 1));
    int wide = 0;
    for (int& h : shape) {
      h = rng.uniform(-1, 6);
      if (trial % 4 == 0 && h < 0) h = 0;  // no gaps
      wide = std::max(wide, h);
    }
    cv::Mat kernel(2 * r + 1, 2 * wide + 1, CV_8UC1, cv::Scalar(0));
    for (int i = 0; i <= 2 * r; ++i)
      if (shape[static_cast<std::size_t>(i)] >= 0)
        kernel(cv::Rect(wide - shape[static_cast<std::size_t>(i)], i, 2 * shape[static_cast<std::size_t>(i)] + 1, 1))
            .setTo(1);
    const int x0 = rng.uniform(0, W / 2), y0 = rng.uniform(0, H / 2);
    const cv::Rect roi(x0, y0, rng.uniform(1, W - x0 + 1), rng.uniform(1, H - y0 + 1));
    const int m = std::max(r, wide);
    const cv::Rect p = (roi + cv::Size(2 * m, 2 * m) - cv::Point(m, m)) & cv::Rect(0, 0, W, H);
    src.from_bytes(img(p));
    for (bool erode : {true, false}) {
      cv::Mat ref;
      if (cv::countNonZero(kernel) == 0) {  // OpenCV takes an empty kernel for a 3 x 3 one
        ref = cv::Mat(roi.size(), CV_8UC1, cv::Scalar(erode ? 255 : 0));
      } else if (erode) {
        cv::erode(img(roi), ref, kernel);
      } else {
        cv::dilate(img(roi), ref, kernel);
      }
      morph(src, shape, erode, roi.x - p.x, roi.y - p.y, roi.width, roi.height, out, s);
      ASSERT_TRUE(same(to_bytes(out), ref)) << "trial " << trial << " erode " << erode;
    }
  }
}

// OpenCV's ellipses are rows of centred runs (what morph and ellipse_shape assume).
TEST(RunMask, EllipseRowsAreCentredRuns) {
  for (int k = 1; k <= 41; k += 2) EXPECT_NO_THROW(ellipse_shape(k)) << k;
}

// The pixels within a chamfer distance of a mask (cv::distanceTransform, DIST_L2 with the
// 3 x 3 mask) are the mask dilated by chamfer_shape.
TEST(RunMask, ChamferShapeIsTheChamferDistancesThreshold) {
  cv::RNG rng(5);
  RunScratch s;
  RunMask src, out;
  for (int trial = 0; trial < 40; ++trial) {
    const int W = 5 + rng.uniform(0, 90), H = 5 + rng.uniform(0, 90);
    const cv::Mat img = random_mask(rng, trial, W, H);
    if (cv::countNonZero(img) == 0) continue;
    // OpenCV's float distance is its fixed-point value / 65536, exactly (below 256 px), so
    // times 65536 it is that integer again.
    cv::Mat not_img, dist;
    cv::bitwise_not(img, not_img);
    cv::distanceTransform(not_img, dist, cv::DIST_L2, cv::DIST_MASK_3, CV_32F);
    src.from_bytes(img);
    for (const double px : {0.0, 0.5, 1.0, 2.0, 3.0, 4.7, 6.0, 8.0, 13.0, 20.0}) {
      const std::int64_t limit = static_cast<std::int64_t>(px * kChamferOne);
      morph(src, chamfer_shape(limit), false, 0, 0, W, H, out, s);
      cv::Mat ref(H, W, CV_8UC1);
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x)
          ref.at<uchar>(y, x) = static_cast<double>(dist.at<float>(y, x)) * kChamferOne <= limit ? 255 : 0;
      ASSERT_TRUE(same(to_bytes(out), ref)) << "trial " << trial << " limit " << px;
    }
  }
}

// The 8-connected part holding a pixel, as cv::floodFill finds it; holes as a 4-connected
// fill of the outside leaves them.
TEST(RunMask, ComponentsAndHolesMatchFloodFill) {
  cv::RNG rng(7);
  RunScratch s;
  RunMask m;
  for (int trial = 0; trial < 80; ++trial) {
    const int W = 3 + rng.uniform(0, 90), H = 3 + rng.uniform(0, 90);
    const cv::Mat img = random_mask(rng, trial, W, H);
    const cv::Point seed(rng.uniform(0, W), rng.uniform(0, H));
    // keep_component
    cv::Mat ref = img.clone();
    if (ref.at<uchar>(seed)) {
      cv::Mat fm(H + 2, W + 2, CV_8UC1, cv::Scalar(0));
      cv::floodFill(ref, fm, seed, cv::Scalar(), nullptr, cv::Scalar(0), cv::Scalar(0),
                    8 | cv::FLOODFILL_MASK_ONLY | (255 << 8) | cv::FLOODFILL_FIXED_RANGE);
      fm(cv::Rect(1, 1, W, H)).copyTo(ref);
    }
    m.from_bytes(img);
    keep_component(m, seed.x, seed.y, s);
    ASSERT_TRUE(same(to_bytes(m), ref)) << "keep_component, trial " << trial;
    // fill_holes
    cv::Mat pad(H + 2, W + 2, CV_8UC1, cv::Scalar(0));
    img.copyTo(pad(cv::Rect(1, 1, W, H)));
    cv::floodFill(pad, cv::Point(0, 0), cv::Scalar(128), nullptr, cv::Scalar(0), cv::Scalar(0), 4);
    cv::compare(pad(cv::Rect(1, 1, W, H)), cv::Scalar(128), ref, cv::CMP_NE);
    m.from_bytes(img);
    fill_holes(m, s);
    ASSERT_TRUE(same(to_bytes(m), ref)) << "fill_holes, trial " << trial;
  }
}

// The fixed-range flood fill finds cv::floodFill's region and box, 4- and 8-connected, on
// smooth and noisy images, and says when the region reaches the image's border.
TEST(RunMask, FloodFillMatchesOpenCV) {
  cv::RNG rng(9);
  FloodScratch fs;
  RunMask m;
  int inside = 0, border = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int W = 2 + rng.uniform(0, 120), H = 2 + rng.uniform(0, 90);
    cv::Mat grey(H, W, CV_8UC1);
    rng.fill(grey, cv::RNG::UNIFORM, 0, 256);
    if (trial % 3 != 0) cv::GaussianBlur(grey, grey, cv::Size(0, 0), 1 + trial % 4);
    if (trial % 5 == 0) {  // an object on a background
      grey.setTo(200);
      for (int c = 0; c < 3; ++c)
        cv::circle(grey, cv::Point(rng.uniform(0, W), rng.uniform(0, H)), rng.uniform(1, 40), cv::Scalar(50), -1);
    }
    const cv::Point seed(rng.uniform(0, W), rng.uniform(0, H));
    const int g0 = grey.at<uchar>(seed), lo = rng.uniform(0, 30), up = rng.uniform(0, 30);
    for (int conn : {4, 8}) {
      cv::Mat fm(H + 2, W + 2, CV_8UC1, cv::Scalar(0));
      cv::Rect ref_box;
      cv::floodFill(grey, fm, seed, cv::Scalar(), &ref_box, cv::Scalar(lo), cv::Scalar(up),
                    conn | cv::FLOODFILL_MASK_ONLY | (255 << 8) | cv::FLOODFILL_FIXED_RANGE);
      const cv::Mat ref = fm(cv::Rect(1, 1, W, H));
      const bool ref_inside = ref_box.x > 0 && ref_box.y > 0 && ref_box.br().x < W && ref_box.br().y < H;
      cv::Rect box;
      const bool ok = flood_fill(grey, seed, g0 - lo, g0 + up, conn, m, box, fs);
      ASSERT_EQ(ok, ref_inside) << "trial " << trial << " conn " << conn;
      if (!ok) {
        ++border;
        continue;
      }
      ++inside;
      EXPECT_EQ(box, ref_box) << "trial " << trial;
      ASSERT_TRUE(same(to_bytes(m), ref)) << "trial " << trial << " conn " << conn;
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(border, 100);
}
