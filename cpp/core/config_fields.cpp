// The one description of every configuration key: name, type, unit, bounds and a one-line
// doc (Markdown), in the file's order. config.cpp parses, checks and writes the sections from
// these tables, the bindings make them Python attributes, and scripts/generate_config_doc.py
// makes docs/configuration.md from them: a new key is one line here (and its member in
// config.h, whose initialiser is the default).
#include "core/config_fields.h"

#include <limits>

namespace vgrasp::config_detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIntMax = 2147483647;
// Coordinates and lengths in pixels are bounded: no camera image is larger, and beyond it
// the planner's arithmetic (grids, sample counts) would lose its meaning.
constexpr double kMaxPx = 1e7;

Field real(const char* n, double& v, double lo, double hi, const char* unit, const char* doc) {
  return {FieldInfo::Real, n, &v, lo, hi, "", unit, doc};
}
Field opt_real(const char* n, std::optional<double>& v, double lo, double hi, const char* unit, const char* doc) {
  return {FieldInfo::OptionalReal, n, &v, lo, hi, "", unit, doc};
}
Field integer(const char* n, int& v, double lo, double hi, const char* unit, const char* doc) {
  return {FieldInfo::Integer, n, &v, lo, hi, "", unit, doc};
}
/// An integer that must be one of `choices` ("4|8").
Field integer_of(const char* n, int& v, const char* choices, const char* doc) {
  return {FieldInfo::Integer, n, &v, -kIntMax, kIntMax, choices, "", doc};
}
/// 0 .. 2^63 - 1 (a TOML integer).
Field uinteger(const char* n, unsigned long long& v, const char* doc) {
  return {FieldInfo::UInteger, n, &v, 0, 9223372036854775807.0, "", "", doc};
}
Field boolean(const char* n, bool& v, const char* doc) { return {FieldInfo::Boolean, n, &v, 0, 0, "", "", doc}; }
Field text(const char* n, std::string& v, const char* choices, const char* doc) {
  return {FieldInfo::Text, n, &v, 0, 0, choices, "", doc};
}
/// A preset's name: applied before the section's other keys, whatever its place.
Field preset(const char* n, std::string& v, const char* choices, const char* doc) {
  Field f{FieldInfo::Text, n, &v, 0, 0, choices, "", doc};
  f.preset = true;
  return f;
}
Field opt_point(const char* n, std::optional<Vec2>& v, const char* doc) {
  return {FieldInfo::OptionalPoint, n, &v, -kMaxPx, kMaxPx, "", "px", doc};
}
Field opt_polygon(const char* n, std::optional<Polygon>& v, const char* doc) {
  return {FieldInfo::OptionalPolygon, n, &v, -kMaxPx, kMaxPx, "", "px", doc};
}

}  // namespace

std::vector<Field> fields_of(VisionConfig& v) {
  return {
      integer("flood_tolerance", v.flood_tolerance, 0, 255, "grey levels",
              "a pixel joins the region when `|I − I_ref| ≤ tolerance`"),
      text("flood_range", v.flood_range, "fixed|floating",
           "`\"fixed\"`: `I_ref` is the seed's grey; `\"floating\"`: the neighbour's (region growing may then drift "
           "along gradients)"),
      integer_of("connectivity", v.connectivity, "4|8", "neighbours of a pixel in the flood fill"),
      integer("median_size", v.median_size, 1, 31, "px",
              "the median filter that cleans the region's mask (holes, specks); 1 turns it off")
          .odd_only(),
      integer("min_area_px", v.min_area_px, 1, kIntMax, "px²", "smaller regions are refused as too small to grasp"),
      real("smoothing_sigma_px", v.smoothing_sigma_px, 0, 10, "px",
           "Gaussian smoothing of the grey levels before the sub-pixel edge (0: none)"),
      real("band_px", v.band_px, 1, 10, "px", "the sub-pixel edge is searched within this distance of the mask's edge"),
      real("sample_spacing_px", v.sample_spacing_px, 0.1, 1000, "px",
           "arc-length spacing of the contour samples; an outline may have at most 20000 samples"),
      real("normal_width_px", v.normal_width_px, 0, 200, "px",
           "the tangent at a sample is the chord over this much arc length; the normal is it rotated outward")
          .above(),
      boolean("fill_holes", v.fill_holes,
              "fill the region's holes (print, texture, highlights inside the object), so that the centre of mass is "
              "that of the outline's area; false keeps the paper's region with its holes"),
      integer("seed_window_px", v.seed_window_px, 1, 31, "px",
              "with `flood_range = \"fixed\"` the flood's reference grey `I_ref` is the median of this window at the "
              "seed, so a seed on a line of print still grows the object (1: the seed pixel's grey, as in the paper)")
          .odd_only(),
      integer("edge_reach_px", v.edge_reach_px, 0, 20, "px",
              "after the flood fill the region grows by up to this many pixels into the pixels whose smoothed grey is "
              "still on the object's side of the level halfway between the object's median grey and the background's "
              "(a ring 3–6 px outside the region), so that the edge is where the object meets the background, not "
              "where its texture changes; 0 turns it off"),
      integer("working_size_px", v.working_size_px, 160, 100000, "px",
              "an image whose larger side is at least twice this is segmented on a level reduced by the largest "
              "integer factor `f` that keeps that side at least `working_size_px` (3840 × 2880: 6, 640 × 480; 800 × "
              "600 and anything under 1280 px: not reduced; each level pixel the mean of an `f × f` block), and its "
              "contour is refined at full resolution along each sample's normal; the other `[vision]` lengths and "
              "`min_area_px` are then in the level's pixels (the contour keeps about the samples of a "
              "`working_size_px` image). An unreduced image is segmented as before, identically; 0 never reduces")
          .or_off(),
  };
}

