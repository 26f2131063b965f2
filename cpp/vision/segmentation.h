// §4 segmentation: seeded flood-fill region growing, a median filter on the region's
// mask, and the centre of mass as the mean pixel coordinate. Frame: image pixels.
//
// For photographs (texture, print, highlights, soft shadows) three steps follow the
// paper's flood fill, each switchable in [vision]: the flood's reference grey is the
// median of a window at the seed (seed_window_px), so a seed on a dark line of print
// still grows the object; the region's holes are filled (fill_holes), so the centre of
// mass is that of the outline's area; and the region grows by up to edge_reach_px into
// the pixels still on the object's side of the level halfway between the object's and
// the background's median grey, so that the edge lies
// where the object ends rather than where its texture changes.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"

namespace vgrasp {

struct Segmentation {
  cv::Mat mask;   ///< CV_8U, full image size, 255 on the object, 0 elsewhere
  cv::Rect bbox;  ///< bounding box of the mask's non-zero pixels
  Vec2 centroid;  ///< mean (x, y) of the region's pixels
  long long area_px = 0;
  int seed_grey = 0;       ///< grey level at the seed
  int reference_grey = 0;  ///< the flood's reference: the median of vision.seed_window_px at the seed
};

/// Working memory of the segmenter, reused across calls so repeated calls allocate
/// nothing once the image size is stable.
class Segmenter {
 public:
  explicit Segmenter(const VisionConfig& cfg = {});
  /// Segments the object containing `seed` (pixel coordinates, rounded to the nearest
  /// pixel) in an 8-bit grey image. Throws InputError when the seed lies outside the
  /// image, the region reaches the image border (the seed is on the background),
  /// or the region is smaller than min_area_px.
  const Segmentation& segment(const cv::Mat& grey, const Vec2& seed);
  const VisionConfig& config() const { return cfg_; }

 private:
  VisionConfig cfg_;
  cv::Mat flood_mask_;  // (H + 2) x (W + 2), as cv::floodFill wants it
  cv::Mat filtered_;
  cv::Mat keep_mask_;                          // (roi + 2) for the second fill that keeps the seed's part
  cv::Mat work_, smooth_, grow_, dist_, tmp_;  // the region's neighbourhood (roi)
  std::vector<std::int32_t> chamfer_scratch_;
  std::vector<unsigned char> majority_scratch_;
  Segmentation result_;
  void fill_holes(cv::Mat& m);
  void reach_edge(const cv::Mat& grey_roi, cv::Mat& m, cv::Point seed);
  void keep_component(cv::Mat& m, cv::Point seed);
};

}  // namespace vgrasp
