// Reading camera images. Files are decoded by the core (OpenCV's codecs); arrays handed
// in from Python arrive as cv::Mat views (RGB order for colour, as numpy libraries give).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace vgrasp {

/// The largest image accepted (pixels): the planner's working memory grows with it.
constexpr double kMaxImagePixels = 4.0e7;
/// Throws InputError when width x height exceeds kMaxImagePixels; `what` names the image.
void check_image_size(int width, int height, const std::string& what);

/// Reads an image file as 8-bit grey. Throws InputError for a missing, empty,
/// truncated or non-image file, naming the file and the reason.
cv::Mat read_grey_image(const std::string& path);

/// Converts an 8-bit grey (H x W) or colour (H x W x 3 RGB, H x W x 4 RGBA) image to
/// 8-bit grey. Throws InputError for any other type or an empty image.
cv::Mat to_grey(const cv::Mat& image, bool rgb_order = true);

/// Writes an 8-bit image (grey or RGB) to a file whose extension selects the codec.
/// Writes to a temporary file first and renames it, so a failure leaves no partial file.
void write_image(const std::string& path, const cv::Mat& image, bool rgb_order = true);

}  // namespace vgrasp
