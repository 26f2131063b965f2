// The one configuration of vgrasp: plain structs with documented defaults and units,
// read from a TOML file whose sections are named after the areas ([vision], [hand],
// [quality], [ga], [exhaustive], [trajectory]). The same file is read by the C++
// executables and by Python. Unknown keys, wrong types and impossible values raise
// ConfigError naming the key. docs/configuration.md lists every key.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/errors.h"
#include "core/geometry.h"

namespace vgrasp {

/// §4 image analysis. Frame: image pixels.
struct VisionConfig {
  int flood_tolerance = 40;           ///< grey levels; a pixel joins if |I - I_ref| <= tolerance
  std::string flood_range = "fixed";  ///< "fixed": I_ref is the seed's grey; "floating": the neighbour's
  int connectivity = 4;               ///< 4 or 8
  int median_size = 5;                ///< px, odd; 1 disables the median filter on the mask
  int min_area_px = 400;              ///< smaller regions are refused as too small to grasp
  double smoothing_sigma_px = 1.0;    ///< Gaussian smoothing of the grey levels before the sub-pixel edge; 0 = off
  double band_px = 2.0;               ///< the sub-pixel edge is searched within this distance of the mask's edge
  double sample_spacing_px = 1.0;     ///< arc-length spacing of the contour samples
  double normal_width_px = 6.0;       ///< the tangent is the chord over this arc length (smoothing width)
  bool fill_holes = true;             ///< fill the region's holes: the centre of mass is that of the outline's area
  int seed_window_px = 7;             ///< odd; the flood's reference grey is the median of this window at the seed
  int edge_reach_px = 8;              ///< px the region may grow to where the object meets the background; 0 = off
  /// Images whose larger side exceeds this are segmented on a level reduced by an integer
  /// factor (block means) and their contour refined at full resolution; 0 = never.
  int working_size_px = 640;
};

/// Per-finger overrides of the default hand; anything left unset comes from the layout.
struct FingerConfig {
  std::optional<Vec2> start_px;
  std::optional<Vec2> range_centre_px;
  std::optional<Polygon> range_polygon_px;
  std::optional<double> tip_radius_px;
};

/// Hand model for planning. Frame: image pixels (until kinematics provide the ranges).
struct HandConfig {
  double force_limit = 1.0;             ///< largest finger force as a ratio to the thumb's (m0 = 1)
  std::optional<double> tip_radius_px;  ///< all fingertips; default 2.5% of the frame's smaller side
  double range_scale = 1.0;             ///< scales the default ranges' extents
  std::array<FingerConfig, 4> fingers;  ///< thumb, index, middle, ring
};

/// §5 grasp quality.
struct QualityConfig {
  double eps = 1e-9;                  ///< g3's guard against division by zero
  std::string force_model = "paper";  ///< "paper" (m2 = m3) or "relaxed" (least squares, m2 free of m3)
  /// g5 also refuses a contact where the fingertip, touching there, would cut into the
  /// object elsewhere (a concave corner narrower than the fingertip): the paper's
  /// "grasps that are not achievable with real (non point) fingers".
  bool fingertip_fit = true;
  double fingertip_fit_tolerance_px = 0.5;  ///< overlap allowed before a contact counts as unreachable
  /// Coulomb friction coefficient between fingertip and object for the Ferrari-Canny
  /// epsilon reported beside Q (force closure).
  double friction = 0.5;
  /// Return a force-closure grasp (epsilon > 0) whenever the search finds one; otherwise the
  /// best-Q grasp with epsilon = 0 and a warning. The paper preset turns it off.
  bool require_force_closure = true;
  /// "default" or "paper": set as a key, it applies that preset before the section's other keys.
  std::string preset = "default";
};

/// ga.random_seed's largest value (a TOML integer: 2^63 - 1).
constexpr unsigned long long kMaxRandomSeed = 0x7FFFFFFFFFFFFFFFull;
/// The one-line error for a random seed that is not an integer from 0 to kMaxRandomSeed;
/// `got` as the caller shows the value.
ConfigError bad_random_seed(const std::string& got);

/// §5.1 genetic algorithm. Rates are relative weights (normalised to sum 1).
struct GAConfig {
  int population = 200;
  int generations = 100;
  unsigned long long random_seed = 1;
  double rate_replication = 0.02;
  double rate_crossover = 0.35;
  double rate_mutation = 0.35;
  double rate_interpolation = 0.15;
  double rate_extrapolation = 0.15;
  double mutation_sigma = 0.03;  ///< standard deviation of each gene's Gaussian step (s units), first generation
  /// sigma of the last generation; in between sigma falls geometrically. Equal to
  /// mutation_sigma: a constant step.
  double mutation_sigma_final = 0.01;
  double extrapolation_beta = 0.5;  ///< s_z = s_x + beta (s_x - s_y)
  bool elitism = true;              ///< carry the best individual over unchanged
  /// After the last generation, refine the best individual by a compass search along
  /// each gene (steps from 4 contour samples down to 1/4), accepting only improvements.
  /// Not in the paper; false returns the GA's individual untouched.
  bool polish = true;
  std::string init =
      "range";  ///< "range": genes drawn where each finger reaches and its tip fits; "uniform": on all [0,1)
  /// Islands: the population is split into this many sub-populations that evolve apart
  /// (restarts in one run, the same evaluation budget), the best of each migrating to the
  /// next every `migration_interval` generations. 1: one population (the paper).
  int islands = 4;
  int migration_interval = 25;
  /// Polish from the best few distinct elites: the compass search starts from up to this many
  /// individuals of the final populations whose grasps differ (some contact more than
  /// `elite_separation` apart in s), and keeps the best. 1: the best individual alone.
  int polish_elites = 4;
  double elite_separation = 0.02;
  /// Sweeps of the polished answer: each finger in turn moved to the best of the contour
  /// samples where it may touch (in its range, its tip fitting), the other three held, then
  /// polished again; repeated while a sweep improves, at most this many times. 0: none.
  int polish_sweeps = 2;
  /// In each sweep, the polish also starts from this many other peaks of each finger's
  /// profile (the fitness along its start samples, the other three held), best first, and
  /// the grasp takes the best result if it is better. 0: the best sample alone.
  int polish_alternatives = 2;
  /// "default" or "paper": set as a key, it applies that preset before the section's other keys.
  std::string preset = "default";
};

/// Presets (docs/configuration.md): "default" is the struct's defaults; "paper" is the
/// paper's search (one population, fitness-proportional selection, its five operators at
/// vgrasp's documented rates; the polish of the best individual alone, as vgrasp did
/// before the presets) and Q alone (no force-closure requirement).
/// Throws ConfigError naming `key` for another name.
void apply_quality_preset(QualityConfig& q, const std::string& name, const std::string& key = "quality.preset");
void apply_ga_preset(GAConfig& g, const std::string& name, const std::string& key = "ga.preset");

/// Exhaustive reference search (§5.1 held against it).
struct ExhaustiveConfig {
  int samples = 128;  ///< N samples per finger on the contour, s = k / N
};

/// §5.2 approach trajectories. Frame: image pixels.
struct TrajectoryConfig {
  double approach_distance_px = 25.0;  ///< length of the straight final approach along the force direction
  double clearance_px = 4.0;           ///< kept between the fingertip's surface and the object on the way
  int points = 80;                     ///< samples of each trajectory
};

/// The simulated plant (MuJoCo). Frame: world/table millimetres (cpp/hand/kinematics.h).
struct SimulationConfig {
  double timestep_s = 0.001;    ///< physics step
  double servo_kp = 4.0;        ///< joint position servo stiffness, N m / rad
  double joint_damping = 0.04;  ///< N m s / rad
  double link_mass_g = 5.0;     ///< each finger link
  double arm_kp = 5000.0;       ///< lift axis servo stiffness, N / m (the hand's weight is fed forward)
  double contact_timeconst_s =
      0.005;  ///< MuJoCo solref time constant of the contacts (fingertip-object and object-table)
  int noslip_iterations = 10;
  double touch_noise_n = 0.005;  ///< Gaussian noise on each tactile reading, N
  double table_friction = 0.4;
  /// Object overrides (unset: the paper object's documented default).
  std::optional<double> object_height_mm, object_mass_g, object_friction;
};

/// The simulated camera under the table: pose and intrinsics are drawn per trial within
/// these bounds and never told to the controller.
struct CameraConfig {
  int width = 640, height = 480;
  double distance_mm = 500.0;        ///< nominal distance of the optical centre below the table
  double distance_jitter_mm = 20.0;  ///< +- uniform
  double focal_px = 1600.0;          ///< nominal focal length (3.2 px/mm at the table for 500 mm)
  double focal_jitter = 0.04;        ///< relative, +- uniform
  double principal_jitter_px = 8.0;  ///< +- uniform on the principal point
  double tilt_max_deg = 3.0;         ///< optical axis off vertical, up to this
  double yaw_max_deg = 5.0;          ///< rotation about the optical axis, +-
  double shift_max_mm = 3.0;         ///< optical centre off the hand's centre, +- in x and y
  bool mirror = false;               ///< image mirrored (a mirror in the optical path)
  double blur_sigma_px = 0.8;
  double noise_sigma = 3.0;  ///< grey levels
  double object_level = 55, background_level = 200, fingertip_level = 120, led_level = 255;
  double led_radius_mm = 2.0;
  // Realism of the mount, the lens and the light (docs/camera.md); the defaults are the
  // ideal world's (off). The realism profiles set them (cpp/core/camera_profile.cpp).
  double mirror_probability = 0.0;  ///< chance a trial's camera is mirrored (when mirror is false)
  double distortion_max = 0.0;      ///< radial distortion at the image corner, +- this fraction of the radius
  double vignette = 0.12;           ///< the table's light falls off by this fraction to the image corner
  double light_gradient_max = 0.0;  ///< illumination varies linearly across the image by up to +- this fraction
  double flicker = 0.0;             ///< illumination changes by up to +- this fraction from frame to frame
  double led_bloom_px = 0.0;        ///< width (sigma) of the halo an over-exposed LED blooms into; 0 = none
  double led_bloom_gain = 0.0;      ///< the halo's peak, as a fraction of led_level
  bool hand_silhouette = false;     ///< draw the finger links as the camera sees them from below
  double link_level = 120;          ///< grey level of the finger links' silhouettes
};

/// Grasp execution (§6). Hand-frame millimetres and seconds unless a key says px.
struct ExecutionConfig {
  double frame_period_s = 0.02;        ///< camera frame / visual-servo period
  double calibration_move_mm = 4.0;    ///< size of each calibration move (1..10)
  bool calibration_both_signs = true;  ///< average the + and - moves
  double servo_gain = 0.6;             ///< fraction of the image error corrected per frame
  double servo_speed_mm_s = 150.0;     ///< fastest fingertip motion under visual feedback
  double servo_tolerance_px = 1.5;     ///< preshape reached when within this of the goal
  int servo_max_iterations = 400;
  bool broyden = false;   ///< online Jacobian update
  int plan_attempts = 4;  ///< GA runs (seeds random_seed, +1, ...) until every route is clear and reachable
  double approach_distance_mm = 10.0;  ///< pre-contact point this far out along the approach line
  double path_clearance_mm = 5.0;      ///< fingertip surface kept this far from the object on the way to the preshape
  double range_inset_mm = 4.0;  ///< the planner keeps every finger this far inside its model's range (model error)
  double approach_speed_mm_s = 10.0;  ///< guarded approach
  double approach_overrun_mm = 12.0;  ///< beyond the planned contact without touch: no contact
  double contact_threshold_n = 0.05;
  bool table_reference = true;          ///< each fingertip's height referenced on the table before the approach
  double table_touch_speed_mm_s = 5.0;  ///< lowering speed of the table reference
  double table_search_mm = 6.0;         ///< how far below the model's table the reference searches
  double assumed_density_g_cm3 = 1.0;   ///< for the weight estimate (area x height x density)
  double assumed_height_mm = 40.0;      ///< the tallest object a fingertip grasp is sized for (docs/execution.md)
  double assumed_friction = 0.5;
  double grip_safety = 5.0;             ///< friction capacity / estimated weight (docs/execution.md: why 5)
  double grip_min_n = 0.3;              ///< smallest grip scale
  double min_finger_force_n = 0.2;      ///< smallest target normal force of any one finger
  double grip_max_n = 4.0;              ///< largest target normal force of any one finger
  double force_tolerance = 0.15;        ///< relative
  double force_gain_mm_s_per_n = 10.0;  ///< normal-force servo: fingertip speed per newton of error
  double force_timeout_s = 2.0;
  double lift_mm = 40.0;
  double lift_speed_mm_s = 50.0;
  double hold_s = 0.5;
  // manipulation protocol (both strategies)
  double manip_translation_mm = 4.0;
  double manip_rotation_deg = 12.0;
  double manip_move_s = 0.15;  ///< each move
  double manip_pause_s = 0.1;
  // tactile-only baseline (7.1)
  double tactile_preshape_radius_mm = 45.0;
  double tactile_close_speed_mm_s = 10.0;
  double tactile_further_mm = 1.0;  ///< chosen so the squeeze is about the vision grip (docs/execution.md)
  std::string seed = "auto";        ///< "auto": found in the image; "given": the experiment's click
  std::string strategy = "vision";  ///< what vgrasp-controller runs: "vision" (§6) or "tactile" (§7.1)
};

/// The simulated world that the `sim` driver and vgrasp-hand-emulator put before the hand:
/// which object, where, and the seeds of the camera drawn for it. The controller never
/// reads it; it only sees images, joint and tactile readings.
struct SceneConfig {
  std::string object = "hexagon";  ///< a paper object's name (docs/objects.md)
  double x_mm = 0, y_mm = 0;       ///< the object's centroid on the table (hand frame)
  double yaw_deg = 0;
  int camera_seed = 1;  ///< draws the camera's pose and intrinsics
  int noise_seed = 1;   ///< image and touch noise
};

/// The hand driver and its real-time loop (docs/driver.md).
struct DriverConfig {
  std::string driver = "sim";         ///< "sim" (in-process, lockstep) or "udp://HOST:PORT" (camera on PORT+1)
  double period_ms = 1.0;             ///< real-time cycle
  double link_timeout_ms = 20.0;      ///< no valid state for this long (cycles on time): safety stop
  double degraded_window_ms = 250.0;  ///< sliding window of the valid-packet share
  double degraded_min_share = 0.8;    ///< valid states per cycle over the window below this: safety stop
  double vision_timeout_ms = 500.0;   ///< the vision/servo thread silent for this long: safety stop
  double force_limit_n = 8.0;         ///< any tactile reading above: safety stop
  double force_clamp_n = 4.0;         ///< a finger reading above stops squeezing (set-point held where it is)
  double joint_margin_deg = 1.0;      ///< set-points clamped this far inside the joint limits
  std::string safe_state = "hold";    ///< "hold" (keep the joints where they are) or "open"
  double safe_linger_ms = 100.0;      ///< the safe command is repeated this long before the controller exits
  double stall_threshold_ms = 2.0;    ///< a cycle woken later than this is the controller's own stall
  double max_packet_age_ms = 10.0;    ///< a state delivered this much slower than the fastest: late, ignored
  double camera_timeout_ms = 250.0;   ///< a frame not complete within this: dropped
  bool sched_fifo = true;             ///< ask for SCHED_FIFO and locked memory (false: an ordinary thread)
  bool require_realtime = false;      ///< refuse to run (exit 6) without SCHED_FIFO, mlockall and a prefaulted stack
  int rt_priority = 80;               ///< SCHED_FIFO priority of the real-time thread
  std::string log = "";               ///< JSON-lines event log ("" : none, "-" : standard error)
  // ---- the safety layer (docs/driver.md, "Command limits" and "Fault table")
  double joint_speed_max_rad_s = 8.0;  ///< commanded joint velocity limit
  double joint_accel_max_rad_s2 = 400.0;
  double joint_jerk_max_rad_s3 = 40000.0;
  double lift_min_mm = 0.0;  ///< commanded lift range
  double lift_max_mm = 150.0;
  double lift_speed_max_mm_s = 100.0;
  double lift_accel_max_mm_s2 = 2000.0;
  double joint_stop_tolerance_deg = 5.0;  ///< a measured joint this far beyond its limit: safety stop
  double joint_speed_stop_rad_s = 25.0;   ///< a measured joint velocity above (over 10 states): safety stop
  double max_state_age_ms = 10.0;         ///< no command is computed from an older state
  double overrun_max_stall_ms = 10.0;     ///< one wake-up later than this: safety stop (overrun)
  double overrun_window_ms = 1000.0;
  int overrun_max_late = 5;  ///< more own stalls than this within the window: safety stop
  int force_filter_n = 3;    ///< force limit / negative tactile: N of the last M states
  int force_filter_m = 5;
  double tactile_negative_n = -0.2;   ///< a reading below is implausible
  double tactile_stuck_n = 0.05;      ///< a reading at most this while pressing (see press_error_deg) ...
  double press_error_deg = 17.0;      ///< ... a flexion joint this far behind its command ...
  double tactile_stuck_ms = 150.0;    ///< ... for this long: sensor fault
  int send_fail_cycles = 10;          ///< sends failing this many cycles in a row: safety stop
  double holding_n = 0.3;             ///< two fingers reading this: an object is held
  bool open_releases_object = false;  ///< safe_state "open" opens even while an object is held
  std::string safe_lift = "hold";     ///< the lift in the safe state: "hold" or "lower" (slowly)
  double safe_lower_speed_mm_s = 5.0;
  double backoff_speed_rad_s = 0.5;      ///< a force-limit stop backs the offending finger off this fast
  std::string key_file = "";             ///< udp: the shared key (docs/protocol.md); "" needs insecure
  bool insecure = false;                 ///< udp: the all-zero key everyone knows (lab debugging only)
  double handshake_timeout_ms = 3000.0;  ///< udp: the session handshake's answer must come within this
};

/// Realism of the simulated world (docs/configuration.md, [realism]): bounds from which
/// each trial draws the plant's hand, tactile sensors and object, and the error of the
/// controller's hand model. `profile` names the set of values applied before the file's
/// keys (core/profiles.h); a 0 bound means "exact" (the ideal world). The drawn values are
/// the trial's truth, never told to the controller. The struct's defaults are "realistic".
struct RealismConfig {
  std::string profile = "realistic";  ///< "ideal", "realistic" or "harsh"
  double tip_compliance_mm_per_n =
      1.5;                          ///< fingertip deflection per N along its closing direction; 0: simulation.servo_kp
  double servo_lag_s = 0.03;        ///< first-order time constant of each joint servo's set-point
  double backlash_deg = 0.5;        ///< play of each joint's drive: a reversal takes this much before the joint follows
  double joint_noise_deg = 0.05;    ///< Gaussian noise on each joint reading (sigma)
  double joint_quantum_deg = 0.05;  ///< resolution of the joint readings
  double model_link_error = 0.03;   ///< plant link length = model's x (1 +- this), uniform
  double model_base_error_mm = 2.0;        ///< plant finger base = model's +- this in x and y
  double model_zero_error_deg = 2.0;       ///< joint reading = true angle + offset, +- this
  double model_tip_radius_error_mm = 0.5;  ///< plant fingertip radius = model's +- this
  double tactile_gain_error = 0.15;        ///< reading gain 1 +- this, per sensor
  double tactile_drift_n = 0.02;           ///< offset drift reached after 10 s, +- this, per sensor
  double tactile_hysteresis_n = 0.02;      ///< width of the reading's play (backlash-like hysteresis)
  double tactile_saturation_n = 5.0;       ///< readings clip here; 0: never
  double tactile_dead_zone_n = 0.02;       ///< readings below this read 0
  double tactile_noise_n = 0.01;           ///< Gaussian noise (sigma), added to simulation.touch_noise_n in quadrature
  double tactile_frame_error_deg = 5.0;    ///< the sensor's normal is off the true normal by up to this
  double object_mass_error = 0.30;         ///< mass = documented x (height / documented height) x (1 +- this)
  double object_height_min_mm = 15.0;      ///< drawn height; min = max = 0: the object's documented height
  double object_height_max_mm = 40.0;
  double table_friction_min = 0.3;  ///< object-table friction drawn in [min, max]; both 0: simulation.table_friction
  double table_friction_max = 0.6;
  double fingertip_friction_min = 0.4;  ///< fingertip-object friction drawn in [min, max]; both 0: the object's own
  double fingertip_friction_max = 1.0;
  double com_offset = 0.10;  ///< centre of mass off the area centroid, up to this x the object's diameter
  /// Finger links, fingertips and palm collide with object, table and each other (off only
  /// in "ideal").
  bool link_collisions = true;
};

struct Config {
  VisionConfig vision;
  HandConfig hand;
  QualityConfig quality;
  GAConfig ga;
  ExhaustiveConfig exhaustive;
  TrajectoryConfig trajectory;
  SimulationConfig simulation;
  CameraConfig camera;
  ExecutionConfig execution;
  SceneConfig scene;
  DriverConfig driver;
  RealismConfig realism;

