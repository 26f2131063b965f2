// One simulated trial: a paper object (or any outline) placed on the table at a pose,
// a camera drawn at random, the MuJoCo plant, and the grasp executor running a strategy
// through a HandIO in lockstep with the physics; the outcome judged from the truth.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/executor.h"
#include "control/hand_io.h"
#include "sim/camera.h"
#include "sim/objects.h"
#include "sim/plant.h"
#include "sim/realism.h"

namespace vgrasp {

/// The simulated hand: plant + camera behind the HandIO calls. One control cycle is
/// `steps_per_cycle` physics steps; frames are rendered on capture().
class SimulatedHandIO final : public HandIO {
 public:
  SimulatedHandIO(Plant& plant, SimCamera& camera, int steps_per_cycle = 1);
  double period_s() const override { return period_; }
  void cycle() override;
  double time_s() const override { return plant_.time_s(); }
  void set_joint_targets(int finger, const JointVec& q) override { plant_.set_joint_targets(finger, q); }
  void set_lift_mm(double mm) override { plant_.set_lift_mm(mm); }
  JointVec joint_positions(int finger) const override { return plant_.joint_positions(finger); }
  std::array<double, 4> touch() const override { return plant_.touch(); }
  std::optional<cv::Mat> capture() override;
  /// The scene as the camera sees it now (truth).
  CameraScene scene() const;

 private:
  Plant& plant_;
  SimCamera& camera_;
  int steps_;
  double period_;
};

struct TrialSpec {
  std::string object = "hexagon";     ///< a paper object's name (ignored when outline_mm is set)
  std::optional<Polygon> outline_mm;  ///< any simple outline, mm (centred on its centroid by the trial)
  Strategy strategy = Strategy::Vision;
  Vec2 position_mm = Vec2::Zero();  ///< where the object's centroid is placed
  double yaw_rad = 0;
  std::uint64_t camera_seed = 1;  ///< draws the camera's pose and intrinsics
  std::uint64_t noise_seed = 1;   ///< image and touch noise
  CameraFaults faults;
  bool keep_frames = false;
};

/// A trial drawn at random: position within +-`offset_mm`, any yaw, camera and noise
/// seeds derived from `seed`.
TrialSpec random_trial(const std::string& object, Strategy s, std::uint64_t seed, double offset_mm = 8.0);

struct TrialOutcome {
  TrialSpec spec;
  ExecutionReport report;
  // judged from the truth alone (docs/simulation.md, "The truth judge"): "up" means the
  // object's lowest point above half the lift height, its plane tilted less than 15 degrees
  // from the horizontal, and at least three fingertips touching it.
  bool picked_up = false;      ///< up at the end of the lift phase
  bool held = false;           ///< up from then on through the whole manipulation protocol and 0.5 s after
  std::string reason;          ///< why not (empty on success): "not lifted", "knocked over", "dropped", ...
  double lift_height_mm = 0;   ///< object's bottom (its frame origin) at the end of the lift hold
  double final_height_mm = 0;  ///< 0.5 s after the executor ended (set-points held)
  double lift_lowest_mm = 0;   ///< lowest point at the end of the lift
  double lift_tilt_deg = 0;    ///< tilt at the end of the lift
  int lift_tips = 0;           ///< fingertips touching it then
  double final_lowest_mm = 0, final_tilt_deg = 0;
  int final_tips = 0;
  // Servo accuracy from the truth (vision strategy; NaN where the phase did not end well).
  /// At the end of the preshape: distance from each LED's true projection (what the camera
  /// images) to the planned image goal (the trajectory's pre-contact point), px.
  std::array<double, 4> preshape_led_error_px{};
  /// At the end of the approach: distance in the table plane from each fingertip's true
  /// contact with the object to the planned contact point, mm (image distance over the
  /// camera's local scale there).
  std::array<double, 4> contact_error_mm{};
  /// At the end of the preshape (both strategies): each fingertip centre's true height above
  /// the table, mm; the tip plane's height where the table reference corrected it.
  std::array<double, 4> preshape_tip_height_mm{};
  /// The trial's drawn realism (the truth the controller never sees).
  WorldTruth truth;
  std::array<double, 4> contact_force_n{};  ///< true normal forces at the end of grasping
  CameraModel camera;
  double object_mass_g = 0;
  double wall_time_s = 0;
  double sim_time_s = 0;
};

/// The simulated world of a trial, before any controller runs: the object placed on the
/// table, the plant (fingers at their start postures) and the camera drawn for the trial.
/// Built by make_world; run_trial and the hand emulator (driver/emulator.h) both use it,
/// so a scene is the same whether it is run in lockstep or in wall-clock time.
struct SimWorld {
  SceneObject object;                 ///< as placed (position, yaw, physical data)
  WorldTruth truth;                   ///< drawn from spec.noise_seed within cfg.realism
  CameraModel camera_model;           ///< drawn from spec.camera_seed within cfg.camera
  std::unique_ptr<Plant> plant;       ///< noise from spec.noise_seed
  std::unique_ptr<SimCamera> camera;  ///< image noise from spec.noise_seed, spec.faults
};

/// Builds a trial's world: draws its realism (cfg.realism, from spec.noise_seed; the
/// [simulation] object overrides win over the drawn object data), checks the object (a paper object's name, or
/// outline_mm: finite, at least 3 distinct points, simple; centred on its area centroid, with the default prism's
/// physical data), places it, checks that it fits between the open hand's fingertips, and builds the plant and the
/// camera. `cfg` is validated first. Throws InputError (unknown object, bad outline, object over a fingertip's start)
/// or ConfigError (bad configuration).
SimWorld make_world(const TrialSpec& spec, const Config& cfg);

/// The trial of a configuration's [scene] (object, x_mm, y_mm, yaw_deg, camera_seed,
/// noise_seed); the strategy and the faults keep TrialSpec's defaults.
TrialSpec scene_trial(const SceneConfig& scene);

/// What the truth judge sees of the object at one instant.
struct TruthSample {
  double t = 0;            ///< s
  double z = 0;            ///< the object frame's height (bottom face's centroid), mm
  double lowest = 0;       ///< its lowest point above the table, mm
  double tilt = 0;         ///< its plane's tilt out of the horizontal, degrees
  int tips = 0;            ///< fingertips touching it
  bool on_table = false;   ///< it touches the table
  Vec2 xy = Vec2::Zero();  ///< where it is on the table (world x, y), mm
};

struct TruthVerdict {
  bool picked_up = false, held = false;
  std::string reason;  ///< empty on success
};

/// The truth judge (docs/simulation.md). Up: lowest point above half of `lift_mm`, tilt
/// below 15 degrees, at least three fingertips on it. Picked up: up at `lift_end_s` (NaN:
/// the controller never lifted). Held: up at every sample from then to 0.5 s after
/// `protocol_end_s` (NaN: the manipulation protocol did not run through, which is not held);
/// a lapse counts when it lasts 20 ms (a camera frame), not a physics step's contact flicker.
/// `placed_xy`: where the object stood (to tell "squeezed out" from "dropped");
/// `stopped_in`: the controller's failed phase, for the reason when it stopped early.
TruthVerdict judge_truth(const std::vector<TruthSample>& samples, double lift_end_s, double protocol_end_s,
                         double lift_mm, const Vec2& placed_xy, const std::string& stopped_in);

/// Runs one trial. Throws InputError for an unknown object or a bad outline.
TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg = {});

