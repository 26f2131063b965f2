#include "control/executor.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "control/hand_mask.h"
#include "core/errors.h"

namespace vgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;
/// Frames an LED may stay unseen, or the camera deliver nothing, before a phase gives up.
constexpr int kLostFramesMax = 25;
/// The fingers painted out of the planning frame are this much wider than the fingertip.
constexpr double kFingerMaskMargin_mm = 1.5;
/// ... and wider by this per millimetre a link point lies above the tip (perspective).
constexpr double kFingerMaskPerHeight = 0.12;

/// Thrown inside a phase; run_vision/run_tactile turn it into the report's failure.
struct ExecutionFailure {
  std::string why;
};

std::string fmt(double v, int precision = 2) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

Vec2 clamp_norm(const Vec2& v, double max_norm) {
  const double n = v.norm();
  return n > max_norm && n > 0 ? Vec2(v * (max_norm / n)) : v;
}

/// Whether two open polylines cross (a proper intersection of two of their segments).
bool polylines_cross(const std::vector<Vec2>& p, const std::vector<Vec2>& q) {
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 &a = p[i], &b = p[i + 1];
    for (std::size_t j = 0; j + 1 < q.size(); ++j) {
      const Vec2 &c = q[j], &d = q[j + 1];
      if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
          std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
        continue;
      const double d1 = cross(a, b, c), d2 = cross(a, b, d), d3 = cross(c, d, a), d4 = cross(c, d, b);
      if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
    }
  }
  return false;
}

/// The distance from `p` to the nearest point of `set` (1e300 for an empty set).
double nearest_distance(const Vec2& p, const std::vector<Vec2>& set) {
  double best = 1e300;
  for (const Vec2& q : set) best = std::min(best, (p - q).norm());
  return best;
}

/// The blob of `blobs` nearest to `near` and closer than `gate`, if any.
std::optional<Vec2> nearest_within(const std::vector<Vec2>& blobs, const Vec2& near, double gate) {
  double best = gate;
  std::optional<Vec2> hit;
  for (const Vec2& b : blobs)
    if ((b - near).norm() < best) best = (b - near).norm(), hit = b;
  return hit;
}

}  // namespace

const char* strategy_name(Strategy s) { return s == Strategy::Vision ? "vision" : "tactile"; }

GraspExecutor::GraspExecutor(const Config& cfg, const HandKinematics& kin, HandIO& io) : cfg_(cfg), kin_(kin), io_(io) {
  cfg_.validate();
  for (int f = 0; f < 4; ++f) {
    tip_cmd_[static_cast<std::size_t>(f)] = kin_.finger(f).geometry().start_mm;
    q_cmd_[static_cast<std::size_t>(f)] = io_.joint_positions(f);
  }
}

// ---------------------------------------------------------------- low level

void GraspExecutor::cycle() {
  io_.cycle();
  if (hook_) hook_();
}

std::array<double, 4> GraspExecutor::touch() const {
  std::array<double, 4> t = io_.touch();
  for (std::size_t f = 0; f < 4; ++f) t[f] -= tare_[f];
  return t;
}

// Zeroes the tactile readings (their offset drifts): the mean of 20 ms of readings, taken
// while no fingertip touches anything.
void GraspExecutor::tare_tactile() {
  const int n = std::max(1, static_cast<int>(std::lround(0.02 / io_.period_s())));
  std::array<double, 4> sum{};
  for (int i = 0; i < n; ++i) {
    cycle();
    const std::array<double, 4> t = io_.touch();
    for (std::size_t f = 0; f < 4; ++f) sum[f] += t[f];
  }
  for (std::size_t f = 0; f < 4; ++f) tare_[f] = sum[f] / n;
}

void GraspExecutor::wait(double seconds) {
  const int n = std::max(0, static_cast<int>(std::lround(seconds / io_.period_s())));
  for (int i = 0; i < n; ++i) cycle();
}

void GraspExecutor::command_tip(int f, const Vec2& p) {
  const auto fi = static_cast<std::size_t>(f);
  const FingerKinematics& k = kin_.finger(f);
  JointVec q = q_cmd_[fi];
  Vec2 target = p;
  const double z = tip_z_[fi];  // the table reference's height correction
  if (!k.inverse(target, z, q)) {
    // Out of the finger's range: go as far as the joints allow and count it. At the
    // range's very edge a height correction may be out of reach: the tip plane then.
    target = k.clamp_to_range(p);
    ++clamp_count_[fi];
    if (!k.inverse(target, z, q) && !k.inverse(target, q)) return;  // keep the previous set-point
  }
  tip_cmd_[fi] = target;
  q_cmd_[fi] = q;
  io_.set_joint_targets(f, q);
}

void GraspExecutor::move_tips(const std::array<Vec2, 4>& goal, double speed_mm_s, const std::array<bool, 4>& active) {
  const double step = speed_mm_s * io_.period_s();
  double longest = 0;
  for (std::size_t f = 0; f < 4; ++f)
    if (active[f]) longest = std::max(longest, (goal[f] - tip_cmd_[f]).norm());
  const int n = static_cast<int>(std::ceil(longest / step));
  for (int i = 0; i < n; ++i) {
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      if (!active[fi]) continue;
      const Vec2 d = goal[fi] - tip_cmd_[fi];
      if (d.norm() > 1e-9) command_tip(f, tip_cmd_[fi] + clamp_norm(d, step));
    }
    cycle();
  }
}

std::optional<std::vector<Vec2>> GraspExecutor::observe_blobs() {
  ++frames_;
  std::optional<cv::Mat> frame = io_.capture();
  if (!frame) {
    ++dropped_;
    return std::nullopt;
  }
  return detect_leds(*frame);
}

void GraspExecutor::keep_frame(cv::Mat& slot) {
  if (!keep_frames_) return;
  if (auto fr = io_.capture()) slot = *fr;  // a fresh frame of its own: no copy needed
}

void GraspExecutor::begin(ExecutionReport& rep, const char* name) {
  PhaseReport p;
  p.name = name;
  p.start_s = io_.time_s();
  rep.phases.push_back(p);
  phase_ = name;
  if (phase_hook_) phase_hook_(rep.phases.back(), true);
}

void GraspExecutor::end(ExecutionReport& rep, const std::string& message) {
  PhaseReport& p = rep.phases.back();
  p.ok = true;
  p.end_s = io_.time_s();
  p.message = message;
  if (phase_hook_) phase_hook_(p, false);
}

void GraspExecutor::fail(const std::string& why) { throw ExecutionFailure{why}; }

void GraspExecutor::start_report(ExecutionReport& rep, Strategy s) {
  rep = ExecutionReport{};
  rep.strategy = s;
  frames_ = dropped_ = 0;
  clamp_count_ = {};
  tip_z_ = {};
  tare_ = {};
  for (int f = 0; f < 4; ++f) command_tip(f, kin_.finger(f).geometry().start_mm);
}

// ---------------------------------------------------------------- vision phases

void GraspExecutor::identify_and_calibrate(ExecutionReport& rep) {
  const double d = cfg_.execution.calibration_move_mm;
  const double gate = 10.0 + 12.0 * d;  // no camera images a millimetre as more than 12 px here
  wait(0.2);                            // let the hand settle at its start posture
  std::vector<Vec2> rest = find_leds_at_start(rep);
  std::array<Vec2, 4> p0{};
  for (int f = 0; f < 4; ++f) calibrate_finger(rep, f, gate, rest, p0);
  tracker_ = LedTracker(p0, 25.0);
}

