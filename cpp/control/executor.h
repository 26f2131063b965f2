// Grasp execution (§6) and the tactile-only baseline (§7.1), on any HandIO.
//
// Vision strategy: find the four LEDs and tell them apart by moving each finger;
// calibrate each finger's 2x2 image Jacobian from moves along the hand frame's axes;
// map each finger's range and fingertip into the image through its Jacobian; plan on
// the captured image (sections 4-5); drive every finger along its planned trajectory to
// its preshape by differential visual feedback (dx_R = J^-1 dx_I with a gain and a step
// limit; Broyden update optional); approach slowly along the approach line until the
// tactile reading passes the threshold; when all four touch, servo each normal force to
// grip * m_i * cos(psi_i); lift; manipulate.
// Tactile strategy: a fixed preshape around the hand's centre, all fingers closing
// toward it together, each stopping at contact and then moving a fixed distance further;
// lift; the same manipulation.
//
// The executor reads only what a real controller could: images, joint readings, tactile
// readings, and its own hand model (kinematics) — never the camera's pose or the object.
// Frames: hand-frame millimetres (tip plane) for fingertip positions, image pixels for
// everything seen.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "control/hand_io.h"
#include "control/leds.h"
#include "core/config.h"
#include "grasp/planner.h"
#include "hand/kinematics.h"

namespace vgrasp {

enum class Strategy { Vision, Tactile };

struct PhaseReport {
  std::string name;  ///< "identify", "calibrate", "plan", "preshape", "approach", "force", "lift", "manipulate"
  bool ok = false;
  double start_s = 0, end_s = 0;
  std::string message;  ///< what happened (or why it failed)
};

struct FingerReport {
  Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();  ///< px per mm, as calibrated (vision)
  int servo_iterations = 0;                            ///< frames of visual feedback to the preshape
  double final_image_error_px = 0;                     ///< at the preshape
  bool contact = false;
  double contact_time_s = 0;
  double approach_travel_mm = 0;  ///< guarded approach (or closing) travel to contact
  /// The fingertip's height correction from the table reference (execution.table_reference):
  /// commanded this far above the model's tip plane so that it truly stands in it, mm.
  double height_correction_mm = 0;
  bool table_found = false;        ///< the table reference felt the table (else the model's height is kept)
  double target_force_n = 0;       ///< normal force aimed at (vision) / 0 (tactile)
  double measured_force_n = 0;     ///< tactile reading at the end of grasping
  double range_margin_min_mm = 0;  ///< smallest distance to the range boundary during manipulation
  int out_of_range_cycles = 0;     ///< cycles in which a set-point had to be clamped to the range
  int led_lost_frames = 0;
};

struct ExecutionReport {
  Strategy strategy = Strategy::Vision;
  bool grasped = false;      ///< the controller believes it holds the object after the lift
  bool manipulated = false;  ///< and still after the manipulation
  std::string failed_phase;  ///< empty on success
  std::string failure;       ///< why (no contact, slip, object dropped, finger out of range, LED lost, ...)
  std::vector<PhaseReport> phases;
  std::array<FingerReport, 4> fingers;
  std::optional<PlanResult> plan;  ///< vision strategy
  std::optional<Vec2> seed_px;     ///< where segmentation was seeded
  std::string seed_source;         ///< "auto" or "given"
  int plan_attempts = 0;           ///< GA runs until every route was clear and reachable
  double range_inset_mm = 0;       ///< how far inside the model's ranges the plan was made
  double grip_n = 0;               ///< grip scale chosen from the weight estimate
  double estimated_mass_g = 0;
  int frames = 0, dropped_frames = 0;
  double sim_time_s = 0;
  /// Camera frames kept for figures: before planning, after grasping, after the lift.
  cv::Mat frame_initial, frame_grasped, frame_lifted;
  /// Commanded fingertip positions (hand frame) at the end of grasping.
  std::array<Vec2, 4> grasp_tips_mm{};
  /// Steps toward the hand's centre taken at the start to bring every LED into view.
  int led_search_steps = 0;
};

class GraspExecutor {
 public:
  /// `cfg` supplies vision/quality/GA/trajectory (planning) and execution settings.
  GraspExecutor(const Config& cfg, const HandKinematics& kin, HandIO& io);

  /// The vision-based grasp. `seed_px`: the experiment's click inside the object
  /// (used when cfg.execution.seed == "given"; "auto" finds one in the image).
  ExecutionReport run_vision(std::optional<Vec2> seed_px = std::nullopt);
  /// The tactile-only baseline, centred on the hand's centre (0, 0).
  ExecutionReport run_tactile();

  /// Hook called once per control cycle (tests and experiments watch the truth with it).
  void set_cycle_hook(std::function<void()> hook) { hook_ = std::move(hook); }
  /// Hook called when a phase begins (`begun` true) and when it ends, well or not.
  void set_phase_hook(std::function<void(const PhaseReport&, bool begun)> hook) { phase_hook_ = std::move(hook); }
  /// Hook called with the plan the executor will carry out (tests compare it with the truth).
  void set_plan_hook(std::function<void(const PlanResult&)> hook) { plan_hook_ = std::move(hook); }
  /// Keep copies of three frames for figures (costs a capture or two).
  void keep_frames(bool keep) { keep_frames_ = keep; }