/// A playback of a trial for people watching it (the web page): frames of an observer
/// camera with the trial camera's pose and intrinsics (its own noise, no faults, so that
/// recording changes nothing in the trial) every `frame_period_s` of simulated time,
/// scaled by `frame_scale`, at most `max_frames` of them (later ones are not kept); and
/// every `force_period_s` the tactile readings and the true normal forces. Memory: at
/// most max_frames x (width x height x frame_scale^2) bytes of frames plus 72 bytes per
/// force sample. `sim_time_s` may be read from another thread while the trial runs.
struct TrialRecording {
  double frame_period_s = 0.1;
  double frame_scale = 0.5;
  int max_frames = 300;
  double force_period_s = 0.01;
  std::atomic<double> sim_time_s{0};  ///< progress: the trial's simulated time so far
  std::vector<double> frame_t_s;      ///< simulated time of each frame
  std::vector<cv::Mat> frames;        ///< CV_8UC1
  std::vector<double> force_t_s;
  std::vector<std::array<double, 4>> touch_n;       ///< what the tactile sensors read (N)
  std::vector<std::array<double, 4>> true_force_n;  ///< the simulation's true normal forces (N)
};

/// Runs one trial as run_trial does, filling `recording` as it goes (the outcome is the
/// same as without it).
TrialOutcome run_trial(const TrialSpec& spec, const Config& cfg, TrialRecording& recording);

/// The simulated camera's view of a trial's scene before anything moves (its first frame,
/// the one a user would click on), CV_8UC1. Throws as make_world does.
cv::Mat first_camera_frame(const TrialSpec& spec, const Config& cfg = {});

}  // namespace vgrasp
