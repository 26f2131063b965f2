// The vision stage as the planner runs it: segmentation, contour, centre of mass, with
// a cost that follows the outline rather than the pixel count on large images.
//
// An image whose larger side is at least twice vision.working_size_px is segmented on a
// level reduced by the largest integer factor f that keeps its larger side at least
// working_size_px (each pixel the mean of an f x f block, so the level is the same scene
// as a smaller camera's image, with less noise). The [vision] lengths (median, reach,
// band, seed window, sample spacing, normal width) and min_area_px are then in that
// level's pixels. The level's contour, its f-fold spacing and normals carried to the full
// image, is refined at full resolution: each sample moves along its normal to where the
// full image's grey crosses the level halfway between the object's and the background's
// (a short profile per sample, nothing else of the full image is read). The centre of
// mass and the area are the level's, in image pixels. At or below working_size_px
// (or with working_size_px = 0) the image is segmented as it is.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"
#include "vision/contour.h"
#include "vision/segmentation.h"

namespace vgrasp {

/// Block means of f x f pixels (the last row and column of blocks average the pixels
/// they have), rounded to the nearest grey level (halves up). f >= 1; `scratch` is working
/// memory kept between calls. Throws InputError for an empty or non-8-bit-grey image.
void block_mean(const cv::Mat& grey, int f, cv::Mat& out, std::vector<std::uint16_t>& scratch);

/// The reduction factor for a width x height image: the largest integer f whose level
/// keeps its larger side at least working_size_px; 1 below twice that size (or with 0).
int reduction_factor(int width, int height, int working_size_px);

class VisionPipeline {
 public:
  explicit VisionPipeline(const VisionConfig& cfg = {});
  /// Segmentation and contour of the object under `seed` (image pixels). Throws
  /// InputError as Segmenter::segment and ContourExtractor::extract do.
  Contour analyse(const cv::Mat& grey, const Vec2& seed);
  /// The last segmentation: centroid, bbox and area in image pixels; the mask is at the
  /// working level (factor() x factor() image pixels per mask pixel).
  const Segmentation& segmentation() const { return seg_; }
  int factor() const { return factor_; }
  /// On a reduced image, the refined outline before resampling (one point per sample of
  /// the level's contour, image pixels); empty after an image segmented as it is.
  const Polygon& refined_outline() const { return refined_; }
  double object_grey() const { return extractor_.object_grey(); }
  double background_grey() const { return extractor_.background_grey(); }

 private:
  VisionConfig cfg_;
  Segmenter segmenter_;
  ContourExtractor extractor_;
  cv::Mat reduced_;
  std::vector<std::uint16_t> scratch_;
  std::vector<float> profile_;
  Polygon refined_;
  Segmentation seg_;
  int factor_ = 1;
};

}  // namespace vgrasp