std::vector<Field> fields_of(HandConfig& h) {
  return {
      real("force_limit", h.force_limit, 0, kInf, "",
           "largest force of fingers 1–3 as a ratio to the thumb's (`m0 = 1`); g1 is 0 above it")
          .above(),
      opt_real("tip_radius_px", h.tip_radius_px, 0, kMaxPx, "px",
               "fingertip radius of all fingers (g5, trajectories); unset: 2.5 % of the frame's smaller side")
          .above(),
      real("range_scale", h.range_scale, 0, 100, "", "scales the default ranges' extents").above(),
  };
}

std::vector<Field> fields_of(FingerConfig& f) {
  return {
      opt_point("start_px", f.start_px, "`[x, y]` fingertip position before the grasp"),
      opt_point("range_centre_px", f.range_centre_px,
                "`[x, y]` the range centre `d_i` (the default polygon moves with it)"),
      opt_polygon("range_polygon_px", f.range_polygon_px,
                  "`[[x, y], …]` the range's boundary (at least 3 points enclosing an area; must contain the centre)"),
      opt_real("tip_radius_px", f.tip_radius_px, 0, kMaxPx, "px", "this finger's fingertip radius").above(),
  };
}

std::vector<Field> fields_of(QualityConfig& q) {
  return {
      real("eps", q.eps, 0, kInf, "", "g3's guard against division by zero").above(),
      text("force_model", q.force_model, "paper|relaxed",
           "`\"paper\"`: `m2 = m3`, a 2×2 solve; `\"relaxed\"`: `m1, m2, m3 ≥ 0` minimising `Σ(m_i − ½)²` subject to "
           "equilibrium (closed form: the minimum-norm solution moved along the null space to the nearest feasible "
           "point)"),
      boolean("fingertip_fit", q.fingertip_fit,
              "g5 is also 0 when a fingertip touching at its contact would cut into the object elsewhere (a concave "
              "corner narrower than the fingertip): docs/design-decisions.md"),
      real("fingertip_fit_tolerance_px", q.fingertip_fit_tolerance_px, 0, kInf, "px",
           "overlap allowed before such a contact counts as unreachable"),
      real("friction", q.friction, 0, 10, "",
           "Coulomb friction coefficient μ between fingertip and object for the Ferrari–Canny ε reported beside Q "
           "(`grasp.epsilon`; docs/design-decisions.md, \"Force closure\")"),
      boolean("require_force_closure", q.require_force_closure,
              "the search returns a force-closure grasp (ε > 0) whenever it finds one; when it finds none, the best-Q "
              "grasp with ε = 0 and a one-line warning (`warning` in the JSON, on stderr from `vgrasp plan`). "
              "`feasible` and the exit codes still mean Q > 0"),
      preset("preset", q.preset, "default|paper",
             "applied first, whatever its place in the section; the section's other keys override it. `\"paper\"` "
             "sets `require_force_closure = false` (Q alone, as the paper)"),
  };
}

