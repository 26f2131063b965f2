// The whole planning pipeline of §4-§5: image -> segmentation -> contour -> quality ->
// GA -> trajectories, or the same from a given outline. A Planner keeps the working
// memory of every stage, so repeated plans on same-sized images reuse it.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "core/config.h"
#include "grasp/ga.h"
#include "grasp/quality.h"
#include "grasp/trajectory.h"
#include "hand/hand_model.h"
#include "vision/contour.h"
#include "vision/pipeline.h"
#include "vision/segmentation.h"

namespace vgrasp {

struct PlanTiming {
  double vision_ms = 0;  ///< segmentation + contour
  double plan_ms = 0;    ///< quality set-up + GA (+ polish + epsilon): setup + ga + polish + epsilon
  double trajectory_ms = 0;
  double total_ms = 0;
  double decode_ms = 0;   ///< image decoding (a file) or conversion to grey (an array); filled by the caller
  double setup_ms = 0;    ///< hand layout and the quality's tables (ranges, fingertip fit)
  double ga_ms = 0;       ///< the GA's generations
  double polish_ms = 0;   ///< the polish from the elites (part of the GA's run, estimated by its share of evaluations)
  double epsilon_ms = 0;  ///< the final evaluation with epsilon
};

struct PlanResult {
  bool from_image = true;
  int image_width = 0, image_height = 0;  ///< 0 for an outline
  std::array<double, 4> frame{};          ///< x0, y0, width, height the hand was laid out in
  Vec2 seed = Vec2::Zero();
  long long area_px = 0;                        ///< region pixels (image) or polygon area (outline)
  double object_grey = 0, background_grey = 0;  ///< measured grey levels (image only)
  Contour contour;
  Hand hand;
  bool feasible = false;  ///< Q > 0 somewhere the GA searched
  /// Under quality.require_force_closure, a one-line warning when the search found no
  /// force-closure grasp (the best-Q grasp is returned with epsilon = 0); empty otherwise.
  std::string warning;
  GraspEvaluation grasp;
  GAResult ga;
  std::array<Trajectory, 4> trajectories;
  PlanTiming timing;
};

/// Frame in which the default hand is laid out for an outline without an image: the
/// outline's bounding box centred in a 4:3 frame in which the box spans 42% of the height
/// (or of 3/4 of the width, whichever is larger) — as an object lies in a camera image.
std::array<double, 4> frame_for_outline(const Polygon& outline);

class Planner {
 public:
  explicit Planner(const Config& cfg = {});
  /// Plans on an 8-bit grey image; `seed` is the clicked point inside the object (px).
  PlanResult plan_image(const cv::Mat& grey, const Vec2& seed);
  /// The same with a given hand (ranges, starts and tips in this image's pixels), as the
  /// executor maps it into the image through the measured Jacobians.
  PlanResult plan_image(const cv::Mat& grey, const Vec2& seed, const Hand& hand);
  /// Plans on an outline (px); the centre of mass is its area centroid.
  PlanResult plan_contour(const Polygon& outline);
  /// Vision alone: segmentation and contour of the object under `seed`.
  Contour analyse(const cv::Mat& grey, const Vec2& seed);
  const Config& config() const { return cfg_; }
  /// The GA's seed (ga.random_seed) for the next plans: a Planner kept for many plans,
  /// with its working memory, need not be rebuilt for another seed.
  void set_random_seed(unsigned long long seed);
  /// The last image's segmentation: centroid, bbox and area in image pixels; on an image
  /// larger than vision.working_size_px the mask is at the reduced working level.
  const Segmentation& last_segmentation() const { return last_seg_; }

 private:
  PlanResult plan_image(const cv::Mat& grey, const Vec2& seed, const Hand* hand);
  void finish(PlanResult& r, double t_start_ms, const Hand* hand = nullptr);
  Config cfg_;
  VisionPipeline vision_;
  GeneticAlgorithm ga_;
  Segmentation last_seg_;
};

}  // namespace vgrasp
