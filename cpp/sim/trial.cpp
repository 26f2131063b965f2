#include "sim/trial.h"

#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "grasp/rng.h"

namespace vgrasp {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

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
  return s;
}

std::optional<cv::Mat> SimulatedHandIO::capture() { return camera_.render(scene()); }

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
    os.height_mm = 25.0;
    os.mass_g = 40.0;
    os.friction = 0.8;
  } else {
    os = object_spec(spec.object);
  }
  SimWorld w;
  w.object = scene_object(os, cfg.simulation, spec.position_mm, spec.yaw_rad);
  const SceneObject& obj = w.object;
  const HandGeometry geometry = default_hand_geometry();
  {
    // The object must lie clear of the fingertips at their start: an object the open hand
    // cannot surround is bad input, not a trial.
    const double c = std::cos(obj.yaw_rad), s = std::sin(obj.yaw_rad);
    Polygon placed;
    for (const Vec2& p : obj.outline_mm)
      placed.emplace_back(obj.position_mm.x() + c * p.x() - s * p.y(), obj.position_mm.y() + s * p.x() + c * p.y());
    for (const FingerGeometry& f : geometry.fingers)
      if (point_in_polygon(placed, f.start_mm) || distance_to_polyline(placed, f.start_mm) < geometry.tip_radius_mm + 1.0)
        throw InputError("trial: the object reaches the " + f.name +
                         "'s start position; it must fit between the open hand's fingertips");
  }
  w.plant = std::make_unique<Plant>(geometry, obj, cfg.simulation, spec.noise_seed);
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

namespace {
TrialOutcome run_trial_impl(const TrialSpec& spec, const Config& cfg_in, TrialRecording* rec);
}

TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg) { return run_trial_impl(spec, cfg, nullptr); }

TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg, TrialRecording& recording) {
  if (!(recording.frame_period_s > 0) || !(recording.force_period_s > 0) || !(recording.frame_scale > 0) ||
      recording.frame_scale > 1 || recording.max_frames < 0)
    throw InputError("recording: expected frame_period_s > 0, force_period_s > 0, 0 < frame_scale <= 1 and "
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
  const HandKinematics kin(plant.hand());
  SimulatedHandIO io(plant, *world.camera, 1);

  // The truth, sampled every cycle: the object's height and the true contact forces.
  std::vector<double> t_log, z_log;
  std::vector<std::array<double, 4>> f_log;
  t_log.reserve(20000);
  z_log.reserve(20000);
  f_log.reserve(20000);
  GraspExecutor exec(cfg, kin, io);
  exec.keep_frames(spec.keep_frames);
  std::unique_ptr<SimCamera> observer;
  double next_frame_s = 0, next_force_s = 0;
  if (rec) {
    observer = std::make_unique<SimCamera>(world.camera_model, cfg.camera, spec.noise_seed ^ 0x0B5E7E4ULL);
    rec->sim_time_s.store(0.0);
  }
  auto record = [&]() {
    const double t = plant.time_s();
    rec->sim_time_s.store(t);
    if (t + 1e-9 >= next_force_s) {
      next_force_s += rec->force_period_s;
      rec->force_t_s.push_back(t);
      rec->touch_n.push_back(plant.touch());
      rec->true_force_n.push_back(plant.contact_normal_force());
    }
    if (t + 1e-9 >= next_frame_s && static_cast<int>(rec->frames.size()) < rec->max_frames) {
      next_frame_s += rec->frame_period_s;
      if (std::optional<cv::Mat> f = observer->render(io.scene())) {
        cv::Mat small;
        cv::resize(*f, small, cv::Size(), rec->frame_scale, rec->frame_scale, cv::INTER_AREA);
        rec->frame_t_s.push_back(t);
        rec->frames.push_back(small);
      }
    }
  };
  exec.set_cycle_hook([&]() {
    t_log.push_back(plant.time_s());
    z_log.push_back(plant.object_pose().position_mm.z());
    f_log.push_back(plant.contact_normal_force());
    if (rec) record();
  });
  // A user's click inside the object: its centroid as the camera images it.
  const auto click = out.camera.project(Eigen::Vector3d(obj.position_mm.x(), obj.position_mm.y(), 0.0));
  out.report = spec.strategy == Strategy::Vision ? exec.run_vision(click) : exec.run_tactile();

  auto at_time = [&](double t, const auto& log) {
    std::size_t i = 0;
    while (i + 1 < t_log.size() && t_log[i + 1] <= t) ++i;
    return log.empty() ? typename std::decay_t<decltype(log)>::value_type{} : log[i];
  };
  // However the executor ended, the scene runs on for half a second with the set-points
  // held, so that an object on its way down is judged where it lands.
  const int settle = static_cast<int>(std::lround(0.5 / io.period_s()));
  for (int i = 0; i < settle; ++i) {
    io.cycle();
    if (rec) record();
  }
  out.final_height_mm = plant.object_pose().position_mm.z();

  // The paper's classes: picked up = the lift ended with the object up; held = it was
  // still up after the whole manipulation protocol.
  const double lift_threshold = 0.5 * cfg.execution.lift_mm;
  for (const PhaseReport& p : out.report.phases) {
    if (p.name == "lift") {
      out.lift_height_mm = at_time(p.end_s, z_log);
      out.picked_up = p.ok && out.lift_height_mm > lift_threshold;
    }
    if (p.name == "force" && p.ok) out.contact_force_n = at_time(p.end_s, f_log);
  }
  out.held = out.picked_up && out.report.manipulated && out.final_height_mm > lift_threshold;
  out.sim_time_s = plant.time_s();
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}
}  // namespace

}  // namespace vgrasp