std::vector<Field> fields_of(GAConfig& g) {
  return {
      integer("population", g.population, 1, 1000000, "",
              "individuals: at least 2, and 2 per island (`population × (generations + 1)` at most 1e8 evaluations)"),
      integer("generations", g.generations, 0, 1000000, "", "generations after the initial population"),
      uinteger("random_seed", g.random_seed,
               "the same seed gives the same result on every run of a build (the generator is xoshiro256**, the "
               "mutation's normal steps Marsaglia and Tsang's ziggurat, both written in the project)"),
      real("rate_replication", g.rate_replication, 0, kInf, "",
           "relative weight of each operator (the five are normalised to sum 1; at least one positive): a copy"),
      real("rate_crossover", g.rate_crossover, 0, kInf, "", "one-point crossover, point p ∈ {0, 1, 2}, two children"),
      real("rate_mutation", g.rate_mutation, 0, kInf, "", "Gaussian step on all four genes, wrapped into [0, 1)"),
      real("rate_interpolation", g.rate_interpolation, 0, kInf, "", "periodic midpoint of two parents"),
      real("rate_extrapolation", g.rate_extrapolation, 0, kInf, "",
           "`s_x + β (s_x − s_y)` along the shortest arc, `s_x` the fitter; equal fitness → mutation of `s_x`"),
      real("mutation_sigma", g.mutation_sigma, 0, 1, "× perimeter",
           "standard deviation of each gene's step in the first generation (0.03: 3 % of the perimeter)")
          .above(),
      real("mutation_sigma_final", g.mutation_sigma_final, 0, 1, "× perimeter",
           "σ of the last generation; σ falls geometrically from `mutation_sigma` (equal values: a constant step)")
          .above(),
      real("extrapolation_beta", g.extrapolation_beta, 0, kInf, "", "β of the extrapolation").above(),
      boolean("elitism", g.elitism,
              "carry the best individual over unchanged (false: the paper's best of the final population)"),
      boolean("polish", g.polish,
              "refine the GA's best individual by a compass search along each gene (steps of 4 down to ¼ contour "
              "sample, improvements only, at most a few hundred evaluations); not in the paper — false returns the "
              "GA's individual untouched. The plan's JSON reports both (`ga.ga_quality`, `ga.best_quality`)"),
      text("init", g.init, "range|uniform",
           "`\"range\"`: each gene of the initial population is drawn from the contour samples inside that finger's "
           "range where its fingertip fits (all in-range samples when it fits nowhere); `\"uniform\"`: on all of "
           "[0, 1)"),
      integer("islands", g.islands, 1, 500000, "",
              "sub-populations (at most population / 2) that evolve apart, each with its own selection and elite: "
              "restarts within one run and the same evaluation budget; 1 is the paper's single population"),
      integer("migration_interval", g.migration_interval, 1, kIntMax, "",
              "every this many generations a copy of each island's best replaces the worst of the next island (a "
              "ring)"),
      integer("polish_elites", g.polish_elites, 1, 64, "",
              "the polish starts from the best individual and from up to this many − 1 more of the final "
              "population, in order of fitness, each differing from those taken (some contact more than "
              "`elite_separation` apart), and keeps the best; 1: the best alone"),
      real("elite_separation", g.elite_separation, 0, 0.5, "× perimeter",
           "s distance (0.02: 2 % of the perimeter) that makes two elites distinct"),
      integer("polish_sweeps", g.polish_sweeps, 0, 100, "",
              "after the polish, each finger in turn moves to the best contour sample where it may touch (inside "
              "its range, its fingertip fitting) with the other three held, and the grasp is polished again; "
              "repeated while a sweep improves, at most this many times (about 4 × the samples in a range "
              "evaluations each); 0: none"),
      integer("polish_alternatives", g.polish_alternatives, 0, 16, "",
              "in each sweep the polish also starts from this many other peaks of each finger's profile (the "
              "fitness along its samples, the other three held; a peak more than `elite_separation` from where "
              "the finger is), best first, and takes the best result where it improves the grasp: a grasp whose "
              "better form needs the other fingers to follow; 0: the best sample alone"),
      preset("preset", g.preset, "default|paper",
             "applied first, the section's other keys override it. `\"paper\"`: `islands = 1`, `polish_elites = 1` — "
             "the paper's operators and fitness-proportional selection at the rates above, with the polish of the "
             "best alone (its sweeps included)"),
  };
}

std::vector<Field> fields_of(ExhaustiveConfig& x) {
  return {
      integer("samples", x.samples, 4, 512, "",
              "N samples per finger, `s = k / N`, restricted to those inside the finger's range"),
  };
}

std::vector<Field> fields_of(TrajectoryConfig& t) {
  return {
      real("approach_distance_px", t.approach_distance_px, 0, kMaxPx, "px",
           "length of the straight final approach along the force direction (shortened, down to 0.7⁷ of it, where "
           "the object's shape leaves no room)")
          .above(),
      real("clearance_px", t.clearance_px, 0, kMaxPx, "px",
           "gap kept between the fingertip's surface and the object on the way to the pre-contact point"),
      integer("points", t.points, 8, 100000, "", "samples of each trajectory"),
  };
}

std::vector<Field> fields_of(SimulationConfig& s) {
  return {
      real("timestep_s", s.timestep_s, 1e-4, 0.01, "s", "physics step; one control cycle is one step"),
      real("servo_kp", s.servo_kp, 0.1, 100, "N m/rad", "joint position servo stiffness"),
      real("joint_damping", s.joint_damping, 0, 1e3, "N m s/rad", "viscous damping of each finger joint"),
      real("link_mass_g", s.link_mass_g, 0.01, 1e4, "g", "mass of each finger link"),
      real("arm_kp", s.arm_kp, 100, 1e6, "N/m", "lift axis stiffness, N/m (100–1e6; the hand's weight is fed forward)"),
      real("contact_timeconst_s", s.contact_timeconst_s, 2e-4, 0.1, "s",
           "MuJoCo `solref` time constant of the contacts, fingertip–object and object–table (at least twice "
           "`timestep_s`)"),
      integer("noslip_iterations", s.noslip_iterations, 0, 1000, "",
              "MuJoCo's no-slip solver passes; with the elliptic cone they keep a fingertip grasp from creeping"),
      real("touch_noise_n", s.touch_noise_n, 0, 1, "N", "Gaussian noise on each tactile reading"),
      real("table_friction", s.table_friction, 0, 5, "", "object–table friction"),
      opt_real("object_height_mm", s.object_height_mm, 0.5, 1000, "mm",
               "overrides the paper object's documented height (docs/objects.md); unset: documented"),
      opt_real("object_mass_g", s.object_mass_g, 0.1, 1e5, "g", "overrides the object's documented mass"),
      opt_real("object_friction", s.object_friction, 0.01, 5, "",
               "overrides the object's documented fingertip friction")};
}

