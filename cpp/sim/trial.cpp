#include "sim/trial.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/rng.h"

namespace vgrasp {

namespace {
constexpr double kPi = 3.14159265358979323846;
// A user's outline has no documented mass: it gets the paper objects' density (their
// documented masses over their prisms' volumes: 1.05-1.29 g/cm^3, mean 1.16), so that a
// small outline is not made of lead nor a large one of foam.
constexpr double kOutlineDensity_g_mm3 = 1.15e-3;
constexpr double kOutlineHeight_mm = 25.0;

// The index of the last sample at or before `t` (0 when none is): samples are in time order.
std::size_t sample_index_at(const std::vector<TruthSample>& log, double t) {
  std::size_t i = 0;
  while (i + 1 < log.size() && log[i + 1].t <= t) ++i;
  return i;
}
}  // namespace

SimulatedHandIO::SimulatedHandIO(Plant& plant, SimCamera& camera, int steps_per_cycle)
    : plant_(plant), camera_(camera), steps_(steps_per_cycle), period_(plant.timestep_s() * steps_per_cycle) {
  if (steps_per_cycle < 1) throw InputError("simulated hand: expected at least one physics step per control cycle");
}

void SimulatedHandIO::cycle() {
  for (int i = 0; i < steps_; ++i) plant_.step();
  if (plant_.unstable())
    throw ConfigError("simulation: MuJoCo became unstable at t = " + std::to_string(plant_.time_s()) +
                      " s; lower simulation.servo_kp or simulation.timestep_s, or raise simulation.joint_damping");
}

CameraScene SimulatedHandIO::scene() const {
  CameraScene s;
  s.object_bottom = plant_.object_bottom_world();
  for (int f = 0; f < 4; ++f) s.fingertips[static_cast<std::size_t>(f)] = plant_.fingertip_world_mm(f);
  s.tip_radius_mm = plant_.hand().tip_radius_mm;
  for (int f = 0; f < 4; ++f) {  // the links, for a camera that draws the whole hand
    const FingerChain c = plant_.finger_chain_world_mm(f);
    s.finger_chains[static_cast<std::size_t>(f)] = c.points;
    s.link_radius_mm = c.radius_mm;
  }
  return s;
}

std::optional<cv::Mat> SimulatedHandIO::capture() { return camera_.render(scene()); }

namespace {
// The open hand must stand clear of the object: a tall object whose footprint reaches under
// a finger's links at the start posture (the distal link rises from the tip, 12 mm above
// the table, to about 30 mm) would start inside them. Such a world is not a trial.
void check_links_clear_of_object(const Plant& plant, const SceneObject& obj) {
  Polygon placed;
  for (const Eigen::Vector3d& v : plant.object_bottom_world()) placed.emplace_back(v.x(), v.y());
  for (int f = 0; f < 4; ++f) {
    const FingerChain c = plant.finger_chain_world_mm(f);
    for (std::size_t k = 0; k + 1 < c.points.size(); ++k) {
      const Eigen::Vector3d a = c.points[k], b = c.points[k + 1];
      if (!a.allFinite() || !b.allFinite()) continue;
      const int n = 1 + static_cast<int>(std::ceil((b - a).norm()));  // every millimetre
      for (int i = 0; i <= n; ++i) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / n);
        if (p.z() - c.radius_mm >= obj.height_mm) continue;
        const Vec2 xy(p.x(), p.y());
        if (!point_in_polygon(placed, xy) && distance_to_polyline(placed, xy) >= c.radius_mm) continue;
        char tall[32];
        std::snprintf(tall, sizeof tall, "%.1f", obj.height_mm);
        throw InputError("trial: the object (" + std::string(tall) + " mm tall) reaches under the " +
                         kFingerNames[static_cast<std::size_t>(f)] +
                         "'s links at the open hand's start posture; a shorter or smaller object, or one placed "
                         "nearer the hand's centre, fits");
      }
    }
  }
}
}  // namespace

