#include "grasp/planner.h"

#include <chrono>

#include "core/errors.h"

namespace vgrasp {

namespace {
double now_ms() {
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}
}  // namespace

std::array<double, 4> frame_for_outline(const Polygon& outline) {
  if (outline.empty()) throw InputError("frame_for_outline: the outline is empty");
  const Box b = bounding_box(outline);
  const double x0 = b.x0, x1 = b.x1, y0 = b.y0, y1 = b.y1;
  const double h = std::max({b.height(), 0.75 * b.width(), 1e-6}) / 0.42;
  const double w = h * 4.0 / 3.0;
  return {0.5 * (x0 + x1) - 0.5 * w, 0.5 * (y0 + y1) - 0.5 * h, w, h};
}

Planner::Planner(const Config& cfg) : cfg_(cfg), vision_(cfg.vision), ga_(cfg.ga) { cfg_.validate(); }

void Planner::set_random_seed(unsigned long long seed) {
  if (seed > kMaxRandomSeed) throw bad_random_seed(std::to_string(seed));
  cfg_.ga.random_seed = seed;
}

Contour Planner::analyse(const cv::Mat& grey, const Vec2& seed) {
  Contour c = vision_.analyse(grey, seed);
  last_seg_ = vision_.segmentation();
  return c;
}

PlanResult Planner::plan_image(const cv::Mat& grey, const Vec2& seed) { return plan_image(grey, seed, nullptr); }

PlanResult Planner::plan_image(const cv::Mat& grey, const Vec2& seed, const Hand& hand) {
  return plan_image(grey, seed, &hand);
}

PlanResult Planner::plan_image(const cv::Mat& grey, const Vec2& seed, const Hand* hand) {
  const double t0 = now_ms();
  PlanResult r;
  r.from_image = true;
  r.image_width = grey.cols;
  r.image_height = grey.rows;
  r.seed = seed;
  r.contour = analyse(grey, seed);
  r.area_px = last_seg_.area_px;
  r.object_grey = vision_.object_grey();
  r.background_grey = vision_.background_grey();
  r.frame = {0.0, 0.0, static_cast<double>(grey.cols), static_cast<double>(grey.rows)};
  r.timing.vision_ms = now_ms() - t0;
  finish(r, t0, hand);
  return r;
}

PlanResult Planner::plan_contour(const Polygon& outline) {
  const double t0 = now_ms();
  for (std::size_t i = 0; i < outline.size(); ++i)
    if (!std::isfinite(outline[i].x()) || !std::isfinite(outline[i].y()))
      throw InputError("contour: point " + std::to_string(i) + " is not finite (NaN or infinite)");
  if (outline.size() < 3)
    throw InputError("contour: expected at least 3 points, got " + std::to_string(outline.size()));
  // Consecutive repeats are harmless (dropped when resampling); crossing edges are not:
  // such an outline has no inside, so no centre of mass and no outward normals.
  Polygon distinct;
  for (const Vec2& p : outline)
    if (distinct.empty() || p != distinct.back()) distinct.push_back(p);
  while (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
  if (distinct.size() < 3 || std::abs(signed_area(distinct)) < 1e-9)
    throw InputError("contour: the outline encloses no area");
  const auto [ei, ej] = find_self_intersection(distinct);
  if (ei >= 0)
    throw InputError("contour: the outline crosses itself (edges " + std::to_string(ei) + " and " + std::to_string(ej) +
                     " of the distinct points meet); give a simple closed outline");
  PlanResult r;
  r.from_image = false;
  const Vec2 c = area_centroid(outline);
  r.contour = Contour::from_outline(outline, c, cfg_.vision.sample_spacing_px, cfg_.vision.normal_width_px);
  r.area_px = static_cast<long long>(std::llround(std::abs(signed_area(outline))));
  r.frame = frame_for_outline(outline);
  r.timing.vision_ms = now_ms() - t0;
  finish(r, t0);
  return r;
}

void Planner::finish(PlanResult& r, double t0, const Hand* hand) {
  const double t1 = now_ms();
  r.hand = hand ? *hand : Hand::for_frame(r.frame[0], r.frame[1], r.frame[2], r.frame[3], cfg_.hand);
  const GraspQuality quality(r.contour, r.hand, cfg_.quality);
  const double t_setup = now_ms();
  r.ga = ga_.run(quality, cfg_.ga.random_seed);
  const double t_ga = now_ms();
  r.grasp = quality.evaluate(r.ga.best_s);
  r.feasible = r.grasp.Q > 0.0;
  r.warning.clear();
  if (r.feasible && cfg_.quality.require_force_closure && !(r.grasp.epsilon > 0.0))
    r.warning = "no force-closure grasp found at friction " + std::to_string(cfg_.quality.friction).substr(0, 4) +
                "; returning the best-Q grasp (epsilon 0)";
  const double t2 = now_ms();
  r.timing.setup_ms = t_setup - t1;
  // The polish runs inside the GA's call; split the GA's time by the share of evaluations.
  const double run_ms = t_ga - t_setup;
  const double share =
      r.ga.evaluations > 0 ? static_cast<double>(r.ga.polish_evaluations) / static_cast<double>(r.ga.evaluations) : 0.0;
  r.timing.polish_ms = run_ms * share;
  r.timing.ga_ms = run_ms - r.timing.polish_ms;
  r.timing.epsilon_ms = t2 - t_ga;
  r.timing.plan_ms = t2 - t1;
  if (r.feasible)
    r.trajectories = plan_trajectories(r.contour, r.hand, r.grasp, cfg_.trajectory,
                                       cfg_.quality.fingertip_fit ? cfg_.quality.fingertip_fit_tolerance_px : 0.5);
  const double t3 = now_ms();
  r.timing.trajectory_ms = t3 - t2;
  r.timing.total_ms = t3 - t0;
}

}  // namespace vgrasp