std::vector<Field> fields_of(CameraConfig& c) {
  return {
      integer("width", c.width, 64, 8192, "px", "image width").from("data-sheet class: a VGA machine-vision camera"),
      integer("height", c.height, 64, 8192, "px", "image height").from("data-sheet class: a VGA machine-vision camera"),
      real("distance_mm", c.distance_mm, 50, 1e4, "mm",
           "nominal distance from the optical centre to the aim point on the table, along the axis")
          .from("vgrasp's assumption (the rig's table height)"),
      real("distance_jitter_mm", c.distance_jitter_mm, 0, 1e3, "mm", "± uniform (less than half the distance)")
          .from("vgrasp's assumption: a tape-measured mount, ± 5 % (harsh ± 10 %)"),
      real("focal_px", c.focal_px, 10, 1e6, "px", "nominal focal length: 3.2 px/mm on the table at 500 mm")
          .from("chosen for the field of view (docs/camera.md)"),
      real("focal_jitter", c.focal_jitter, 0, 0.5, "", "relative ±")
          .from("vgrasp's realism requirement (focal length ± 10 %, harsh ± 15 %)"),
      real("principal_jitter_px", c.principal_jitter_px, 0, 1e3, "px", "± on the principal point")
          .from("vgrasp's realism requirement"),
      real("tilt_max_deg", c.tilt_max_deg, 0, 30, "°", "optical axis off vertical, up to this")
          .from("vgrasp's realism requirement (aimed from up to 10°, harsh 20°, off vertical)"),
      real("yaw_max_deg", c.yaw_max_deg, 0, 180, "°", "rotation about the optical axis, ±; 180 means any rotation")
          .from("vgrasp's realism requirement: any rotation about the axis"),
      real("shift_max_mm", c.shift_max_mm, 0, 200, "mm", "aim point off the hand's centre, ± in x and y")
          .from("vgrasp's assumption: aimed at the hand's centre by eye"),
      boolean("mirror", c.mirror, "a mirror in the optical path (the image Jacobians then have negative determinants)"),
      real("blur_sigma_px", c.blur_sigma_px, 0, 10, "px", "optical blur").from("vgrasp's assumption: focused by hand"),
      real("noise_sigma", c.noise_sigma, 0, 60, "grey levels", "sensor noise, grey levels")
          .from("data-sheet class: 8-bit CMOS, about 1 % (harsh, high gain, 2 %) of full scale"),
      real("object_level", c.object_level, 0, 255, "grey levels", "the object's grey (dark: seen through the table)"),
      real("background_level", c.background_level, 0, 255, "grey levels", "the lit table around the object")
          .from("vgrasp's assumption: exposure set so the brightest lit table stays below the LED threshold (235)"),
      real("fingertip_level", c.fingertip_level, 0, 255, "grey levels", "the fingertips' silhouettes")
          .from("vgrasp's assumption: the fingers are silhouettes nearly as dark as the object (55), within the flood "
                "fill's tolerance of it"),
      real("led_level", c.led_level, 0, 255, "grey levels", "a fingertip LED's disc"),
      real("led_radius_mm", c.led_radius_mm, 0.1, 20, "mm", "fingertip LED"),
      real("mirror_probability", c.mirror_probability, 0, 1, "",
           "chance a trial's camera is mirrored when `mirror` is false")
          .from("vgrasp's realism requirement: mirrored or not"),
      real("distortion_max", c.distortion_max, 0, 0.2, "",
           "radial lens distortion at the image corner, ± this fraction of its radius")
          .from("data-sheet class: C-mount machine-vision lenses list 0.1–2 % optical distortion; harsh a cheap wide "
                "lens"),
      real("vignette", c.vignette, 0, 0.9, "", "the table's light falls off by this fraction to the image corner")
          .from("data-sheet class: relative illumination 80 % (harsh 70 %) at the corner"),
      real("light_gradient_max", c.light_gradient_max, 0, 0.5, "",
           "light gradient across the image, drawn per camera up to ± this")
          .from("vgrasp's assumption: a room lamp to one side"),
      real("flicker", c.flicker, 0, 0.5, "", "frame-to-frame light change, ± this fraction")
          .from("data-sheet class: mains-driven LED/fluorescent light ripples a few %"),
      real("led_bloom_px", c.led_bloom_px, 0, 20, "px",
           "an over-exposed LED's halo: Gaussian σ beyond its rim; 0: none")
          .from("vgrasp's assumption: a saturated LED's halo"),
      real("led_bloom_gain", c.led_bloom_gain, 0, 4, "", "the halo's peak as a fraction of `led_level`")
          .from("vgrasp's assumption: a saturated LED's halo"),
      boolean("hand_silhouette", c.hand_silhouette, "draw the finger links as the camera sees them from below")
          .from("vgrasp's realism requirement: the whole hand as the camera sees it"),
      real("link_level", c.link_level, 0, 255, "grey levels", "grey level of the links' silhouettes")
          .from("vgrasp's assumption: the fingers are silhouettes nearly as dark as the object (55), within the flood "
                "fill's tolerance of it")};
}