// The blob nearest to `near` within `gate`, waiting out drops and hidden LEDs.
Vec2 GraspExecutor::wait_for_led_near(ExecutionReport& rep, int f, const Vec2& near, double gate) {
  bool any_frame = false;
  for (int tries = 0; tries < kLostFramesMax; ++tries) {
    wait(cfg_.execution.frame_period_s);
    auto blobs = observe_blobs();
    if (!blobs) continue;
    any_frame = true;
    if (const std::optional<Vec2> hit = nearest_within(*blobs, near, gate)) return *hit;
    ++rep.fingers[static_cast<std::size_t>(f)].led_lost_frames;
  }
  if (!any_frame) fail("the camera delivered no frame for " + std::to_string(kLostFramesMax) + " frames");
  fail("LED lost: the " + std::string(kFingerNames[static_cast<std::size_t>(f)]) + "'s LED was not seen for " +
       std::to_string(kLostFramesMax) + " frames during calibration");
}

// The four LEDs at the start. Fingertips out of view at the start (a camera that does not
// see the whole hand): the fingertips move toward the hand's centre in steps until all
// four LEDs are seen (docs/camera.md); a touch on the way, or no luck after the last step,
// fails the trial.
std::vector<Vec2> GraspExecutor::find_leds_at_start(ExecutionReport& rep) {
  const ExecutionConfig& e = cfg_.execution;
  std::vector<Vec2> rest;
  constexpr int kInwardSteps = 4;
  constexpr double kInwardStep_mm = 3.0;
  std::size_t seen = 0;
  for (int step = 0; rest.empty(); ++step) {
    const int tries = step == 0 ? kLostFramesMax : 5;
    bool any_frame = false;
    for (int t = 0; t < tries && rest.empty(); ++t) {
      wait(e.frame_period_s);
      auto blobs = observe_blobs();
      any_frame = any_frame || blobs.has_value();
      if (blobs) seen = blobs->size();
      if (blobs && blobs->size() == 4) rest = *blobs;
    }
    if (!rest.empty()) break;
    if (!any_frame) fail("the camera delivered no frame for " + std::to_string(tries) + " frames");
    if (seen > 4 || step == kInwardSteps)
      fail("LED lost: " + std::to_string(seen) + " bright blobs where the four fingertip LEDs were expected at the " +
           "start" +
           (step > 0 ? ", after moving the fingertips " + fmt(step * kInwardStep_mm, 0) + " mm toward the hand's centre"
                     : std::string()) +
           " (the camera does not see the whole hand: check its mount and field of view)");
    std::array<Vec2, 4> goal = tip_cmd_;
    for (std::size_t f = 0; f < 4; ++f)
      goal[f] =
          tip_cmd_[f] - kInwardStep_mm * (tip_cmd_[f].norm() > 1e-9 ? Vec2(tip_cmd_[f].normalized()) : Vec2::Zero());
    move_tips(goal, 20.0, {true, true, true, true});
    wait(0.1);
    const auto touch = this->touch();
    for (std::size_t f = 0; f < 4; ++f)
      if (touch[f] > 4 * e.contact_threshold_n)
        fail("collision: the " + std::string(kFingerNames[f]) +
             " touched something while the fingertips moved toward the hand's centre to bring their LEDs into view");
    ++rep.led_search_steps;
  }
  return rest;
}

// Waits until the LEDs stand still after a move (a compliant, lagging finger is still
// creeping toward its set-point when the command stops): at least `kSettleMin_s`, then
// until every blob lies within `kStill_px` of one of the blobs seen `kStillSpan` frames
// earlier, two frames in a row, or `kSettleMax_s` at most (a slow creep moves little per
// frame, so the comparison spans several). Returns the last blob set seen (empty if none).
std::vector<Vec2> GraspExecutor::settle_leds() {
  constexpr double kSettleMin_s = 0.12, kSettleMax_s = 1.0, kStill_px = 0.25;
  constexpr std::size_t kStillSpan = 4;
  const double frame_s = cfg_.execution.frame_period_s;
  wait(kSettleMin_s);
  std::vector<std::vector<Vec2>> seen;
  int still = 0;
  const int max_frames = std::max(1, static_cast<int>(std::lround((kSettleMax_s - kSettleMin_s) / frame_s)));
  for (int k = 0; k < max_frames && still < 2; ++k) {
    wait(frame_s);
    auto b = observe_blobs();
    if (!b) continue;
    const std::vector<Vec2>* then = seen.size() >= kStillSpan ? &seen[seen.size() - kStillSpan] : nullptr;
    bool same = then != nullptr && b->size() == then->size();
    for (std::size_t i = 0; same && i < b->size(); ++i) same = nearest_distance((*b)[i], *then) < kStill_px;
    still = same ? still + 1 : 0;
    seen.push_back(*b);
  }
  return seen.empty() ? std::vector<Vec2>{} : seen.back();
}

// Moves finger `f` alone to `p` and waits for the LEDs to settle; fails if the finger cannot get there.
std::vector<Vec2> GraspExecutor::move_finger_and_settle(int f, const Vec2& p) {
  constexpr double kSpeed_mm_s = 40.0;
  const auto fi = static_cast<std::size_t>(f);
  std::array<Vec2, 4> goal = tip_cmd_;
  std::array<bool, 4> only{};
  only[fi] = true;
  const int clamps = clamp_count_[fi];
  goal[fi] = p;
  move_tips(goal, kSpeed_mm_s, only);
  // A calibration move the finger cannot make would give a wrong Jacobian.
  if (clamp_count_[fi] > clamps)
    fail("finger out of range: the " + std::string(kFingerNames[fi]) + " cannot move " +
         fmt(cfg_.execution.calibration_move_mm, 1) + " mm from its start (execution.calibration_move_mm)");
  return settle_leds();
}

// The finger's LED after a move to `p`: the settled blob nearest to `near`, else waited for.
Vec2 GraspExecutor::led_after_move(ExecutionReport& rep, int f, const Vec2& p, const Vec2& near, double gate) {
  const std::vector<Vec2> b = move_finger_and_settle(f, p);
  const std::optional<Vec2> hit = nearest_within(b, near, gate);
  return hit ? *hit : wait_for_led_near(rep, f, near, gate);
}

// Identification: the one LED that moved when finger `f` moved by `move` from `home`.
// Returns {index in `rest` of its LED before the move, its LED after the move}.
std::pair<std::size_t, Vec2> GraspExecutor::identify_finger_led(int f, const Vec2& home, const Vec2& move,
                                                                const std::vector<Vec2>& rest) {
  const auto fi = static_cast<std::size_t>(f);
  std::vector<Vec2> moved = move_finger_and_settle(f, home + move);
  for (int tries = 0; tries < kLostFramesMax && moved.size() != 4; ++tries) {
    auto b = observe_blobs();
    if (b) moved = *b;
    if (moved.size() != 4) wait(cfg_.execution.frame_period_s);
  }
  if (moved.size() != 4)
    fail("LED lost: four fingertip LEDs not seen while identifying the " + std::string(kFingerNames[fi]));
  std::size_t k_rest = 0, k_moved = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    if (nearest_distance(rest[k], moved) > nearest_distance(rest[k_rest], moved)) k_rest = k;
    if (nearest_distance(moved[k], rest) > nearest_distance(moved[k_moved], rest)) k_moved = k;
  }
  if (nearest_distance(rest[k_rest], moved) < 1.0)
    fail("no LED moved when the " + std::string(kFingerNames[fi]) + " moved " +
         fmt(cfg_.execution.calibration_move_mm, 1) + " mm");
  return {k_rest, moved[k_moved]};
}