TrialSpec random_trial(const std::string& object, Strategy s, std::uint64_t seed, double offset_mm) {
  if (!(offset_mm >= 0 && offset_mm <= 30))
    throw InputError("trial: the placement offset must be 0..30 mm (the object must stay inside the hand), got " +
                     std::to_string(offset_mm));
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + 12345);
  TrialSpec t;
  t.object = object;
  t.strategy = s;
  t.position_mm = Vec2((2 * rng.uniform() - 1) * offset_mm, (2 * rng.uniform() - 1) * offset_mm);
  t.yaw_rad = 2 * kPi * rng.uniform();
  t.camera_seed = rng.next();
  t.noise_seed = rng.next();
  return t;
}

SimWorld make_world(const TrialSpec& spec, const Config& cfg) {
  cfg.validate();
  ObjectSpec os;
  if (spec.outline_mm) {
    // Any outline: centred on its centroid, with the default prism's physical data.
    for (const Vec2& p : *spec.outline_mm)
      if (!p.allFinite()) throw InputError("trial: the outline has a point that is not finite");
    // Repeated points (a closing point equal to the first, say) are dropped.
    Polygon o;
    for (const Vec2& p : *spec.outline_mm)
      if (o.empty() || p != o.back()) o.push_back(p);
    while (o.size() > 1 && o.front() == o.back()) o.pop_back();
    if (o.size() < 3) throw InputError("trial: the outline needs at least 3 distinct points");
    const auto [ei, ej] = find_self_intersection(o);
    if (ei >= 0)
      throw InputError("trial: the outline crosses itself (edges " + std::to_string(ei) + " and " + std::to_string(ej) +
                       " meet); give a simple closed outline");
    const Vec2 c = area_centroid(o);
    os.name = spec.object;
    for (const Vec2& p : o) os.outline_mm.push_back(p - c);
    os.height_mm = kOutlineHeight_mm;
    os.mass_g = std::abs(signed_area(os.outline_mm)) * kOutlineHeight_mm * kOutlineDensity_g_mm3;
    os.friction = 0.8;
  } else {
    os = object_spec(spec.object);
  }
  SimWorld w;
  const HandGeometry geometry = default_hand_geometry();  // the controller's model
  {
    ObjectPhysics phys;
    phys.outline_mm = os.outline_mm;
    phys.height_mm = os.height_mm;
    phys.mass_g = os.mass_g;
    phys.friction = os.friction;
    w.truth = draw_world_truth(cfg.realism, cfg.simulation, geometry, phys, spec.noise_seed);
    os.height_mm = w.truth.object_height_mm;
    os.mass_g = w.truth.object_mass_g;
    os.friction = w.truth.fingertip_friction;
  }
  w.object = scene_object(os, cfg.simulation, spec.position_mm, spec.yaw_rad);
  // Explicit [simulation] object overrides win over the drawn values; the record says what was used.
  w.truth.object_height_mm = w.object.height_mm;
  w.truth.object_mass_g = w.object.mass_g;
  w.truth.fingertip_friction = w.object.friction;
  const SceneObject& obj = w.object;
  {
    // The object must lie clear of the fingertips at their start: an object the open hand
    // cannot surround is bad input, not a trial.
    const double c = std::cos(obj.yaw_rad), s = std::sin(obj.yaw_rad);
    Polygon placed;
    for (const Vec2& p : obj.outline_mm)
      placed.emplace_back(obj.position_mm.x() + c * p.x() - s * p.y(), obj.position_mm.y() + s * p.x() + c * p.y());
    for (const FingerGeometry& f : geometry.fingers)
      if (point_in_polygon(placed, f.start_mm) ||
          distance_to_polyline(placed, f.start_mm) < geometry.tip_radius_mm + 1.0)
        throw InputError("trial: the object reaches the " + f.name +
                         "'s start position; it must fit between the open hand's fingertips");
  }
  w.plant = std::make_unique<Plant>(w.truth.hand, obj, cfg.simulation, spec.noise_seed, w.truth.plant);
  check_links_clear_of_object(*w.plant, obj);
  w.camera_model = CameraModel::random(cfg.camera, spec.camera_seed);
  w.camera = std::make_unique<SimCamera>(w.camera_model, cfg.camera, spec.noise_seed ^ 0xC0FFEEULL, spec.faults);
  return w;
}