std::vector<Field> fields_of(ExecutionConfig& e) {
  return {
      real("frame_period_s", e.frame_period_s, 0.001, 1, "s",
           "camera frame / visual servo period (at least `simulation.timestep_s`)"),
      real("calibration_move_mm", e.calibration_move_mm, 0.5, 10, "mm",
           "size of each calibration move along the hand's x and y (0.5–10; a move the finger cannot make stops the "
           "trial)"),
      boolean("calibration_both_signs", e.calibration_both_signs,
              "move − first, then measure from the start to + on each axis (both ends reached moving the same way: a "
              "drive's backlash cancels); false: + only, from the start"),
      real("servo_gain", e.servo_gain, 0.01, 1, "",
           "share of the image error corrected per look at the preshape (0.01–1; the next look waits until the LED "
           "stands still)"),
      real("servo_speed_mm_s", e.servo_speed_mm_s, 1, 1000, "mm/s",
           "fastest fingertip motion under visual feedback (1–1000; a move per frame of this × `frame_period_s`)"),
      real("servo_tolerance_px", e.servo_tolerance_px, 0.05, 50, "px",
           "the preshape is reached within this image distance"),
      integer("servo_max_iterations", e.servo_max_iterations, 1, 100000, "", "frames before the servo gives up"),
      boolean("broyden", e.broyden, "update each Jacobian online (Broyden's rank-one update)"),
      integer("plan_attempts", e.plan_attempts, 1, 100, "",
              "GA runs (seeds `ga.random_seed`, +1, ...) until every route is clear, every contact reachable and "
              "no two fingertips meet on the way"),
      real("approach_distance_mm", e.approach_distance_mm, 0.5, 100, "mm",
           "the pre-contact point is this far out along the approach line (mapped to px through the Jacobians)"),
      real("path_clearance_mm", e.path_clearance_mm, 0, 50, "mm",
           "gap kept between fingertip and object on the way to the preshape"),
      real("range_inset_mm", e.range_inset_mm, 0, 20, "mm",
           "the planner is given each finger's model range shrunk by this on every side (0–20 mm; the sector's inward "
           "offset, `FingerKinematics.range_polygon_inset`), so that the model's error cannot put a plan beyond the "
           "real finger's reach (docs/execution.md); an inset that leaves no room around a range's centre stops the "
           "trial; an object that no grasp within the shrunk ranges reaches is planned again in the full ones"),
      real("approach_speed_mm_s", e.approach_speed_mm_s, 0.1, 500, "mm/s", "guarded approach speed"),
      real("approach_overrun_mm", e.approach_overrun_mm, 0.5, 100, "mm",
           "travel beyond the planned contact without a touch: \"no contact\""),
      real("contact_threshold_n", e.contact_threshold_n, 1e-3, 10, "N",
           "a tactile reading above this, twice in a row, is contact"),
      boolean("table_reference", e.table_reference,
              "before the approach each fingertip is lowered where it stands until its tactile sensor feels the "
              "table; where the model then puts it, against one tip radius above the table, corrects that finger's "
              "height for the rest of the trial (docs/execution.md: contacts at different heights tip the object "
              "when it is lifted); false: the model's tip plane"),
      real("table_touch_speed_mm_s", e.table_touch_speed_mm_s, 0.1, 100, "mm/s",
           "lowering speed of the table reference (its overshoot is this × the servo's lag)"),
      real("table_search_mm", e.table_search_mm, 0.5, 50, "mm",
           "the table reference lowers a fingertip at most this far below where the model puts the table; a finger "
           "that feels nothing keeps the model's height"),
      real("assumed_density_g_cm3", e.assumed_density_g_cm3, 0.01, 30, "g/cm³",
           "weight estimate: footprint area × `assumed_height_mm` × density"),
      real("assumed_height_mm", e.assumed_height_mm, 0.5, 1000, "mm",
           "the object height the weight estimate assumes (the image shows only the footprint): the tallest object "
           "the fingertip grasp is sized for, so that a tall object is not squeezed for a flat one's weight (a light "
           "one is squeezed more than it needs, which costs only force)"),
      real("assumed_friction", e.assumed_friction, 0.01, 5, "", "the friction the grip is sized for"),
      real("grip_safety", e.grip_safety, 1, 100, "",
           "friction capacity over estimated weight (docs/execution.md says why 5)"),
      real("grip_min_n", e.grip_min_n, 0, 100, "N", "smallest grip scale, N"),
      real("min_finger_force_n", e.min_finger_force_n, 0, 100, "N",
           "the grip is raised until no finger's target normal force is below this (`grip_max_n` still caps it): a "
           "target near the tactile sensors' dead zone, drift and noise (about 0.05 N in `realistic`) cannot be told "
           "from a lost contact"),
      real("grip_max_n", e.grip_max_n, 0.01, 100, "N",
           "largest target normal force of any one finger, N: below the tactile sensors' range (the `realistic` class "
           "saturates at 5 N) and the driver's force limit (8 N)"),
      real("force_tolerance", e.force_tolerance, 0.01, 0.9, "",
           "the grip (sum of the normal-force readings over the sum of their targets) within this share of 1"),
      real("force_gain_mm_s_per_n", e.force_gain_mm_s_per_n, 1e-3, 1000, "mm/s per N",
           "force servo: a fingertip's speed per newton of its share of the grip's error, (1 − s) × its target"),
      real("force_timeout_s", e.force_timeout_s, 0.01, 120, "s",
           "the grip must reach its target within this, else the trial stops"),
      real("lift_mm", e.lift_mm, 5, 200, "mm", "pick-up height; picked up means the object's bottom above half of it"),
      real("lift_speed_mm_s", e.lift_speed_mm_s, 1, 1000, "mm/s", "pick-up speed"),
      real("hold_s", e.hold_s, 0, 120, "s", "the object is held this long after the lift, before the manipulation"),
      real("manip_translation_mm", e.manip_translation_mm, 0, 50, "mm",
           "manipulation amplitude of the ±x and ±y moves"),
      real("manip_rotation_deg", e.manip_rotation_deg, 0, 90, "°", "manipulation amplitude of the ± rotations"),
      real("manip_move_s", e.manip_move_s, 0.01, 10, "s",
           "duration of each of the 12 moves (±x, ±y, ±rotation, each out and back)"),
      real("manip_pause_s", e.manip_pause_s, 0, 10, "s", "pause after each move"),
      real("tactile_preshape_radius_mm", e.tactile_preshape_radius_mm, 1, 300, "mm",
           "tactile baseline: fingertips start on this circle about the hand's centre"),
      real("tactile_close_speed_mm_s", e.tactile_close_speed_mm_s, 0.1, 500, "mm/s", "closing speed"),
      real("tactile_further_mm", e.tactile_further_mm, 0, 50, "mm",
           "the fixed further distance after contact (1 mm squeezes about 3 N in all, near the vision strategy's "
           "planned grip; 3 mm squeezes 9 N)"),
      text("seed", e.seed, "auto|given",
           "segmentation seed: `\"auto\"` finds it in the image; `\"given\"` takes the experiment's click (the "
           "object's centre as imaged)"),
      text("strategy", e.strategy, "vision|tactile",
           "what `vgrasp-controller` / `vgrasp run` execute: `\"vision\"` (§6) or `\"tactile\"` (§7.1). The controller "
           "always finds the seed itself (`seed = \"given\"` is refused there)")};
}