 private:
  struct Failure {
    std::string phase, why;
  };
  // low level
  void cycle();
  void wait(double seconds);
  /// The tactile readings less their tare (tare_tactile).
  std::array<double, 4> touch() const;
  void tare_tactile();
  void command_tip(int f, const Vec2& p);
  void move_tips(const std::array<Vec2, 4>& goal, double speed_mm_s, const std::array<bool, 4>& active);
  std::optional<std::vector<Vec2>> observe_blobs();
  // vision phases
  void identify_and_calibrate(ExecutionReport& rep);
  // identify_and_calibrate's steps
  Vec2 wait_for_led_near(ExecutionReport& rep, int f, const Vec2& near, double gate);
  std::vector<Vec2> find_leds_at_start(ExecutionReport& rep);
  std::vector<Vec2> settle_leds();
  std::vector<Vec2> move_finger_and_settle(int f, const Vec2& p);
  Vec2 led_after_move(ExecutionReport& rep, int f, const Vec2& p, const Vec2& near, double gate);
  std::pair<std::size_t, Vec2> identify_finger_led(int f, const Vec2& home, const Vec2& move,
                                                   const std::vector<Vec2>& rest);
  void calibrate_finger(ExecutionReport& rep, int f, double gate, std::vector<Vec2>& rest, std::array<Vec2, 4>& p0);
  void plan_grasp(ExecutionReport& rep, std::optional<Vec2> seed_px);
  cv::Mat capture_planning_frame(ExecutionReport& rep);
  cv::Mat frame_for_planning(const cv::Mat& frame, ExecutionReport& rep, std::optional<Vec2> seed_px);
  PlanResult plan_with_retries(const cv::Mat& frame, ExecutionReport& rep);
  void set_approach_and_grip(ExecutionReport& rep, PlanResult plan);
  /// The image's scale from the calibrated Jacobians: {mean sqrt|det J| (px per mm), mean |det J|}.
  std::pair<double, double> mean_image_scale() const;
  /// Drives every finger along its trajectory to its preshape; `settle_only`: every finger
  /// is already near its preshape, the servo only settles it there again.
  void servo_to_preshape(ExecutionReport& rep, bool settle_only = false);
  /// The table as each active finger's height reference; returns the phase's message part.
  std::string reference_table(ExecutionReport& rep, const std::array<bool, 4>& active);
  bool set_tip_height(int f, double z_mm);
  // servo_to_preshape's steps
  struct ServoState;
  void drive_toward_goals(const ServoState& s);
  void check_touch_before_preshape(const ServoState& s);
  void servo_finger(ExecutionReport& rep, int f, const std::optional<Vec2>& obs, const PlanResult& plan, ServoState& s);
  void update_jacobian(std::size_t fi, const Vec2& p, ServoState& s);
  void guarded_approach(ExecutionReport& rep, const std::array<Vec2, 4>& dirs_mm,
                        const std::array<double, 4>& expected_mm, double speed_mm_s);
  void force_control(ExecutionReport& rep);
  void lift_and_manipulate(ExecutionReport& rep);
  void begin(ExecutionReport& rep, const char* name);
  void end(ExecutionReport& rep, const std::string& message);
  [[noreturn]] void fail(const std::string& why);
  void start_report(ExecutionReport& rep, Strategy s);
  /// Runs a strategy's phases; a failure inside them ends the report with its phase and reason.
  ExecutionReport run(Strategy strategy, const std::function<void(ExecutionReport&)>& phases);
  void failed(ExecutionReport& rep, const std::string& why);
  void keep_frame(cv::Mat& slot);

  Config cfg_;
  const HandKinematics& kin_;
  HandIO& io_;
  std::function<void()> hook_;
  std::function<void(const PhaseReport&, bool)> phase_hook_;
  std::function<void(const PlanResult&)> plan_hook_;
  bool keep_frames_ = false;
  std::array<Vec2, 4> tip_cmd_{};  ///< commanded fingertip positions (hand frame, tip plane)
  std::array<double, 4> tare_{};   ///< tactile offsets subtracted from the readings
  std::array<double, 4> tip_z_{};  ///< each fingertip's commanded height above the tip plane (table reference)
  std::array<JointVec, 4> q_cmd_{};
  std::array<int, 4> clamp_count_{};
  double lift_cmd_ = 0;
  LedTracker tracker_;
  std::array<Eigen::Matrix2d, 4> J_{};
  std::array<Vec2, 4> approach_dir_mm_{};    ///< unit, toward the object, hand frame
  std::array<double, 4> approach_len_mm_{};  ///< planned approach length (travel limit = this + overrun)
  std::array<double, 4> target_force_{};
  /// The grip's scale (docs/execution.md, force control): `F` low-pass filtered toward the
  /// readings `raw` by `alpha`, then the sum of `F` over the sum of the targets.
  double filtered_grip_scale(const std::array<double, 4>& raw, std::array<double, 4>& F, double alpha) const;
  std::string phase_;
  int frames_ = 0, dropped_ = 0;
};

const char* strategy_name(Strategy s);

}  // namespace vgrasp
