// Erosion and dilation of an 8-bit image by OpenCV's elliptic structuring element, the
// same pixels as cv::erode / cv::dilate with cv::getStructuringElement(MORPH_ELLIPSE, k x k)
// on a region of interest of a larger image, at a fraction of the cost: the ellipse is
// taken row by row, each row a centred run, so the filter is a horizontal max (min) per
// distinct run width followed by a vertical max (min) over the kernel's rows, instead of
// one pass per kernel pixel. tests/cpp/vision/test_morphology.cpp checks it against OpenCV.
//
// The segmentation and the contour take their erosions, dilations and chamfer distances
// on run-length masks instead (vision/runs.h, a cost that follows the outline); the byte
// forms here are the references tests/cpp/vision/test_runs.cpp checks those against. The
// majority filter is the segmentation's median filter.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vgrasp {

class EllipseMorphology {
 public:
  /// dst = erode (or dilate) of parent(roi) by the k x k ellipse (k odd, >= 1). Pixels
  /// outside roi but inside `parent` count as they are, pixels outside `parent` do not
  /// count (OpenCV's default border for a region of interest). `parent` is CV_8UC1.
  void apply(const cv::Mat& parent, const cv::Rect& roi, int k, bool erode, cv::Mat& dst);

 private:
  cv::Mat pad_, rows_;
  std::vector<int> half_;  // half-width of each kernel row, -1 for an empty row
};

/// OpenCV's 3 x 3 chamfer distance (cv::distanceTransform with DIST_L2, DIST_MASK_3:
/// 0.955 per straight step, 1.3693 per diagonal one, in 1/65536 px) from every pixel to
/// the nearest non-zero pixel of `sources`, as integers in 1/65536 px (t / 65536.f is
/// OpenCV's float, exactly), capped at kChamferFar. Two passes, the row above (below)
/// taken for the whole row at once and only the left (right) neighbour in a running scan.
/// `dist` is a view into `scratch`, valid until `scratch` is used again.
constexpr std::int32_t kChamferOne = 65536;
constexpr std::int32_t kChamferFar = 0x3FFFFFFF;
void chamfer_distance(const cv::Mat& sources, cv::Mat& dist, std::vector<std::int32_t>& scratch);

/// The median filter of a 0/255 mask by a k x k window (k odd), borders replicated:
/// 255 where more than half the window is non-zero (cv::medianBlur's result on such a
/// mask, tested against it), from running column counts, so each pixel costs a few
/// operations whatever k. `src` and `dst` must not share pixels.
void majority_filter(const cv::Mat& src, cv::Mat& dst, int k, std::vector<unsigned char>& scratch);

}  // namespace vgrasp