std::vector<Field> fields_of(SceneConfig& s) {
  return {text("object", s.object, "*", "a paper object's name (docs/objects.md)"),
          real("x_mm", s.x_mm, -200, 200, "mm",
               "the object's centroid on the table, hand frame (it must fit between the open hand's fingertips)"),
          real("y_mm", s.y_mm, -200, 200, "mm", "the object's centroid on the table, hand frame"),
          real("yaw_deg", s.yaw_deg, -3600, 3600, "°", "its rotation about the vertical"),
          integer("camera_seed", s.camera_seed, 0, 2147483647, "",
                  "draws the camera's pose and intrinsics within [camera]"),
          integer("noise_seed", s.noise_seed, 0, 2147483647, "", "image and tactile noise")};
}

std::vector<Field> fields_of(DriverConfig& d) {
  return {
      text("driver", d.driver, "*",
           "`\"sim\"`: the simulated hand in-process, in lockstep; `\"udp://HOST:PORT\"`: a hand controller speaking "
           "docs/protocol.md (camera on PORT+1; PORT 1–65534)"),
      real("period_ms", d.period_ms, 0.1, 100, "ms",
           "real-time cycle; with `sim`, a whole number of `simulation.timestep_s`"),
      real("link_timeout_ms", d.link_timeout_ms, 1, 60000, "ms",
           "the newest valid state this old (judged after `stall_grace` on-time cycles following an own stall): safety "
           "stop (at least one period)"),
      real("degraded_window_ms", d.degraded_window_ms, 10, 60000, "ms",
           "window of the valid-state share (at least 10 periods)"),
      real("degraded_min_share", d.degraded_min_share, 0, 1, "",
           "valid states per cycle over a full window below this: safety stop (0 turns the rule off)"),
      real("vision_timeout_ms", d.vision_timeout_ms, 10, 600000, "ms",
           "the vision/servo thread sent no set-point for this long (once it has sent one): safety stop"),
      real("force_limit_n", d.force_limit_n, 0.01, 1000, "N", "any tactile reading above: safety stop"),
      real("force_clamp_n", d.force_clamp_n, 0.01, 1000, "N",
           "a finger reading above stops squeezing: its set-point is held where the finger is (at most "
           "`force_limit_n`)"),
      real("joint_margin_deg", d.joint_margin_deg, 0, 20, "°",
           "set-points are clamped this far inside each joint's limits"),
      text("safe_state", d.safe_state, "hold|open",
           "`\"hold\"`: brake, then hold the last set-points (the grip stays); `\"open\"`: go to the open (start) "
           "posture, unless an object is held (see `open_releases_object`)"),
      real("safe_linger_ms", d.safe_linger_ms, 0, 10000, "ms",
           "the safe command is repeated this long before the controller exits"),
      real("stall_threshold_ms", d.stall_threshold_ms, 0.01, 10000, "ms",
           "a cycle that woke later than this is counted and logged as the controller's own stall"),
      real("max_packet_age_ms", d.max_packet_age_ms, 0, 10000, "ms",
           "a state delivered this much slower than the fastest delivery seen is late: counted, not acted upon (0: "
           "off)"),
      real("camera_timeout_ms", d.camera_timeout_ms, 1, 60000, "ms", "a frame not complete within this is dropped"),
      boolean("sched_fifo", d.sched_fifo, "ask for `SCHED_FIFO` and locked memory for the real-time thread"),
      boolean("require_realtime", d.require_realtime,
              "refuse to run (exit 6) without `SCHED_FIFO`, `mlockall` and a prefaulted stack"),
      integer("rt_priority", d.rt_priority, 1, 99, "", "`SCHED_FIFO` priority"),
      text("log", d.log, "**", "JSON-lines event log: a path, `\"-\"` for standard error, `\"\"` for none"),
      real("joint_speed_max_rad_s", d.joint_speed_max_rad_s, 0.01, 1000, "rad/s",
           "commanded joint velocity limit, rad/s (the command limiter, docs/driver.md)"),
      real("joint_accel_max_rad_s2", d.joint_accel_max_rad_s2, 0.1, 1e6, "rad/s²",
           "commanded joint acceleration limit, rad/s²"),
      real("joint_jerk_max_rad_s3", d.joint_jerk_max_rad_s3, 1, 1e9, "rad/s³",
           "commanded joint jerk limit while speeding up, rad/s³"),
      real("lift_min_mm", d.lift_min_mm, 0, 500, "mm", "commanded lift range, lower end"),
      real("lift_max_mm", d.lift_max_mm, 0, 500, "mm",
           "commanded lift range, upper end (at least `execution.lift_mm`)"),
      real("lift_speed_max_mm_s", d.lift_speed_max_mm_s, 0.1, 5000, "mm/s", "commanded lift velocity limit"),
      real("lift_accel_max_mm_s2", d.lift_accel_max_mm_s2, 1, 1e6, "mm/s²", "commanded lift acceleration limit"),
      real("joint_stop_tolerance_deg", d.joint_stop_tolerance_deg, 0, 90, "°",
           "a measured joint this far beyond its limit: safety stop (`joint limit`)"),
      real("joint_speed_stop_rad_s", d.joint_speed_stop_rad_s, 0.01, 1e4, "rad/s",
           "a measured joint faster than this over 10 states: safety stop (`joint speed`)"),
      real("max_state_age_ms", d.max_state_age_ms, 0.1, 60000, "ms",
           "no command is computed from a state older than this (its age at the loop's now)"),
      real("overrun_max_stall_ms", d.overrun_max_stall_ms, 0.1, 60000, "ms",
           "one wake-up later than this: safety stop (`overrun`); `--tolerate-host-stalls`: 1000"),
      real("overrun_window_ms", d.overrun_window_ms, 1, 600000, "ms", "the window of the stall budget"),
      integer("overrun_max_late", d.overrun_max_late, 0, 63, "",
              "more own stalls (> `stall_threshold_ms`) than this in the window: safety stop (0–63; "
              "`--tolerate-host-stalls`: 63)"),
      integer("force_filter_n", d.force_filter_n, 1, 32, "",
              "the force limit and a negative reading stop after N of the last M states (N ≤ M)"),
      integer("force_filter_m", d.force_filter_m, 1, 32, "", "M of the force filter"),
      real("tactile_negative_n", d.tactile_negative_n, -1000, 0, "N", "a tactile reading below this is implausible"),
      real("tactile_stuck_n", d.tactile_stuck_n, 0, 1000, "N",
           "a reading at most this while a flexion joint trails its command by `press_error_deg` ..."),
      real("press_error_deg", d.press_error_deg, 0.1, 180, "°", "... (pressing without feeling it) ..."),
      real("tactile_stuck_ms", d.tactile_stuck_ms, 1, 600000, "ms", "... for this long: safety stop (`sensor fault`)"),
      integer("send_fail_cycles", d.send_fail_cycles, 1, 1000000, "",
              "commands failing to send this many cycles in a row: safety stop"),
      real("holding_n", d.holding_n, 0, 1000, "N",
           "two fingers reading at least this at a stop: an object is held (`safe_state = \"open\"` then holds)"),
      boolean("open_releases_object", d.open_releases_object,
              "`safe_state = \"open\"` opens even while an object is held"),
      text("safe_lift", d.safe_lift, "hold|lower",
           "the lift in the safe state: `\"hold\"`, or `\"lower\"` to `lift_min_mm` slowly"),
      real("safe_lower_speed_mm_s", d.safe_lower_speed_mm_s, 0.01, 1000, "mm/s",
           "how slowly `safe_lift = \"lower\"` lowers"),
      real("backoff_speed_rad_s", d.backoff_speed_rad_s, 0.001, 100, "rad/s",
           "a force-limit stop backs the offending finger off toward the open posture this fast"),
      text("key_file", d.key_file, "**",
           "UDP driver: the shared key file (64 hex digits, mode 0600; `vgrasp-hand-emulator --keygen FILE` makes "
           "one); required unless `insecure` ([protocol](protocol.md#keys-and-the-session))"),
      boolean("insecure", d.insecure,
              "UDP driver: use the all-zero key everyone knows instead of a key file: lab debugging only, logged as a "
              "warning"),
      real("handshake_timeout_ms", d.handshake_timeout_ms, 1, 600000, "ms",
           "UDP driver: the hand controller must answer the session handshake within this")};
}