TrialSpec scene_trial(const SceneConfig& scene) {
  TrialSpec t;
  t.object = scene.object;
  t.position_mm = Vec2(scene.x_mm, scene.y_mm);
  t.yaw_rad = scene.yaw_deg * kPi / 180.0;
  t.camera_seed = static_cast<std::uint64_t>(scene.camera_seed);
  t.noise_seed = static_cast<std::uint64_t>(scene.noise_seed);
  return t;
}

TruthVerdict judge_truth(const std::vector<TruthSample>& log, double lift_end_s, double protocol_end_s, double lift_mm,
                         const Vec2& placed_xy, const std::string& stopped_in) {
  TruthVerdict v;
  const double threshold = 0.5 * lift_mm;
  constexpr double kMaxTilt_deg = 15.0;
  constexpr int kMinTips = 3;
  const std::string phase = stopped_in.empty() ? std::string("?") : stopped_in;
  auto up = [&](const TruthSample& x) { return x.lowest > threshold && x.tilt < kMaxTilt_deg && x.tips >= kMinTips; };
  // Why a sample is not up, from what the truth shows.
  auto why = [&](const TruthSample& x) -> std::string {
    if (x.tilt >= kMaxTilt_deg && x.on_table && x.tips >= 1 && x.tips < kMinTips)
      return "held by " + std::string(x.tips == 1 ? "one finger" : "two fingers") + " and the table";
    if (x.tilt >= kMaxTilt_deg && x.tips == 0) return "knocked over";
    if (x.tilt >= kMaxTilt_deg) return "tilted in the grasp";
    if (x.lowest > threshold) return "held by fewer than three fingertips";
    if (x.tips == 0 && (x.xy - placed_xy).norm() > 10.0) return "squeezed out";
    if (x.tips == 0) return "dropped";
    return "not lifted (slipped down in the grasp)";
  };
  if (log.empty()) {
    v.reason = "no simulation";
    return v;
  }
  if (!std::isfinite(lift_end_s)) {
    const TruthSample& fin = log.back();
    v.reason = fin.tilt >= kMaxTilt_deg ? "knocked over" : "not lifted: the controller stopped in " + phase;
    return v;
  }
  const std::size_t i0 = sample_index_at(log, lift_end_s);
  v.picked_up = up(log[i0]);
  if (!v.picked_up) {
    v.reason = why(log[i0]);
    return v;
  }
  // A failure counts when it lasts kPersist_s (one camera frame): a contact that MuJoCo
  // breaks for a physics step or two while the object stays in the hand is not a drop.
  constexpr double kPersist_s = 0.02;
  const double until = (std::isfinite(protocol_end_s) ? protocol_end_s : log.back().t) + 0.5;
  double down_since = -1;
  for (std::size_t i = i0; i < log.size() && log[i].t <= until + 1e-9; ++i) {
    if (up(log[i])) {
      down_since = -1;
      continue;
    }
    if (down_since < 0) down_since = log[i].t;
    if (log[i].t - down_since >= kPersist_s - 1e-9 || i + 1 == log.size()) {
      v.reason = why(log[i]);
      return v;
    }
  }
  if (!std::isfinite(protocol_end_s)) {
    v.reason = "manipulation not completed: the controller stopped in " + phase;
    return v;
  }
  if (log.back().t < protocol_end_s + 0.5 - 1e-9) {
    v.reason = "the trial ended before 0.5 s after the manipulation";
    return v;
  }
  v.held = true;
  return v;
}

namespace {
TrialOutcome run_trial_impl(const TrialSpec& spec, const Config& cfg_in, TrialRecording* rec);
}

TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg) { return run_trial_impl(spec, cfg, nullptr); }

TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg, TrialRecording& recording) {
  if (!(recording.frame_period_s > 0) || !(recording.force_period_s > 0) || !(recording.frame_scale > 0) ||
      recording.frame_scale > 1 || recording.max_frames < 0)
    throw InputError(
        "recording: expected frame_period_s > 0, force_period_s > 0, 0 < frame_scale <= 1 and "
        "max_frames >= 0");
  return run_trial_impl(spec, cfg, &recording);
}

cv::Mat first_camera_frame(const TrialSpec& spec, const Config& cfg) {
  SimWorld world = make_world(spec, cfg);
  SimulatedHandIO io(*world.plant, *world.camera, 1);
  std::optional<cv::Mat> frame = io.capture();
  if (!frame) throw InputError("camera: the trial's first frame is dropped (a fault); no view to show");
  return *frame;
}

