// The segmentation's median filter on a 0/255 mask. (Its erosions, dilations and chamfer
// thresholds work on run-length masks: vision/runs.h.)
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

namespace vgrasp {

/// The median filter of a 0/255 mask by a k x k window (k odd), borders replicated:
/// 255 where more than half the window is non-zero (cv::medianBlur's result on such a
/// mask, tested against it), from running column counts, so each pixel costs a few
/// operations whatever k. `src` and `dst` must not share pixels.
void majority_filter(const cv::Mat& src, cv::Mat& dst, int k, std::vector<unsigned char>& scratch);

}  // namespace vgrasp
