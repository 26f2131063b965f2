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
#include "vision/runs.h"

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
  /// or the region is smaller than min_area_px. The result's mask is rewritten in place
  /// on the next call (only where this call set it: it is not to be written to).
  const Segmentation& segment(const cv::Mat& grey, const Vec2& seed);
  const VisionConfig& config() const { return cfg_; }

 private:
  cv::Point flood_start(const cv::Mat& grey, int sx, int sy, bool fixed, int& ref) const;
  VisionConfig cfg_;
  RunMask flood_;  // the fixed-range fill's region (the image's frame)
  FloodScratch flood_scratch_;
  cv::Mat flood_mask_;        // the floating-range fill's: (H + 2) x (W + 2), as cv::floodFill wants it
  cv::Rect flood_dirty_;      // where the last such fill may have set flood_mask_
  cv::Mat smooth_;            // the region's neighbourhood (roi), smoothed
  cv::Mat paint_, filtered_;  // the majority filter's input and output, the region's box
  std::vector<unsigned char> paint_buf_, filtered_buf_;
  std::vector<unsigned char> majority_scratch_;
  // The region in the roi's frame, as runs (vision/runs.h), and the growth's masks.
  RunMask region_, filtered_runs_, near_, ring_, reach_;
  RunScratch run_scratch_;
  RowShape ring_inner_, ring_outer_, reach_shape_;  // chamfer distance 3, 6 and edge_reach_px
  cv::Rect mask_dirty_;                             // result_.mask's pixels set by the last call
  const unsigned char* mask_data_ = nullptr;        // result_.mask's buffer and size then
  cv::Size mask_size_;
  Segmentation result_;
  void majority(RunMask& m, RunMask& out);
  void reach_edge(const cv::Mat& grey_roi, cv::Point seed);
};

}  // namespace vgrasp