// Finger `f`'s image Jacobian: identifies its LED, measures the columns from moves along
// the hand frame's axes, checks it and brings the finger back; `rest` and `p0` follow its LED.
void GraspExecutor::calibrate_finger(ExecutionReport& rep, int f, double gate, std::vector<Vec2>& rest,
                                     std::array<Vec2, 4>& p0) {
  const ExecutionConfig& e = cfg_.execution;
  const double d = e.calibration_move_mm;
  const auto fi = static_cast<std::size_t>(f);
  const Vec2 home = tip_cmd_[fi];
  auto led_at = [&](const Vec2& p, const Vec2& near) { return led_after_move(rep, f, p, near, gate); };
  // With both signs the finger first moves -x: every point measured after it is then
  // reached moving +x (or +y), so a drive's play (backlash), which shortens the travel
  // after each reversal, cancels out of the differences instead of shrinking the Jacobian.
  const Vec2 ident_move = e.calibration_both_signs ? Vec2(-d, 0) : Vec2(d, 0);
  const auto [k_rest, px_ident] = identify_finger_led(f, home, ident_move, rest);
  p0[fi] = rest[k_rest];
  rest[k_rest] = px_ident;  // this LED now sits there
  Eigen::Matrix2d J;
  if (e.calibration_both_signs) {
    // x: from -d to 0 to +d; y: from -d to 0 to +d; the columns are the differences over
    // the last step of each (both ends reached moving the same way).
    const Vec2 step_px = p0[fi] - px_ident;  // about J d e_x
    const Vec2 x0 = led_at(home, p0[fi]);
    const Vec2 x1 = led_at(home + Vec2(d, 0), x0 + step_px);
    const Vec2 ym = led_at(home - Vec2(0, d), p0[fi]);
    const Vec2 y0 = led_at(home, p0[fi]);
    const Vec2 y1 = led_at(home + Vec2(0, d), y0 + (y0 - ym));
    J.col(0) = (x1 - x0) / d;
    J.col(1) = (y1 - y0) / d;
  } else {
    const Vec2 py_plus = led_at(home + Vec2(0, d), p0[fi]);
    J.col(0) = (px_ident - p0[fi]) / d;
    J.col(1) = (py_plus - p0[fi]) / d;
  }
  const Vec2 back = led_at(home, p0[fi]);
  rest[k_rest] = back;
  // The Jacobian must be invertible and not absurdly anisotropic.
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(J);
  const double smin = svd.singularValues()(1), smax = svd.singularValues()(0);
  if (!(smin > 0.05) || smax / smin > 20)
    fail("the " + std::string(kFingerNames[fi]) + "'s image Jacobian is near singular (singular values " +
         fmt(smax, 3) + ", " + fmt(smin, 3) + " px/mm)");
  J_[fi] = J;
  rep.fingers[fi].jacobian = J;
  p0[fi] = back;
}

void GraspExecutor::plan_grasp(ExecutionReport& rep, std::optional<Vec2> seed_px) {
  const cv::Mat frame = frame_for_planning(capture_planning_frame(rep), rep, seed_px);
  set_approach_and_grip(rep, plan_with_retries(frame, rep));
}

cv::Mat GraspExecutor::capture_planning_frame(ExecutionReport& rep) {
  const ExecutionConfig& e = cfg_.execution;
  std::optional<cv::Mat> frame;
  for (int tries = 0; tries < kLostFramesMax && !frame; ++tries) {
    wait(e.frame_period_s);
    ++frames_;
    frame = io_.capture();
    if (!frame) ++dropped_;
  }
  if (!frame) fail("no camera frame for planning");
  if (keep_frames_) rep.frame_initial = *frame;  // shared: planning only reads it
  return *frame;
}

// The planning frame: the fingers painted out, the segmentation seed found (or given).
cv::Mat GraspExecutor::frame_for_planning(const cv::Mat& frame_in, ExecutionReport& rep, std::optional<Vec2> seed_px) {
  const ExecutionConfig& e = cfg_.execution;
  const cv::Mat* frame = &frame_in;
  // The fingers, where the controller expects them (its model, joint readings and the
  // image Jacobians, anchored at the tracked LEDs), are painted out of the frames used to
  // find and to segment the object, so a finger whose silhouette
  // touches the object's does not grow into its region. The seed is looked for with the
  // fingers wholly painted out; the planner's frame keeps, under the fingers, what is as
  // dark as the object at the seed (a finger reaching over the object is hidden by it).
  // A link h above the tip plane images off the tip plane's affine map by up to about
  // h x (its distance from the optical axis) / (the camera's distance): the mask widens with h.
  std::array<std::array<Vec2, 4>, 4> chains{};
  std::array<std::array<double, 4>, 4> finger_r{};
  for (int f = 0; f < 4; ++f) {
    const auto fi = static_cast<std::size_t>(f);
    std::array<double, 4> h{};
    chains[fi] = finger_chain_px(finger_chain_mm(kin_.finger(f).geometry(), io_.joint_positions(f), &h),
                                 tracker_.last()[fi], J_[fi]);
    for (std::size_t k = 0; k < 4; ++k)
      finger_r[fi][k] = (kin_.geometry().tip_radius_mm + kFingerMaskMargin_mm + kFingerMaskPerHeight * std::abs(h[k])) *
                        std::sqrt(std::abs(J_[fi].determinant()));
  }
  // Painted at the frame's median grey: the table, which fills most of the view (a
  // white paint would shift the seed finder's Otsu threshold).
  int table_grey = 255;
  {
    std::array<int, 256> hist{};
    for (int y = 0; y < frame->rows; ++y) {
      const uchar* g = frame->ptr<uchar>(y);
      for (int x = 0; x < frame->cols; ++x) ++hist[g[x]];
    }
    const long long half = static_cast<long long>(frame->total()) / 2;
    long long below = 0;
    for (table_grey = 0; table_grey < 255 && below + hist[static_cast<std::size_t>(table_grey)] <= half; ++table_grey)
      below += hist[static_cast<std::size_t>(table_grey)];
  }
  cv::Mat no_fingers = frame->clone();
  erase_fingers(no_fingers, chains, finger_r, table_grey);

  cv::Mat planned;
  // Where to seed the segmentation: the experiment's click, or found in the image.
  if (e.seed == "given" && seed_px) {
    rep.seed_px = seed_px;
    rep.seed_source = "given";
  } else {
    // Fingertips look dark too: regions at a tracked LED are not the object.
    double tip_px = 0;
    for (std::size_t f = 0; f < 4; ++f)
      tip_px = std::max(tip_px, kin_.geometry().tip_radius_mm * std::sqrt(std::abs(J_[f].determinant())));
    const std::vector<Vec2> leds(tracker_.last().begin(), tracker_.last().end());
    // First in the frame as it is (the seed is the point deepest inside the largest dark
    // region, which a thin finger joined to it does not move); when the fingers join the
    // object to a fingertip's surroundings, in the frame with the fingers painted out, and
    // at last there without excluding the fingertips (slivers the mask missed).
    rep.seed_px = find_object_seed(*frame, cfg_.vision.min_area_px, leds, tip_px + 4.0);
    if (!rep.seed_px) rep.seed_px = find_object_seed(no_fingers, cfg_.vision.min_area_px, leds, tip_px + 4.0);
    if (!rep.seed_px) rep.seed_px = find_object_seed(no_fingers, cfg_.vision.min_area_px);
    rep.seed_source = "auto";
    if (!rep.seed_px) fail("no object found in the image");
  }
  {
    const Vec2 s = *rep.seed_px;
    const int sx = std::clamp(static_cast<int>(std::lround(s.x())), 2, no_fingers.cols - 3);
    const int sy = std::clamp(static_cast<int>(std::lround(s.y())), 2, no_fingers.rows - 3);
    std::array<uchar, 25> patch{};
    for (int k = 0; k < 25; ++k)
      patch[static_cast<std::size_t>(k)] = no_fingers.at<uchar>(sy - 2 + k / 5, sx - 2 + k % 5);
    std::nth_element(patch.begin(), patch.begin() + 12, patch.end());
    planned = frame->clone();
    erase_fingers(planned, chains, finger_r, table_grey, patch[12] + cfg_.vision.flood_tolerance / 2);
  }
  return planned;
}

