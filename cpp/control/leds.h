// Fingertip LED detection and tracking in the camera image, and the automatic seed point
// for segmentation. Frame: image pixels.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/geometry.h"

namespace vgrasp {

struct LedParams {
  int threshold = 235;  ///< grey level a LED pixel reaches
  int min_area_px = 4;
  int max_area_px = 2000;
};

/// Centroids (grey-weighted, sub-pixel) of the bright blobs of a CV_8UC1 image: pixels at
/// or above the threshold, 8-connected, with an area in [min_area_px, max_area_px], each
/// weighted by I - threshold + 1; ordered by y, then x. Throws InputError for an empty or
/// non-grey image or impossible parameters.
std::vector<Vec2> detect_leds(const cv::Mat& grey, const LedParams& p = {});

/// Follows the four LEDs from frame to frame: each finger takes the detected blob nearest
/// its predicted position within a gate; a finger with none in its gate is "lost" this frame.
class LedTracker {
 public:
  LedTracker() = default;
  /// Throws InputError unless gate_px is positive.
  LedTracker(const std::array<Vec2, 4>& initial, double gate_px = 25.0);
  /// predicted: where each LED should be now (last position plus the commanded motion
  /// through the Jacobian). Returns the observed position per finger, nullopt when lost.
  /// Pairs are assigned globally, nearest first, so no blob serves two fingers.
  std::array<std::optional<Vec2>, 4> update(const std::vector<Vec2>& blobs, const std::array<Vec2, 4>& predicted);
  const std::array<Vec2, 4>& last() const { return last_; }
  const std::array<int, 4>& lost_frames() const { return lost_; }  ///< consecutive frames lost

 private:
  std::array<Vec2, 4> last_{};
  std::array<int, 4> lost_{};
  double gate_ = 25.0;
};

/// A point inside the object for the seeded segmentation, found without a user: the
/// largest dark region (Otsu threshold on a smoothed image) that does not touch the
/// border, at its distance transform's maximum. nullopt when there is none (also when the
/// region is less than 20 grey levels darker than its surroundings: a blank frame). Bright
/// LEDs never join the dark class; the mid-grey fingertips may, but they are smaller than
/// any graspable object. Throws InputError for an empty or non-grey image.
/// Regions reaching within `exclude_radius_px` of a point of `exclude` (e.g. the fingertips'
/// LEDs) are skipped.
std::optional<Vec2> find_object_seed(const cv::Mat& grey, int min_area_px = 400, const std::vector<Vec2>& exclude = {},
                                     double exclude_radius_px = 0.0);

}  // namespace vgrasp