std::vector<Field> fields_of(RealismConfig& r) {
  return {
      text("profile", r.profile, "ideal|realistic|harsh",
           "the named set of values applied before every key of the file (above)"),
      real("tip_compliance_mm_per_n", r.tip_compliance_mm_per_n, 0, 20, "mm/N",
           "fingertip deflection per N along its closing direction at the start posture, realised by each finger's "
           "joint servo stiffness (0: `simulation.servo_kp`, about 2.5 mm/N)")
          .from("U/M (compliant tendon drive); the value an assumption ≥ 1 mm/N"),
      real("servo_lag_s", r.servo_lag_s, 0, 1, "s", "first-order time constant on every joint set-point")
          .from("assumption (tendon servo bandwidth of some Hz)"),
      real("backlash_deg", r.backlash_deg, 0, 10, "°",
           "play of each joint drive: a reversal takes this much command before the joint moves")
          .from("assumption (tendon slack, sheath friction)"),
      real("joint_noise_deg", r.joint_noise_deg, 0, 5, "°", "Gaussian sigma on each joint reading")
          .from("U/M (Hall-effect angle sensors); value an assumption"),
      real("joint_quantum_deg", r.joint_quantum_deg, 0, 5, "°", "joint reading resolution (12-bit over ~200°)")
          .from("assumption"),
      real("model_link_error", r.model_link_error, 0, 0.2, "", "plant link length = model's × (1 ± this)")
          .from("assumption (vgrasp's realism requirement: ±3 %)"),
      real("model_base_error_mm", r.model_base_error_mm, 0, 10, "mm", "plant finger base = model's ± this in x and y")
          .from("assumption"),
      real("model_zero_error_deg", r.model_zero_error_deg, 0, 10, "°",
           "joint reading = true angle + an offset within ± this")
          .from("assumption"),
      real("model_tip_radius_error_mm", r.model_tip_radius_error_mm, 0, 3, "mm",
           "plant fingertip radius = model's ± this")
          .from("assumption"),
      real("tactile_gain_error", r.tactile_gain_error, 0, 0.9, "", "each sensor's gain 1 ± this").from("class"),
      real("tactile_drift_n", r.tactile_drift_n, 0, 1, "N", "offset drift, linear in time, reaching ± this after 10 s")
          .from("class"),
      real("tactile_hysteresis_n", r.tactile_hysteresis_n, 0, 1, "N",
           "width of the reading's play (it lags reversals of the force)")
          .from("class"),
      real("tactile_saturation_n", r.tactile_saturation_n, 0, 1000, "N", "readings clip at this").from("class"),
      real("tactile_dead_zone_n", r.tactile_dead_zone_n, 0, 1, "N", "forces below this read 0").from("class"),
      real("tactile_noise_n", r.tactile_noise_n, 0, 1, "N",
           "Gaussian sigma, added to `simulation.touch_noise_n` in quadrature")
          .from("class"),
      real("tactile_frame_error_deg", r.tactile_frame_error_deg, 0, 45, "°",
           "the sensor reads the force along its own normal, tilted from the true contact normal by up to this")
          .from("assumption"),
      real("object_mass_error", r.object_mass_error, 0, 0.9, "",
           "mass = documented × (height / documented height) × (1 ± this)")
          .from("assumption (vgrasp's realism requirement: ±30 %)"),
      real("object_height_min_mm", r.object_height_min_mm, 0, 1000, "mm",
           "drawn prism height, lower bound (both 0: the documented height)")
          .from("assumption; the fingertips' plane is 12 mm up"),
      real("object_height_max_mm", r.object_height_max_mm, 0, 1000, "mm", "drawn prism height, upper bound")
          .from("assumption"),
      real("table_friction_min", r.table_friction_min, 0, 5, "",
           "object–table friction drawn in [min, max] (both 0: `simulation.table_friction`)")
          .from("assumption (plastic on glass/acrylic)"),
      real("table_friction_max", r.table_friction_max, 0, 5, "", "object–table friction, upper bound")
          .from("assumption"),
      real("fingertip_friction_min", r.fingertip_friction_min, 0, 5, "",
           "fingertip–object friction drawn in [min, max] (both 0: the object's documented value)")
          .from("assumption (rubber-covered tips on plastic/wood)"),
      real("fingertip_friction_max", r.fingertip_friction_max, 0, 5, "", "fingertip–object friction, upper bound")
          .from("assumption"),
      real("com_offset", r.com_offset, 0, 0.4, "",
           "centre of mass off the area centroid (non-uniform density) by up to this × the object's diameter, kept "
           "inside the footprint's hull")
          .from("assumption"),
      boolean("link_collisions", r.link_collisions,
              "finger links (capsules of 0.75 × the tip radius, at most 5 mm), fingertips and palm collide with the "
              "object, the table and the other fingers")
          .from("the hand's real thickness")};
}

}  // namespace vgrasp::config_detail