std::pair<double, double> GraspExecutor::mean_image_scale() const {
  double scale = 0, det = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    const double d = std::abs(J_[f].determinant());
    scale += std::sqrt(d) / 4;
    det += d / 4;
  }
  return {scale, det};
}

// The grasp: planned on the frame with the hand mapped into the image, again from other
// seeds (and in the full ranges) until the routes are clear and reachable.
PlanResult GraspExecutor::plan_with_retries(const cv::Mat& frame, ExecutionReport& rep) {
  const ExecutionConfig& e = cfg_.execution;
  // The hand in the image: each finger's range and tip mapped through its Jacobian,
  // anchored at its LED's observed start. The ranges are kept `inset` mm inside the
  // model's: the real finger's reach differs from its model's by the model's error, and a
  // plan at the model's boundary may lie beyond it.
  const double scale = mean_image_scale().first;
  auto hand_in_image = [&](double inset) {
    Hand hand;
    hand.force_limit = cfg_.hand.force_limit;
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      const FingerKinematics& k = kin_.finger(f);
      const Vec2 start_px = tracker_.last()[fi];
      const Vec2 start_mm = tip_cmd_[fi];
      auto to_px = [&](const Vec2& mm) -> Vec2 { return start_px + J_[fi] * (mm - start_mm); };
      Polygon poly;
      try {
        poly = k.range_polygon_inset(inset);
      } catch (const InputError& err) {
        fail(std::string("execution.range_inset_mm: the ") + kFingerNames[fi] + "'s range: " + err.what());
      }
      for (Vec2& v : poly) v = to_px(v);
      Finger& fg = hand.fingers[fi];
      fg.name = kFingerNames[fi];
      fg.start = start_px;
      try {
        fg.range = FingerRange(to_px(k.range_centre()), poly);
      } catch (const InputError& err) {
        fail(std::string("the ") + kFingerNames[fi] + "'s range does not map into the image: " + err.what());
      }
      fg.tip_radius = kin_.geometry().tip_radius_mm * std::sqrt(std::abs(J_[fi].determinant()));
    }
    return hand;
  };
  Config pc = cfg_;
  pc.trajectory.approach_distance_px = e.approach_distance_mm * scale;
  pc.trajectory.clearance_px = e.path_clearance_mm * scale;
  // A grasp is only as good as the fingers' ways to it: when a route cannot keep its
  // clearance inside the finger's range, the GA is run again from other seeds (the best
  // grasp of up to `plan_attempts` runs whose routes are all clear and reachable wins;
  // if none is, the first run's).
  PlanResult plan;
  auto routes_ok = [&](const PlanResult& r, const Hand& hand) {
    for (const Trajectory& t : r.trajectories)
      if (!t.clear || !t.in_range) return false;
    // Fingers moving together must not cross each other's way (their LEDs would merge,
    // and real fingers would collide), nor pass nearer each other than the clearance the
    // routes keep from the object.
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = a + 1; b < 4; ++b) {
        const std::vector<Vec2>& pa = r.trajectories[a].points;
        const std::vector<Vec2>& pb = r.trajectories[b].points;
        if (polylines_cross(pa, pb)) return false;
        const double ra = hand.fingers[a].tip_radius, rb = hand.fingers[b].tip_radius;
        if (closest_approach(pa, pb, 0.25 * std::min(ra, rb)) < ra + rb + pc.trajectory.clearance_px) return false;
      }
    return true;
  };
  // An object that no grasp reaches within the inset ranges (one at the edge of what the
  // hand can span) is planned again in the model's full ranges: a grasp at the boundary may
  // miss, none certainly does.
  const std::array<double, 2> insets{e.range_inset_mm, 0.0};
  for (std::size_t k = 0; k < (e.range_inset_mm > 0 ? 2u : 1u); ++k) {
    const double inset = insets[k];
    const Hand hand = hand_in_image(inset);
    rep.range_inset_mm = inset;
    bool have_good = false;
    for (int attempt = 0; attempt < e.plan_attempts; ++attempt) {
      pc.ga.random_seed = cfg_.ga.random_seed + static_cast<unsigned long long>(attempt);
      Planner planner(pc);
      PlanResult r;
      try {
        r = planner.plan_image(frame, *rep.seed_px, hand);
      } catch (const Error& err) {
        fail(err.what());
      }
      ++rep.plan_attempts;
      const bool good = r.feasible && routes_ok(r, hand);
      if (attempt == 0 || (good && (!have_good || r.grasp.Q > plan.grasp.Q))) plan = std::move(r);
      have_good = have_good || good;
      if (!plan.feasible) break;  // Q = 0 everywhere: another seed will not help
      if (have_good) break;
    }
    if (plan.feasible) break;
  }
  if (!plan.feasible) {
    rep.plan = plan;
    fail("no feasible grasp (Q = 0 everywhere the GA searched)");
  }
  return plan;
}

// Approach directions, expected approach lengths and the grip forces of the plan.
void GraspExecutor::set_approach_and_grip(ExecutionReport& rep, PlanResult plan) {
  const ExecutionConfig& e = cfg_.execution;
  const double det_sum = mean_image_scale().second;
  // Approach directions and expected approach lengths, in the hand frame.
  for (std::size_t f = 0; f < 4; ++f) {
    const Trajectory& t = plan.trajectories[f];
    const Vec2 d_px = t.points.back() - t.points[static_cast<std::size_t>(t.precontact_index)];
    const Vec2 d_mm = J_[f].inverse() * d_px;
    approach_dir_mm_[f] = d_mm.norm() > 1e-9 ? Vec2(d_mm.normalized()) : Vec2(-tip_cmd_[f].normalized());
    approach_len_mm_[f] = d_mm.norm();
  }
  // Grip: the planned ratios scaled so that friction can carry grip_safety times the
  // weight estimated from the footprint's area, an assumed height and density.
  const double area_mm2 = static_cast<double>(plan.area_px) / det_sum;
  rep.estimated_mass_g = area_mm2 * e.assumed_height_mm * e.assumed_density_g_cm3 / 1000.0;
  const double weight_n = rep.estimated_mass_g / 1000.0 * kGravity;
  // Each finger's share of the grip: its planned normal force m_i cos(psi_i).
  std::array<double, 4> share{};
  for (std::size_t f = 0; f < 4; ++f) share[f] = plan.grasp.forces[f] * plan.grasp.cos_psi[f];
  const double sum = share[0] + share[1] + share[2] + share[3];
  const auto [smallest, largest] = std::minmax_element(share.begin(), share.end());
  rep.grip_n = std::max(e.grip_min_n, e.grip_safety * weight_n / (e.assumed_friction * std::max(sum, 1e-6)));
  // No finger is asked for less than min_finger_force_n: a target near the tactile
  // sensors' dead zone, drift and noise could not be told from a lost contact.
  if (*smallest > 0) rep.grip_n = std::max(rep.grip_n, e.min_finger_force_n / *smallest);
  // No finger is asked for more than grip_max_n: a target beyond the tactile sensors' range
  // (or the driver's force limit) could never be reached, only pressed toward.
  if (*largest > 0) rep.grip_n = std::min(rep.grip_n, e.grip_max_n / *largest);
  for (std::size_t f = 0; f < 4; ++f) {
    target_force_[f] = rep.grip_n * plan.grasp.forces[f] * plan.grasp.cos_psi[f];
    rep.fingers[f].target_force_n = target_force_[f];
  }
  rep.plan = std::move(plan);
  if (plan_hook_) plan_hook_(*rep.plan);
}

