// §4 contour: an ordered, closed, sub-pixel boundary, parameterised by normalised arc
// length s in [0, 1), with outward unit normals. Frame: image pixels.
//
// Conventions: s = 0 at the contour point with the smallest y (then the
// smallest x); s grows counter-clockwise as the image is displayed (the object on the
// walker's left); alpha(s) interpolates linearly between the samples; normals come from
// the chord tangent over `normal_width_px` rotated outward by 90 degrees.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"
#include "vision/runs.h"
#include "vision/segmentation.h"

namespace vgrasp {

class Contour {
 public:
  Contour() = default;
  /// Builds a contour from a closed outline (any start, either direction): reorders it
  /// to the conventions, resamples it uniformly every `spacing_px` of arc length and
  /// computes normals. `centroid` is the object's centre of mass. Throws InputError for
  /// fewer than 3 distinct points, non-finite values or a zero-area outline.
  static Contour from_outline(const Polygon& outline, const Vec2& centroid, double spacing_px, double normal_width_px);

  std::size_t size() const { return points_.size(); }
  const std::vector<Vec2>& points() const { return points_; }
  const std::vector<Vec2>& normals() const { return normals_; }  ///< outward, unit
  const Vec2& centroid() const { return centroid_; }
  double length() const { return length_; }  ///< px

  /// alpha(s): position at normalised arc length s (wrapped into [0, 1)).
  Vec2 point_at(double s) const;
  /// Outward unit normal at s, interpolated between samples.
  Vec2 normal_at(double s) const;
  /// Sample index k and fraction t of s (wrapped into [0, 1)): alpha(s) lies between samples k and k + 1.
  void locate(double s, std::size_t& k, std::size_t& k1, double& t) const {
    if (!(s >= 0.0 && s < 1.0)) s = wrap01(s);
    const double x = s * static_cast<double>(points_.size());
    k = static_cast<std::size_t>(x);
    t = x - static_cast<double>(k);
    if (k >= points_.size()) k = 0;
    k1 = k + 1 == points_.size() ? 0 : k + 1;
  }
  /// Largest and smallest distance from the centroid to the samples (g3's L and l).
  double max_radius() const { return max_r_; }
  double min_radius() const { return min_r_; }

 private:
  std::vector<Vec2> points_;
  std::vector<Vec2> normals_;
  Vec2 centroid_ = Vec2::Zero();
  double length_ = 0.0;
  double max_r_ = 0.0, min_r_ = 0.0;
};

/// Extracts the object's sub-pixel outer boundary from the grey levels along the edge
/// of a segmentation mask: the isoline halfway between the object's and the
/// background's grey levels (marching squares on the smoothed image, restricted to a
/// band around the mask's edge). Working memory is kept between calls.
class ContourExtractor {
 public:
  explicit ContourExtractor(const VisionConfig& cfg = {});
  /// Throws InputError if no closed boundary can be found or the object has no contrast.
  Contour extract(const cv::Mat& grey, const Segmentation& seg);
  /// The raw isoline of the last extraction (before resampling), for inspection.
  const Polygon& raw_outline() const { return raw_; }
  /// Grey levels of the object and of the background measured in the last extraction.
  double object_grey() const { return fg_; }
  double background_grey() const { return bg_; }

 private:
  // The isoline's level and the field's sign and clamp (positive inside, within +-clamp).
  struct IsoLevel {
    float level = 0, sgn = 1, clamp = 0;
  };
  // extract's steps
  IsoLevel prepare_fields(const cv::Mat& grey, const Segmentation& seg, const cv::Rect& roi, int band, double sigma);
  void link_isoline(const cv::Rect& roi, const IsoLevel& iso);
  void trace_outer_boundary(const cv::Rect& roi);

  VisionConfig cfg_;
  cv::Mat field_, smooth_;
  // The mask around the ROI and, in the ROI's frame, its erosions and dilations by the
  // band's ellipses (vision/runs.h): inner (eroded), outer (dilated), the rings beyond.
  RunMask mask_, inner_, outer_, core_, far_, band_;
  RunScratch run_scratch_;
  int shapes_band_ = -1;
  RowShape band_shape_, ring_shape_;  // the ellipses of 2 band + 1 and 2 band + 7 px
  std::vector<float> f0_, f1_;        // the field along two rows of cells
  std::vector<Run> cells_;            // a row's cells with a band pixel at a corner
  std::vector<int> next_;             // the isoline's next edge from each cell edge; -1 between calls
  std::vector<int> set_;              // the edges given a successor in this call
  std::vector<float> edge_t_;         // where the isoline crosses each cell edge, as a fraction along it
  Polygon raw_, loop_;
  double fg_ = 0, bg_ = 0;
};

}  // namespace vgrasp