namespace {

// The truth, sampled every cycle: the object's height, lowest point, tilt, the fingertips
// touching it, and the true contact forces.
struct TruthLog {
  explicit TruthLog(Plant& p) : plant(p) {
    samples.reserve(20000);
    forces.reserve(20000);
  }
  // Takes one sample of the plant's state now.
  void sample() {
    int tips = 0;
    for (bool b : plant.tips_touching_object()) tips += b ? 1 : 0;
    const Eigen::Vector3d pos = plant.object_pose().position_mm;
    samples.push_back({plant.time_s(), pos.z(), plant.object_lowest_mm(), plant.object_tilt_deg(), tips,
                       plant.object_on_table(), Vec2(pos.x(), pos.y())});
    forces.push_back(plant.contact_normal_force());
  }
  Plant& plant;
  std::vector<TruthSample> samples;
  std::vector<std::array<double, 4>> forces;
};

// Fills a TrialRecording as the trial runs: the forces every force period, and frames of
// an observer camera of its own every frame period.
class Recorder {
 public:
  Recorder(TrialRecording& rec, const SimWorld& world, const Config& cfg, const TrialSpec& spec, SimulatedHandIO& io)
      : rec_(rec),
        plant_(*world.plant),
        io_(io),
        observer_(world.camera_model, cfg.camera, spec.noise_seed ^ 0x0B5E7E4ULL) {
    rec_.sim_time_s.store(0.0);
  }
  // Records what is due at the plant's time now.
  void record() {
    const double t = plant_.time_s();
    rec_.sim_time_s.store(t);
    if (t + 1e-9 >= next_force_s_) {
      next_force_s_ += rec_.force_period_s;
      rec_.force_t_s.push_back(t);
      rec_.touch_n.push_back(plant_.touch());
      rec_.true_force_n.push_back(plant_.contact_normal_force());
    }
    if (t + 1e-9 >= next_frame_s_ && static_cast<int>(rec_.frames.size()) < rec_.max_frames) {
      next_frame_s_ += rec_.frame_period_s;
      if (std::optional<cv::Mat> f = observer_.render(io_.scene())) {
        cv::Mat small;
        cv::resize(*f, small, cv::Size(), rec_.frame_scale, rec_.frame_scale, cv::INTER_AREA);
        rec_.frame_t_s.push_back(t);
        rec_.frames.push_back(small);
      }
    }
  }

 private:
  TrialRecording& rec_;
  Plant& plant_;
  SimulatedHandIO& io_;
  SimCamera observer_;
  double next_frame_s_ = 0, next_force_s_ = 0;
};

// How far each LED ended from its planned preshape in the image (px), from the truth.
void measure_preshape_errors(TrialOutcome& out, Plant& plant, const PlanResult& plan) {
  for (std::size_t f = 0; f < 4; ++f) {
    const Trajectory& t = plan.trajectories[f];
    const auto led =
        out.camera.project(led_point(plant.fingertip_world_mm(static_cast<int>(f)), plant.hand().tip_radius_mm));
    if (led && t.precontact_index >= 0 && static_cast<std::size_t>(t.precontact_index) < t.points.size())
      out.preshape_led_error_px[f] = (*led - t.points[static_cast<std::size_t>(t.precontact_index)]).norm();
  }
}

// How far each true contact lies from its planned one (mm on the table), from the truth.
void measure_contact_errors(TrialOutcome& out, Plant& plant, const PlanResult& plan) {
  for (std::size_t f = 0; f < 4; ++f) {
    const Eigen::Vector3d c = plant.tip_object_contact_mm(static_cast<int>(f));
    if (!c.allFinite()) continue;
    const auto cp = out.camera.project(Eigen::Vector3d(c.x(), c.y(), 0.0));
    const auto cx = out.camera.project(Eigen::Vector3d(c.x() + 1.0, c.y(), 0.0));
    if (!cp || !cx) continue;
    const double px_per_mm = (*cx - *cp).norm();
    out.contact_error_mm[f] = (*cp - plan.grasp.contacts[f]).norm() / px_per_mm;
  }
}

// The outcome from the truth once the trial has run: the verdict, and the object's state
// at the end and after the lift.
void judge_outcome(TrialOutcome& out, const TruthLog& truth, const Config& cfg, const SceneObject& obj) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<TruthSample>& log = truth.samples;
  const PhaseReport* lift = nullptr;
  const PhaseReport* manip = nullptr;
  for (const PhaseReport& p : out.report.phases) {
    if (p.name == "lift") lift = &p;
    if (p.name == "manipulate") manip = &p;
    if (p.name == "force" && p.ok && !truth.forces.empty())
      out.contact_force_n = truth.forces[sample_index_at(log, p.end_s)];
  }
  const double lift_end = lift ? lift->end_s : nan;
  const double protocol_end = manip && manip->ok ? manip->end_s : nan;
  const TruthVerdict v =
      judge_truth(log, lift_end, protocol_end, cfg.execution.lift_mm, obj.position_mm, out.report.failed_phase);
  out.picked_up = v.picked_up;
  out.held = v.held;
  out.reason = v.reason;
  const TruthSample& fin = log.back();
  out.final_lowest_mm = fin.lowest;
  out.final_tilt_deg = fin.tilt;
  out.final_tips = fin.tips;
  if (lift) {
    const TruthSample& at = log[sample_index_at(log, lift->end_s)];
    out.lift_height_mm = at.z;
    out.lift_lowest_mm = at.lowest;
    out.lift_tilt_deg = at.tilt;
    out.lift_tips = at.tips;
  }
}