// The visual servo's state across frames, per finger.
struct GraspExecutor::ServoState {
  explicit ServoState(const GraspExecutor& x)
      : cmd_at_obs(x.tip_cmd_), goal(x.tip_cmd_), prev_cmd(x.tip_cmd_), clamps_seen(x.clamp_count_) {
    const ExecutionConfig& e = x.cfg_.execution;
    cycles_per_frame = std::max(1, static_cast<int>(std::lround(e.frame_period_s / x.io_.period_s())));
    step_per_frame = e.servo_speed_mm_s * e.frame_period_s;  // the servo's largest move per frame
    step_per_cycle = step_per_frame / cycles_per_frame;
  }
  std::array<std::size_t, 4> wp{};  // current waypoint per finger
  std::array<bool, 4> done{};
  std::array<Vec2, 4> cmd_at_obs;  // commanded position when last observed
  std::array<Vec2, 4> goal;
  std::array<std::optional<Vec2>, 4> prev_obs{};
  std::array<Vec2, 4> prev_cmd;
  std::array<double, 4> err{};
  std::array<int, 4> clamps_seen;
  std::array<int, 4> held_at_edge{};  // frames at the last waypoint with the set-point clamped
  std::array<int, 4> settled{};       // frames in a row within tolerance at the goal, command held
  std::array<bool, 4> looking{};      // a correction sent at the goal: wait for the LED to stand still
  std::array<std::optional<Vec2>, 4> last_p{};
  int cycles_per_frame = 1;
  double step_per_frame = 0, step_per_cycle = 0;
};

void GraspExecutor::servo_to_preshape(ExecutionReport& rep, bool settle_only) {
  const ExecutionConfig& e = cfg_.execution;
  ServoState s(*this);
  if (settle_only)
    for (std::size_t f = 0; f < 4; ++f) s.wp[f] = static_cast<std::size_t>(rep.plan->trajectories[f].precontact_index);
  int dropped_in_a_row = 0;
  for (int it = 0; it < e.servo_max_iterations; ++it) {
    drive_toward_goals(s);
    auto blobs = observe_blobs();
    if (!blobs) {  // a dropped frame: hold the goals, try the next
      if (++dropped_in_a_row > kLostFramesMax)
        fail("the camera delivered no frame for " + std::to_string(dropped_in_a_row) + " frames");
      continue;
    }
    dropped_in_a_row = 0;
    std::array<Vec2, 4> predicted{};
    for (std::size_t f = 0; f < 4; ++f) predicted[f] = tracker_.last()[f] + J_[f] * (tip_cmd_[f] - s.cmd_at_obs[f]);
    const auto obs = tracker_.update(*blobs, predicted);
    check_touch_before_preshape(s);
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      if (!s.done[fi]) servo_finger(rep, f, obs[fi], *rep.plan, s);
    }
    if (std::all_of(s.done.begin(), s.done.end(), [](bool b) { return b; })) return;
  }
  std::string which;
  for (std::size_t f = 0; f < 4; ++f)
    if (!s.done[f])
      which += std::string(which.empty() ? "" : ", ") + kFingerNames[f] +
               (rep.fingers[f].servo_iterations > 0 ? " (" + fmt(s.err[f], 1) + " px off)" : " (never observed)");
  fail("visual servo did not converge within " + std::to_string(e.servo_max_iterations) + " frames: " + which);
}

// Lets one frame period pass, the fingertip commands moving toward their goals.
void GraspExecutor::drive_toward_goals(const ServoState& s) {
  for (int c = 0; c < s.cycles_per_frame; ++c) {
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      const Vec2 d = s.goal[fi] - tip_cmd_[fi];
      if (d.norm() > 1e-9) command_tip(f, tip_cmd_[fi] + clamp_norm(d, s.step_per_cycle));
    }
    cycle();
  }
}

// The tactile sensors are watched on the way: a touch before the approach is a collision.
void GraspExecutor::check_touch_before_preshape(const ServoState& s) {
  const auto touch = this->touch();
  for (std::size_t f = 0; f < 4; ++f)
    if (!s.done[f] && touch[f] > 4 * cfg_.execution.contact_threshold_n)
      fail("collision: the " + std::string(kFingerNames[f]) + " touched something on its way to the preshape (" +
           fmt(touch[f]) + " N)");
}

// One frame of finger `f`'s servo along its trajectory from its observed LED `obs`: the
// next goal, or done at the preshape.
void GraspExecutor::servo_finger(ExecutionReport& rep, int f, const std::optional<Vec2>& obs, const PlanResult& plan,
                                 ServoState& s) {
  const ExecutionConfig& e = cfg_.execution;
  constexpr double kLookahead_px = 6.0;  // the carrot: how far along the path each frame aims
  constexpr int kSettleFrames = 3;
  constexpr double kStill_px = 0.25;  // an LED that moved less than this in a frame stands still
  const auto fi = static_cast<std::size_t>(f);
  if (!obs) {
    ++rep.fingers[fi].led_lost_frames;
    s.goal[fi] = tip_cmd_[fi];  // hold still until it is seen again
    if (tracker_.lost_frames()[fi] > kLostFramesMax)
      fail("LED lost: the " + std::string(kFingerNames[fi]) + "'s LED was not seen for more than " +
           std::to_string(kLostFramesMax) + " frames");
    return;
  }
  const Vec2 p = *obs;
  s.cmd_at_obs[fi] = tip_cmd_[fi];
  ++rep.fingers[fi].servo_iterations;
  update_jacobian(fi, p, s);
  const bool still = s.last_p[fi] && (p - *s.last_p[fi]).norm() < kStill_px;
  s.last_p[fi] = p;
  const Trajectory& t = plan.trajectories[fi];
  const std::size_t last = static_cast<std::size_t>(t.precontact_index);
  while (s.wp[fi] < last && (t.points[s.wp[fi]] - p).norm() < kLookahead_px) ++s.wp[fi];
  // A waypoint the finger cannot reach (its set-point was clamped to the range): skip on.
  const bool clamped = clamp_count_[fi] > s.clamps_seen[fi];
  if (clamped && s.wp[fi] < last) ++s.wp[fi];
  s.clamps_seen[fi] = clamp_count_[fi];
  s.held_at_edge[fi] = clamped && s.wp[fi] == last ? s.held_at_edge[fi] + 1 : 0;
  const Vec2 e_px = t.points[s.wp[fi]] - p;
  s.err[fi] = e_px.norm();
  // A preshape just beyond the finger's range: held at the range's edge for ten frames,
  // it is taken from there if it is close (the approach starts a little off its line),
  // else the grasp is out of reach.
  if (s.held_at_edge[fi] >= 10 && s.err[fi] >= e.servo_tolerance_px) {
    if (s.err[fi] > 4 * e.servo_tolerance_px)
      fail("finger out of range: the " + std::string(kFingerNames[fi]) + "'s preshape lies " + fmt(s.err[fi], 1) +
           " px beyond its range");
    rep.fingers[fi].final_image_error_px = s.err[fi];
    s.done[fi] = true;
    s.goal[fi] = tip_cmd_[fi];
    return;
  }
  // At the goal the servo looks, then moves: a correction is sent whole (servo_gain of
  // the error), and the next look waits until the command has arrived and the LED stands
  // still. A lagging or compliant finger (or one whose drive has play) is still moving
  // for some frames after its command stops; correcting it every frame from where it
  // momentarily is would overshoot and circle the goal.
  if (s.wp[fi] == last && s.looking[fi]) {
    if ((s.goal[fi] - tip_cmd_[fi]).norm() > 1e-9 || !still) return;
    s.looking[fi] = false;
  }
  if (s.wp[fi] == last && s.err[fi] < e.servo_tolerance_px) {
    // Within tolerance: hold still and look again; a lagging or compliant servo (or its
    // play) may still be moving the fingertip. Done once it has stayed within tolerance
    // for kSettleFrames frames with the command held.
    s.goal[fi] = tip_cmd_[fi];
    if (++s.settled[fi] >= kSettleFrames) {
      s.done[fi] = true;
      rep.fingers[fi].final_image_error_px = s.err[fi];
    }
    return;
  }
  s.settled[fi] = 0;
  const double gain = s.wp[fi] == last ? e.servo_gain : 1.0;  // follow the path, then settle on the goal
  s.goal[fi] = tip_cmd_[fi] + clamp_norm(gain * (J_[fi].inverse() * e_px), s.step_per_frame);
  s.looking[fi] = s.wp[fi] == last;
}