  /// Parses TOML text; `source` names it in error messages. Throws ConfigError.
  static Config from_toml_string(const std::string& text, const std::string& source = "<string>");
  /// Reads a TOML file. Throws ConfigError (unreadable file, syntax, keys, values).
  static Config from_toml_file(const std::string& path);
  /// The same with a realism profile replacing the one the text names (applied first, so
  /// the text's keys still override it); an empty `profile` keeps the text's.
  static Config from_toml_string(const std::string& text, const std::string& source, const std::string& profile);
  static Config from_toml_file(const std::string& path, const std::string& profile);
  /// The whole effective configuration as TOML (round-trips through from_toml_string).
  std::string to_toml() const;
  /// Checks every value; throws ConfigError naming the first bad key.
  void validate() const;
};

extern const std::array<const char*, 4> kFingerNames;  ///< "thumb", "index", "middle", "ring"

// Every section is described once, by a table of fields (cpp/core/config_fields.cpp): each
// key's name, type, unit, bounds and one-line doc. The same table parses the TOML, checks
// every value, writes Config::to_toml, gives the Python bindings their attributes and
// docs/configuration.md its tables (scripts/generate_config_doc.py). The struct's member
// initialisers above are the base defaults; profiles and presets are named sets of values
// applied before the file's keys (core/profiles.h, apply_*_preset).

/// A key's value: an unset optional is std::monostate; a point is a Polygon of one vertex;
/// an integer is an int, but ga.random_seed (UInteger, up to 2^63 - 1) a long long.
using FieldValue = std::variant<std::monostate, bool, int, double, std::string, Polygon, long long>;

struct FieldInfo {
  enum Kind { Real, OptionalReal, Integer, UInteger, Boolean, Text, OptionalPoint, OptionalPolygon } kind;
  std::string name;
  double lo = 0, hi = 0;  ///< closed bounds for numbers (and for each coordinate of a point)
  std::string choices;    ///< text: allowed values separated by '|' ("*" any non-empty, "**" any)
  std::string unit;       ///< "mm", "px", "N", ... ("" for counts, ratios and text)
  std::string doc;        ///< one line, Markdown
  std::string source;     ///< for the values a realism profile sets: where they come from
  bool lo_open = false;   ///< lo itself is excluded ("more than lo")
  bool odd = false;       ///< integers: odd values only
  bool zero_off = false;  ///< 0 is also allowed and means "off"
  bool preset = false;    ///< the name of a preset, applied before the section's other keys
};

/// A text key's choices as messages and docs show them: "auto|given" -> "auto/given".
std::string choices_display(const std::string& choices);

/// The sections in the file's order, with the struct that holds each. [hand]'s four finger
/// tables ("hand.thumb", ...) are FingerConfig sections inside it.
extern const std::array<const char*, 12> kSectionNames;

/// The section's name in the TOML file ("simulation", ...; "hand.finger" for FingerConfig,
/// whose tables are named after the finger).
template <class Section>
const char* section_name();
/// Its keys, in the file's order.
template <class Section>
std::vector<FieldInfo> section_fields();
/// The keys of the section named `section` (one of kSectionNames or "hand.finger").
/// Throws ConfigError for another name.
std::vector<FieldInfo> section_fields(const std::string& section);
/// Throws ConfigError ("section.key: unknown key") for a name the section does not have.
/// `section` names the section in messages (nullptr: section_name<Section>()).
template <class Section>
FieldValue get_field(const Section& s, const std::string& name, const char* section = nullptr);
/// Sets one key, checked as a file's value would be: a number for a number (an integer is
/// one), an integer for an integer, true/false, text, a polygon of one vertex for a point,
/// or monostate to unset an optional; the bounds and choices as Config::validate checks
/// them. Throws ConfigError naming "section.key"; the section is unchanged then. A preset
/// key cannot be set this way (apply_*_preset).
template <class Section>
void set_field(Section& s, const std::string& name, const FieldValue& v, const char* section = nullptr);

}  // namespace vgrasp