TrialOutcome run_trial_impl(const TrialSpec& spec, const Config& cfg_in, TrialRecording* rec) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Config cfg = cfg_in;
  TrialOutcome out;
  out.spec = spec;

  SimWorld world = make_world(spec, cfg);  // validates cfg first
  const SceneObject& obj = world.object;
  Plant& plant = *world.plant;
  out.object_mass_g = obj.mass_g;
  out.camera = world.camera_model;
  out.truth = world.truth;
  // The controller's hand model: the nominal one, not the plant's (sim/realism.h).
  const HandKinematics kin(default_hand_geometry());
  SimulatedHandIO io(plant, *world.camera, 1);

  TruthLog truth(plant);
  GraspExecutor exec(cfg, kin, io);
  exec.keep_frames(spec.keep_frames);
  std::optional<Recorder> recorder;
  if (rec) recorder.emplace(*rec, world, cfg, spec, io);
  exec.set_cycle_hook([&]() {
    truth.sample();
    if (recorder) recorder->record();
  });
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.preshape_led_error_px.fill(nan);
  out.contact_error_mm.fill(nan);
  out.preshape_tip_height_mm.fill(nan);
  std::optional<PlanResult> plan_seen;
  exec.set_phase_hook([&](const PhaseReport& p, bool begun) {
    if (begun || !p.ok) return;
    if (p.name == "preshape")
      for (int f = 0; f < 4; ++f)
        out.preshape_tip_height_mm[static_cast<std::size_t>(f)] = plant.fingertip_world_mm(f).z();
    if (!plan_seen) return;
    if (p.name == "preshape") measure_preshape_errors(out, plant, *plan_seen);
    if (p.name == "approach") measure_contact_errors(out, plant, *plan_seen);
  });
  exec.set_plan_hook([&](const PlanResult& plan) { plan_seen = plan; });
  // A user's click inside the object: its centroid as the camera images it.
  const auto click = out.camera.project(Eigen::Vector3d(obj.position_mm.x(), obj.position_mm.y(), 0.0));
  out.report = spec.strategy == Strategy::Vision ? exec.run_vision(click) : exec.run_tactile();

  // However the executor ended, the scene runs on for half a second with the set-points
  // held, so that an object on its way down is judged where it lands.
  const int settle = static_cast<int>(std::lround(0.5 / io.period_s()));
  for (int i = 0; i < settle; ++i) {
    io.cycle();
    truth.sample();
    if (recorder) recorder->record();
  }
  out.final_height_mm = plant.object_pose().position_mm.z();
  judge_outcome(out, truth, cfg, obj);
  out.sim_time_s = plant.time_s();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}
}  // namespace

}  // namespace vgrasp