// Broyden's rank-one update of finger `fi`'s Jacobian from the last observed motion (if
// execution.broyden), and the observation kept for the next.
void GraspExecutor::update_jacobian(std::size_t fi, const Vec2& p, ServoState& s) {
  if (cfg_.execution.broyden && s.prev_obs[fi]) {
    const Vec2 dx = tip_cmd_[fi] - s.prev_cmd[fi];
    if (dx.squaredNorm() > 0.04) {
      const Vec2 dp = p - *s.prev_obs[fi];
      J_[fi] += (dp - J_[fi] * dx) * dx.transpose() / dx.squaredNorm();
    }
  }
  s.prev_obs[fi] = p;
  s.prev_cmd[fi] = tip_cmd_[fi];
}

// The fingertip's set-point at height z_mm above the tip plane, where it stands in x, y;
// false (set-point unchanged) when the joints cannot reach it.
bool GraspExecutor::set_tip_height(int f, double z_mm) {
  const auto fi = static_cast<std::size_t>(f);
  JointVec q = q_cmd_[fi];
  if (!kin_.finger(f).inverse(tip_cmd_[fi], z_mm, q)) return false;
  q_cmd_[fi] = q;
  io_.set_joint_targets(f, q);
  return true;
}

// The table as a height reference (execution.table_reference). The hand model puts every
// fingertip in one plane, but its errors (joint zeros, link lengths) leave the real tips
// millimetres apart in height, and contacts at different heights squeeze the object with a
// couple that tips it out of level once it leaves the table. So each active finger is
// lowered where it stands until its tactile sensor feels the table. There its centre is
// one tip radius above the table, whatever the model says, and the difference becomes the
// finger's height correction for the rest of the trial. A finger that finds no table
// within the search (or cannot reach lower) keeps the model's height, and the message
// says so. Then every finger rises to its corrected tip plane.
std::string GraspExecutor::reference_table(ExecutionReport& rep, const std::array<bool, 4>& active) {
  const ExecutionConfig& e = cfg_.execution;
  const double dt = io_.period_s();
  const HandGeometry& hg = kin_.geometry();
  const double on_table = hg.tip_radius_mm - hg.tip_plane_height_mm;  // the model's z of a tip resting on it
  const double deepest = on_table - e.table_search_mm;
  tare_tactile();  // nothing touches yet
  std::array<double, 4> z = tip_z_;
  std::array<int, 4> above{};
  std::array<bool, 4> searching = active;
  const double step = e.table_touch_speed_mm_s * dt;
  // Bounded: every cycle lowers each searching finger by `step` until `deepest`.
  while (std::any_of(searching.begin(), searching.end(), [](bool b) { return b; })) {
    const auto t = touch();
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      if (!searching[fi]) continue;
      above[fi] = t[fi] > e.contact_threshold_n ? above[fi] + 1 : 0;
      if (above[fi] >= 2) {  // two readings in a row: the table
        searching[fi] = false;
        rep.fingers[fi].table_found = true;
        tip_z_[fi] = z[fi] - on_table;
        rep.fingers[fi].height_correction_mm = tip_z_[fi];
        continue;
      }
      if (z[fi] - step < deepest || !set_tip_height(f, z[fi] - step)) {
        searching[fi] = false;
        continue;
      }
      z[fi] -= step;
    }
    cycle();
  }
  // Up to the (corrected) tip plane, all together: past it by kOver, then down onto it, so
  // that it is reached moving down as the table was (a drive's play, which a reversal
  // takes up, is then the same as at the touch).
  constexpr double kOver_mm = 2.0;
  const double v = e.approach_speed_mm_s * dt;
  for (const double over : {kOver_mm, 0.0}) {
    for (bool moving = true; moving;) {
      moving = false;
      for (int f = 0; f < 4; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        const double goal = tip_z_[fi] + over;
        if (!active[fi] || std::abs(z[fi] - goal) < 1e-9) continue;
        z[fi] += std::clamp(goal - z[fi], -v, v);
        // Unreachable: this pass ends for the finger, its set-point left at the last
        // height the joints reached.
        if (!set_tip_height(f, z[fi])) z[fi] = goal;
        moving = true;
      }
      cycle();
    }
  }
  wait(0.1);
  std::string msg;
  for (std::size_t f = 0; f < 4; ++f) {
    if (!active[f]) continue;
    msg += std::string(msg.empty() ? "" : ", ") + kFingerNames[f] + " " +
           (rep.fingers[f].table_found ? fmt(tip_z_[f], 1) + " mm" : std::string("no table found"));
  }
  return "heights on the table: " + msg;
}

void GraspExecutor::guarded_approach(ExecutionReport& rep, const std::array<Vec2, 4>& dirs_mm,
                                     const std::array<double, 4>& expected_mm, double speed_mm_s) {
  const ExecutionConfig& e = cfg_.execution;
  const double step = speed_mm_s * io_.period_s();
  std::array<bool, 4> touching{};
  std::array<int, 4> above{}, below{};
  std::array<double, 4> travel{};
  while (true) {
    const auto touch = this->touch();
    bool all = true;
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      if (touching[fi]) {
        // A finger in contact waits for the others, but keeps its contact: the others may
        // push the object away from it before they touch (a thin bar slides). Lost for two
        // readings, it closes again, its travel still counted against the overrun.
        below[fi] = touch[fi] < 0.5 * e.contact_threshold_n ? below[fi] + 1 : 0;
        if (below[fi] < 2) continue;
        touching[fi] = false;
        rep.fingers[fi].contact = false;
        below[fi] = above[fi] = 0;
      }
      above[fi] = touch[fi] > e.contact_threshold_n ? above[fi] + 1 : 0;
      if (above[fi] >= 2) {  // two readings in a row: contact, this finger stops
        touching[fi] = true;
        rep.fingers[fi].contact = true;
        rep.fingers[fi].contact_time_s = io_.time_s();
        rep.fingers[fi].approach_travel_mm = travel[fi];
        continue;
      }
      all = false;
      if (travel[fi] > expected_mm[fi] + e.approach_overrun_mm)
        fail("no contact: the " + std::string(kFingerNames[fi]) + " travelled " + fmt(travel[fi], 1) +
             " mm along its approach without touching");
      command_tip(f, tip_cmd_[fi] + step * dirs_mm[fi]);
      travel[fi] += step;
    }
    if (all) return;
    cycle();
  }
}

double GraspExecutor::filtered_grip_scale(const std::array<double, 4>& raw, std::array<double, 4>& F,
                                          double alpha) const {
  double sum_f = 0, sum_target = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    F[f] += alpha * (raw[f] - F[f]);
    sum_f += F[f];
  }
  for (double t : target_force_) sum_target += t;
  return sum_f / std::max(sum_target, 1e-9);
}

void GraspExecutor::force_control(ExecutionReport& rep) {
  const ExecutionConfig& e = cfg_.execution;
  const double dt = io_.period_s();
  const int settle_cycles = std::max(1, static_cast<int>(std::lround(0.1 / dt)));
  const int max_cycles = static_cast<int>(std::lround(e.force_timeout_s / dt));
  int within = 0;
  std::array<int, 4> lost{};
  std::array<double, 4> F{};
  // The readings are low-pass filtered (10 ms) against the sensors' noise.
  const double alpha = std::min(1.0, dt / 0.01);
  F = touch();
  // The grip is one number. On a free object the four normal forces are not independent:
  // once the contacts are made, the object's equilibrium (with what the table's friction
  // can add) fixes their ratios, and with the planned contacts those are the planned ones.
  // So the servo drives the grip's scale s = sum F / sum target to 1, every finger moving
  // along its approach line in proportion to its target; it does not chase four readings
  // one by one. Four independent targets cannot all be met when the sensors' gains differ
  // (each is good to the class's +-15 %): the fingers would push the object across the
  // table, the light ones first, until one lost contact.
  double sum_target = 0;
  for (double t : target_force_) sum_target += t;
  for (int c = 0; c < max_cycles; ++c) {
    const auto raw = touch();
    const double scale = filtered_grip_scale(raw, F, alpha);
    const bool ok = std::abs(1.0 - scale) <= e.force_tolerance + 0.01 / std::max(sum_target, 1e-9);
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      const double err = (1.0 - scale) * target_force_[fi];
      lost[fi] = raw[fi] < 0.5 * e.contact_threshold_n ? lost[fi] + 1 : 0;
      if (lost[fi] * dt > 0.05)
        fail("slip: the " + std::string(kFingerNames[fi]) + " lost contact during force control");
      const double v = std::clamp(e.force_gain_mm_s_per_n * err, -e.approach_speed_mm_s, e.approach_speed_mm_s);
      command_tip(f, tip_cmd_[fi] + v * dt * approach_dir_mm_[fi]);
    }
    within = ok ? within + 1 : 0;
    if (within >= settle_cycles) {
      for (std::size_t f = 0; f < 4; ++f) rep.fingers[f].measured_force_n = F[f];
      return;
    }
    cycle();
  }
  std::string worst;
  for (std::size_t f = 0; f < 4; ++f) {
    rep.fingers[f].measured_force_n = F[f];
    worst +=
        std::string(worst.empty() ? "" : ", ") + kFingerNames[f] + " " + fmt(F[f]) + "/" + fmt(target_force_[f]) + " N";
  }
  fail("grip not within tolerance after " + fmt(e.force_timeout_s, 1) + " s: " + worst);
}

void GraspExecutor::lift_and_manipulate(ExecutionReport& rep) {
  const ExecutionConfig& e = cfg_.execution;
  const double dt = io_.period_s();
  auto touching = [&]() {
    const auto t = touch();
    int n = 0;
    for (double v : t) n += v > 0.5 * e.contact_threshold_n;
    return n;
  };
  rep.grasp_tips_mm = tip_cmd_;
  for (std::size_t f = 0; f < 4; ++f) rep.fingers[f].measured_force_n = touch()[f];

  begin(rep, "lift");
  // The grip servo of the force phase goes on through the lift and the hold (vision
  // strategy): as the object's weight comes onto the compliant fingers they bend and the
  // normal forces change; the servo keeps the grip's scale where force control left it.
  const bool hold_grip = rep.strategy == Strategy::Vision;
  double sum_target = 0;
  for (double t : target_force_) sum_target += t;
  std::array<double, 4> F = touch();
  const double alpha = std::min(1.0, dt / 0.01);
  auto grip_step = [&]() {
    if (!hold_grip || !(sum_target > 0)) return;
    const double scale = filtered_grip_scale(touch(), F, alpha);
    for (int f = 0; f < 4; ++f) {
      const auto fi = static_cast<std::size_t>(f);
      const double v = std::clamp(e.force_gain_mm_s_per_n * (1.0 - scale) * target_force_[fi], -e.approach_speed_mm_s,
                                  e.approach_speed_mm_s);
      command_tip(f, tip_cmd_[fi] + v * dt * approach_dir_mm_[fi]);
    }
  };
  const int n_lift = static_cast<int>(std::ceil(e.lift_mm / (e.lift_speed_mm_s * dt)));
  for (int i = 1; i <= n_lift; ++i) {
    lift_cmd_ = std::min(e.lift_mm, i * e.lift_speed_mm_s * dt);
    io_.set_lift_mm(lift_cmd_);
    grip_step();
    cycle();
  }
  const int n_hold = std::max(0, static_cast<int>(std::lround(e.hold_s / dt)));
  for (int i = 0; i < n_hold; ++i) {
    grip_step();
    cycle();
  }
  const int held = touching();
  if (held < 3) fail("object dropped during the lift (" + std::to_string(held) + " fingers still touch)");
  rep.grasped = true;
  keep_frame(rep.frame_lifted);
  end(rep, "lifted " + fmt(e.lift_mm, 0) + " mm, " + std::to_string(held) + " fingers touching");

  begin(rep, "manipulate");
  const std::array<Vec2, 4> base = tip_cmd_;
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : base) c += p / 4.0;
  struct Pose {
    double tx, ty, rot_deg;
  };
  const double T = e.manip_translation_mm, R = e.manip_rotation_deg;
  const Pose protocol[] = {{T, 0, 0},  {0, 0, 0}, {-T, 0, 0}, {0, 0, 0}, {0, T, 0},  {0, 0, 0},
                           {0, -T, 0}, {0, 0, 0}, {0, 0, R},  {0, 0, 0}, {0, 0, -R}, {0, 0, 0}};
  for (std::size_t f = 0; f < 4; ++f)
    rep.fingers[f].range_margin_min_mm = kin_.finger(static_cast<int>(f)).range_margin(base[f]);
  const std::array<int, 4> clamps_before = clamp_count_;
  Pose from{0, 0, 0};
  const int n_move = std::max(1, static_cast<int>(std::lround(e.manip_move_s / dt)));
  int dropped_at = -1;
  for (std::size_t m = 0; m < std::size(protocol) && dropped_at < 0; ++m) {
    const Pose& to = protocol[m];
    for (int i = 1; i <= n_move; ++i) {
      const double u = static_cast<double>(i) / n_move;
      const double s = u * u * (3 - 2 * u);  // smooth start and stop
      const double tx = from.tx + s * (to.tx - from.tx), ty = from.ty + s * (to.ty - from.ty);
      const double a = (from.rot_deg + s * (to.rot_deg - from.rot_deg)) * kPi / 180.0;
      const double ca = std::cos(a), sa = std::sin(a);
      for (int f = 0; f < 4; ++f) {
        const auto fi = static_cast<std::size_t>(f);
        const Vec2 r = base[fi] - c;
        const Vec2 target = c + Vec2(ca * r.x() - sa * r.y() + tx, sa * r.x() + ca * r.y() + ty);
        rep.fingers[fi].range_margin_min_mm =
            std::min(rep.fingers[fi].range_margin_min_mm, kin_.finger(f).range_margin(target));
        command_tip(f, target);
      }
      cycle();
    }
    from = to;
    wait(e.manip_pause_s);
    if (touching() < 3) dropped_at = static_cast<int>(m);
  }
  for (std::size_t f = 0; f < 4; ++f) rep.fingers[f].out_of_range_cycles = clamp_count_[f] - clamps_before[f];
  if (dropped_at < 0) {
    wait(0.3);
    if (touching() < 3) dropped_at = static_cast<int>(std::size(protocol)) - 1;
  }
  if (dropped_at >= 0) {
    std::string why = "object dropped during manipulation move " + std::to_string(dropped_at + 1) + " of " +
                      std::to_string(std::size(protocol));
    std::string out;
    for (std::size_t f = 0; f < 4; ++f)
      if (rep.fingers[f].out_of_range_cycles > 0) out += std::string(out.empty() ? "" : ", ") + kFingerNames[f];
    if (!out.empty()) why += " (finger out of range: " + out + ")";
    fail(why);
  }
  rep.manipulated = true;
  std::string margins;
  for (std::size_t f = 0; f < 4; ++f)
    margins +=
        std::string(margins.empty() ? "" : ", ") + kFingerNames[f] + " " + fmt(rep.fingers[f].range_margin_min_mm, 1);
  end(rep, std::to_string(std::size(protocol)) + " moves held; smallest range margins (mm): " + margins);
}

// ---------------------------------------------------------------- strategies

void GraspExecutor::failed(ExecutionReport& rep, const std::string& why) {
  rep.failed_phase = phase_;
  rep.failure = why;
  PhaseReport& p = rep.phases.back();
  p.ok = false;
  p.end_s = io_.time_s();
  p.message = why;
  if (phase_hook_) phase_hook_(p, false);
}

ExecutionReport GraspExecutor::run(Strategy strategy, const std::function<void(ExecutionReport&)>& phases) {
  ExecutionReport rep;
  start_report(rep, strategy);
  try {
    phases(rep);
  } catch (const ExecutionFailure& f) {
    failed(rep, f.why);
  } catch (const HandStopped& s) {
    failed(rep, s.what());
  }
  rep.frames = frames_;
  rep.dropped_frames = dropped_;
  rep.sim_time_s = io_.time_s();
  return rep;
}

ExecutionReport GraspExecutor::run_vision(std::optional<Vec2> seed_px) {
  return run(Strategy::Vision, [&](ExecutionReport& rep) {
    begin(rep, "calibrate");
    identify_and_calibrate(rep);
    end(rep, "four LEDs identified; Jacobians from " + std::string(cfg_.execution.calibration_both_signs ? "+-" : "+") +
                 fmt(cfg_.execution.calibration_move_mm, 1) + " mm moves");

    begin(rep, "plan");
    plan_grasp(rep, seed_px);
    end(rep, "Q = " + fmt(rep.plan->grasp.Q, 3) + ", grip " + fmt(rep.grip_n) + " N for an estimated " +
                 fmt(rep.estimated_mass_g, 0) + " g");

    begin(rep, "preshape");
    servo_to_preshape(rep);
    std::string table;
    if (cfg_.execution.table_reference) {
      // Referenced where the tips stand, next to their contacts; then settled on the
      // preshape again (the touch and its play moved them a little).
      table = "; " + reference_table(rep, {true, true, true, true});
      servo_to_preshape(rep, true);
    }
    int worst = 0;
    for (const FingerReport& f : rep.fingers) worst = std::max(worst, f.servo_iterations);
    end(rep, "all fingers at their preshape after at most " + std::to_string(worst) + " frames" + table);

    begin(rep, "approach");
    tare_tactile();  // the fingertips are in the air
    guarded_approach(rep, approach_dir_mm_, approach_len_mm_, cfg_.execution.approach_speed_mm_s);
    end(rep, "all four fingers in contact");

    begin(rep, "force");
    force_control(rep);
    end(rep, "grip within " + fmt(100 * cfg_.execution.force_tolerance, 0) + " % of its target");
    keep_frame(rep.frame_grasped);

    lift_and_manipulate(rep);
  });
}

ExecutionReport GraspExecutor::run_tactile() {
  const ExecutionConfig& e = cfg_.execution;
  return run(Strategy::Tactile, [&](ExecutionReport& rep) {
    begin(rep, "preshape");
    // The fixed preshape: each fingertip on a circle about the hand's centre, in the
    // direction of its start position.
    std::array<Vec2, 4> pre{};
    std::array<bool, 4> all{true, true, true, true};
    for (int f = 0; f < 4; ++f) {
      const Vec2 s = kin_.finger(f).geometry().start_mm;
      pre[static_cast<std::size_t>(f)] = kin_.finger(f).clamp_to_range(s.normalized() * e.tactile_preshape_radius_mm);
      approach_dir_mm_[static_cast<std::size_t>(f)] = -s.normalized();
    }
    move_tips(pre, 40.0, all);
    wait(0.2);
    const std::string table = e.table_reference ? "; " + reference_table(rep, all) : std::string();
    end(rep, "fixed preshape at " + fmt(e.tactile_preshape_radius_mm, 0) + " mm from the hand's centre" + table);
    keep_frame(rep.frame_initial);

    begin(rep, "approach");
    // Close until the fingertip would reach the centre.
    for (std::size_t f = 0; f < 4; ++f)
      approach_len_mm_[f] = std::max(0.0, pre[f].norm() - kin_.geometry().tip_radius_mm - e.approach_overrun_mm);
    tare_tactile();  // the fingertips are in the air
    guarded_approach(rep, approach_dir_mm_, approach_len_mm_, e.tactile_close_speed_mm_s);
    end(rep, "all four fingers in contact");

    begin(rep, "force");
    std::array<Vec2, 4> further{};
    for (std::size_t f = 0; f < 4; ++f) further[f] = tip_cmd_[f] + e.tactile_further_mm * approach_dir_mm_[f];
    move_tips(further, e.tactile_close_speed_mm_s, all);
    wait(0.2);
    for (std::size_t f = 0; f < 4; ++f) rep.fingers[f].measured_force_n = touch()[f];
    end(rep, "each finger pressed " + fmt(e.tactile_further_mm, 1) + " mm further");
    keep_frame(rep.frame_grasped);

    lift_and_manipulate(rep);
  });
}

}  // namespace vgrasp
