#define TOML_HEADER_ONLY 1
#define TOML_EXCEPTIONS 1
#include "core/config.h"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "core/config_table.h"
#include "core/errors.h"
#include "core/profiles.h"

namespace vgrasp {

const std::array<const char*, 4> kFingerNames = {"thumb", "index", "middle", "ring"};

namespace {

[[noreturn]] void fail(const std::string& key, const std::string& what) { throw ConfigError(key + ": " + what); }

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    default:
      return "a date or time";
  }
}

double as_number(const toml::node& n, const std::string& key) {
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  if (auto v = n.as_floating_point()) {
    const double d = v->get();
    if (!std::isfinite(d)) fail(key, "expected a finite number, got " + std::to_string(d));
    return d;
  }
  fail(key, "expected a number, got " + type_name(n));
}

long long as_int(const toml::node& n, const std::string& key) {
  if (auto v = n.as_integer()) return v->get();
  fail(key, "expected an integer, got " + type_name(n));
}

bool as_bool(const toml::node& n, const std::string& key) {
  if (auto v = n.as_boolean()) return v->get();
  fail(key, "expected true or false, got " + type_name(n));
}

std::string as_string(const toml::node& n, const std::string& key) {
  if (auto v = n.as_string()) return v->get();
  fail(key, "expected a string, got " + type_name(n));
}

Vec2 as_point(const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2)
    fail(key, "expected a point [x, y], got " + (a ? "an array of " + std::to_string(a->size()) : type_name(n)));
  return Vec2(as_number(*a->get(0), key + "[0]"), as_number(*a->get(1), key + "[1]"));
}

Polygon as_polygon(const toml::node& n, const std::string& key) {
  const toml::array* a = n.as_array();
  if (!a) fail(key, "expected an array of points [[x, y], ...], got " + type_name(n));
  Polygon poly;
  for (std::size_t i = 0; i < a->size(); ++i) poly.push_back(as_point(*a->get(i), key + "[" + std::to_string(i) + "]"));
  return poly;
}

/// Walks one table: every key must have a handler, else it is unknown.
using Handler = std::function<void(const toml::node&, const std::string&)>;
void read_table(const toml::table& t, const std::string& prefix, const std::map<std::string, Handler>& handlers) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    auto it = handlers.find(std::string(k.str()));
    if (it == handlers.end()) {
      std::string known;
      for (auto& h : handlers) known += (known.empty() ? "" : ", ") + h.first;
      fail(key, "unknown key (known here: " + known + ")");
    }
    it->second(v, key);
  }
}

const toml::table& as_table(const toml::node& n, const std::string& key) {
  const toml::table* t = n.as_table();
  if (!t) fail(key, "expected a table, got " + type_name(n));
  return *t;
}

// The simulation, camera and execution sections are described by one table of fields each:
// the same table parses, validates and writes them, so a new key is one line here.
struct Field {
  enum Kind { kReal, kInt, kBool, kStr, kOptReal } kind;
  const char* name;
  void* ptr;
  double lo = 0, hi = 0;     ///< closed bounds for numbers
  const char* choices = "";  ///< strings: allowed values separated by '|'
};

Field real(const char* n, double& v, double lo, double hi) { return {Field::kReal, n, &v, lo, hi}; }
Field opt_real(const char* n, std::optional<double>& v, double lo, double hi) {
  return {Field::kOptReal, n, &v, lo, hi};
}
Field integer_f(const char* n, int& v, double lo, double hi) { return {Field::kInt, n, &v, lo, hi}; }
Field boolean_f(const char* n, bool& v) { return {Field::kBool, n, &v}; }
Field choice(const char* n, std::string& v, const char* choices) { return {Field::kStr, n, &v, 0, 0, choices}; }

std::vector<Field> fields_of(SimulationConfig& s) {
  return {real("timestep_s", s.timestep_s, 1e-4, 0.01),
          real("servo_kp", s.servo_kp, 0.1, 100),
          real("joint_damping", s.joint_damping, 0, 1e3),
          real("link_mass_g", s.link_mass_g, 0.01, 1e4),
          real("arm_kp", s.arm_kp, 100, 1e6),
          real("contact_timeconst_s", s.contact_timeconst_s, 2e-4, 0.1),
          integer_f("noslip_iterations", s.noslip_iterations, 0, 1000),
          real("touch_noise_n", s.touch_noise_n, 0, 1),
          real("table_friction", s.table_friction, 0, 5),
          opt_real("object_height_mm", s.object_height_mm, 0.5, 1000),
          opt_real("object_mass_g", s.object_mass_g, 0.1, 1e5),
          opt_real("object_friction", s.object_friction, 0.01, 5)};
}

std::vector<Field> fields_of(CameraConfig& c) {
  return {integer_f("width", c.width, 64, 8192),
          integer_f("height", c.height, 64, 8192),
          real("distance_mm", c.distance_mm, 50, 1e4),
          real("distance_jitter_mm", c.distance_jitter_mm, 0, 1e3),
          real("focal_px", c.focal_px, 10, 1e6),
          real("focal_jitter", c.focal_jitter, 0, 0.5),
          real("principal_jitter_px", c.principal_jitter_px, 0, 1e3),
          real("tilt_max_deg", c.tilt_max_deg, 0, 30),
          real("yaw_max_deg", c.yaw_max_deg, 0, 180),
          real("shift_max_mm", c.shift_max_mm, 0, 200),
          boolean_f("mirror", c.mirror),
          real("blur_sigma_px", c.blur_sigma_px, 0, 10),
          real("noise_sigma", c.noise_sigma, 0, 60),
          real("object_level", c.object_level, 0, 255),
          real("background_level", c.background_level, 0, 255),
          real("fingertip_level", c.fingertip_level, 0, 255),
          real("led_level", c.led_level, 0, 255),
          real("led_radius_mm", c.led_radius_mm, 0.1, 20),
          real("mirror_probability", c.mirror_probability, 0, 1),
          real("distortion_max", c.distortion_max, 0, 0.2),
          real("vignette", c.vignette, 0, 0.9),
          real("light_gradient_max", c.light_gradient_max, 0, 0.5),
          real("flicker", c.flicker, 0, 0.5),
          real("led_bloom_px", c.led_bloom_px, 0, 20),
          real("led_bloom_gain", c.led_bloom_gain, 0, 4),
          boolean_f("hand_silhouette", c.hand_silhouette),
          real("link_level", c.link_level, 0, 255)};
}

std::vector<Field> fields_of(ExecutionConfig& e) {
  return {real("frame_period_s", e.frame_period_s, 0.001, 1),
          real("calibration_move_mm", e.calibration_move_mm, 0.5, 10),
          boolean_f("calibration_both_signs", e.calibration_both_signs),
          real("servo_gain", e.servo_gain, 0.01, 1),
          real("servo_speed_mm_s", e.servo_speed_mm_s, 1, 1000),
          real("servo_tolerance_px", e.servo_tolerance_px, 0.05, 50),
          integer_f("servo_max_iterations", e.servo_max_iterations, 1, 100000),
          boolean_f("broyden", e.broyden),
          integer_f("plan_attempts", e.plan_attempts, 1, 100),
          real("approach_distance_mm", e.approach_distance_mm, 0.5, 100),
          real("path_clearance_mm", e.path_clearance_mm, 0, 50),
          real("range_inset_mm", e.range_inset_mm, 0, 20),
          real("approach_speed_mm_s", e.approach_speed_mm_s, 0.1, 500),
          real("approach_overrun_mm", e.approach_overrun_mm, 0.5, 100),
          real("contact_threshold_n", e.contact_threshold_n, 1e-3, 10),
          real("assumed_density_g_cm3", e.assumed_density_g_cm3, 0.01, 30),
          real("assumed_height_mm", e.assumed_height_mm, 0.5, 1000),
          real("assumed_friction", e.assumed_friction, 0.01, 5),
          real("grip_safety", e.grip_safety, 1, 100),
          real("grip_min_n", e.grip_min_n, 0, 100),
          real("grip_max_n", e.grip_max_n, 0.01, 100),
          real("force_tolerance", e.force_tolerance, 0.01, 0.9),
          real("force_gain_mm_s_per_n", e.force_gain_mm_s_per_n, 1e-3, 1000),
          real("force_timeout_s", e.force_timeout_s, 0.01, 120),
          real("lift_mm", e.lift_mm, 5, 200),
          real("lift_speed_mm_s", e.lift_speed_mm_s, 1, 1000),
          real("hold_s", e.hold_s, 0, 120),
          real("manip_translation_mm", e.manip_translation_mm, 0, 50),
          real("manip_rotation_deg", e.manip_rotation_deg, 0, 90),
          real("manip_move_s", e.manip_move_s, 0.01, 10),
          real("manip_pause_s", e.manip_pause_s, 0, 10),
          real("tactile_preshape_radius_mm", e.tactile_preshape_radius_mm, 1, 300),
          real("tactile_close_speed_mm_s", e.tactile_close_speed_mm_s, 0.1, 500),
          real("tactile_further_mm", e.tactile_further_mm, 0, 50),
          choice("seed", e.seed, "auto|given"),
          choice("strategy", e.strategy, "vision|tactile")};
}

std::vector<Field> fields_of(SceneConfig& s) {
  return {choice("object", s.object, "*"),
          real("x_mm", s.x_mm, -200, 200),
          real("y_mm", s.y_mm, -200, 200),
          real("yaw_deg", s.yaw_deg, -3600, 3600),
          integer_f("camera_seed", s.camera_seed, 0, 2147483647),
          integer_f("noise_seed", s.noise_seed, 0, 2147483647)};
}

std::vector<Field> fields_of(DriverConfig& d) {
  return {choice("driver", d.driver, "*"),
          real("period_ms", d.period_ms, 0.1, 100),
          real("link_timeout_ms", d.link_timeout_ms, 1, 60000),
          real("degraded_window_ms", d.degraded_window_ms, 10, 60000),
          real("degraded_min_share", d.degraded_min_share, 0, 1),
          real("vision_timeout_ms", d.vision_timeout_ms, 10, 600000),
          real("force_limit_n", d.force_limit_n, 0.01, 1000),
          real("force_clamp_n", d.force_clamp_n, 0.01, 1000),
          real("joint_margin_deg", d.joint_margin_deg, 0, 20),
          choice("safe_state", d.safe_state, "hold|open"),
          real("safe_linger_ms", d.safe_linger_ms, 0, 10000),
          real("stall_threshold_ms", d.stall_threshold_ms, 0.01, 10000),
          real("max_packet_age_ms", d.max_packet_age_ms, 0, 10000),
          real("camera_timeout_ms", d.camera_timeout_ms, 1, 60000),
          boolean_f("sched_fifo", d.sched_fifo),
          boolean_f("require_realtime", d.require_realtime),
          integer_f("rt_priority", d.rt_priority, 1, 99),
          choice("log", d.log, "**"),
          real("joint_speed_max_rad_s", d.joint_speed_max_rad_s, 0.01, 1000),
          real("joint_accel_max_rad_s2", d.joint_accel_max_rad_s2, 0.1, 1e6),
          real("joint_jerk_max_rad_s3", d.joint_jerk_max_rad_s3, 1, 1e9),
          real("lift_min_mm", d.lift_min_mm, 0, 500),
          real("lift_max_mm", d.lift_max_mm, 0, 500),
          real("lift_speed_max_mm_s", d.lift_speed_max_mm_s, 0.1, 5000),
          real("lift_accel_max_mm_s2", d.lift_accel_max_mm_s2, 1, 1e6),
          real("joint_stop_tolerance_deg", d.joint_stop_tolerance_deg, 0, 90),
          real("joint_speed_stop_rad_s", d.joint_speed_stop_rad_s, 0.01, 1e4),
          real("max_state_age_ms", d.max_state_age_ms, 0.1, 60000),
          real("overrun_max_stall_ms", d.overrun_max_stall_ms, 0.1, 60000),
          real("overrun_window_ms", d.overrun_window_ms, 1, 600000),
          integer_f("overrun_max_late", d.overrun_max_late, 0, 63),
          integer_f("force_filter_n", d.force_filter_n, 1, 32),
          integer_f("force_filter_m", d.force_filter_m, 1, 32),
          real("tactile_negative_n", d.tactile_negative_n, -1000, 0),
          real("tactile_stuck_n", d.tactile_stuck_n, 0, 1000),
          real("press_error_deg", d.press_error_deg, 0.1, 180),
          real("tactile_stuck_ms", d.tactile_stuck_ms, 1, 600000),
          integer_f("send_fail_cycles", d.send_fail_cycles, 1, 1000000),
          real("holding_n", d.holding_n, 0, 1000),
          boolean_f("open_releases_object", d.open_releases_object),
          choice("safe_lift", d.safe_lift, "hold|lower"),
          real("safe_lower_speed_mm_s", d.safe_lower_speed_mm_s, 0.01, 1000),
          real("backoff_speed_rad_s", d.backoff_speed_rad_s, 0.001, 100),
          choice("key_file", d.key_file, "**"),
          boolean_f("insecure", d.insecure),
          real("handshake_timeout_ms", d.handshake_timeout_ms, 1, 600000)};
}

std::vector<Field> fields_of(RealismConfig& r) {
  return {choice("profile", r.profile, "ideal|realistic|harsh"),
          real("tip_compliance_mm_per_n", r.tip_compliance_mm_per_n, 0, 20),
          real("servo_lag_s", r.servo_lag_s, 0, 1),
          real("backlash_deg", r.backlash_deg, 0, 10),
          real("joint_noise_deg", r.joint_noise_deg, 0, 5),
          real("joint_quantum_deg", r.joint_quantum_deg, 0, 5),
          real("model_link_error", r.model_link_error, 0, 0.2),
          real("model_base_error_mm", r.model_base_error_mm, 0, 10),
          real("model_zero_error_deg", r.model_zero_error_deg, 0, 10),
          real("model_tip_radius_error_mm", r.model_tip_radius_error_mm, 0, 3),
          real("tactile_gain_error", r.tactile_gain_error, 0, 0.9),
          real("tactile_drift_n", r.tactile_drift_n, 0, 1),
          real("tactile_hysteresis_n", r.tactile_hysteresis_n, 0, 1),
          real("tactile_saturation_n", r.tactile_saturation_n, 0, 1000),
          real("tactile_dead_zone_n", r.tactile_dead_zone_n, 0, 1),
          real("tactile_noise_n", r.tactile_noise_n, 0, 1),
          real("tactile_frame_error_deg", r.tactile_frame_error_deg, 0, 45),
          real("object_mass_error", r.object_mass_error, 0, 0.9),
          real("object_height_min_mm", r.object_height_min_mm, 0, 1000),
          real("object_height_max_mm", r.object_height_max_mm, 0, 1000),
          real("table_friction_min", r.table_friction_min, 0, 5),
          real("table_friction_max", r.table_friction_max, 0, 5),
          real("fingertip_friction_min", r.fingertip_friction_min, 0, 5),
          real("fingertip_friction_max", r.fingertip_friction_max, 0, 5),
          real("com_offset", r.com_offset, 0, 0.4),
          boolean_f("link_collisions", r.link_collisions)};
}

template <class Section>
std::vector<Field> const_fields(const Section& s) {
  return fields_of(const_cast<Section&>(s));  // the fields are only read through this
}

Handler section_reader(std::vector<Field> fields) {
  return [fields](const toml::node& n, const std::string& k) {
    std::map<std::string, Handler> hs;
    for (const Field& f : fields) {
      hs[f.name] = [f](const toml::node& n2, const std::string& k2) {
        switch (f.kind) {
          case Field::kReal:
            *static_cast<double*>(f.ptr) = as_number(n2, k2);
            break;
          case Field::kOptReal:
            *static_cast<std::optional<double>*>(f.ptr) = as_number(n2, k2);
            break;
          case Field::kInt: {
            const long long v = as_int(n2, k2);
            if (v < -2147483647LL || v > 2147483647LL) fail(k2, "value out of range");
            *static_cast<int*>(f.ptr) = static_cast<int>(v);
            break;
          }
          case Field::kBool:
            *static_cast<bool*>(f.ptr) = as_bool(n2, k2);
            break;
          case Field::kStr:
            *static_cast<std::string*>(f.ptr) = as_string(n2, k2);
            break;
        }
      };
    }
    read_table(as_table(n, k), k, hs);
  };
}

Config parse_table(const toml::table& root, const std::string& profile_override = "") {
  Config c;
  auto num = [](double& dst) { return [&dst](const toml::node& n, const std::string& k) { dst = as_number(n, k); }; };
  auto integer = [](int& dst) {
    return [&dst](const toml::node& n, const std::string& k) {
      const long long v = as_int(n, k);
      if (v < -2147483647LL || v > 2147483647LL) fail(k, "value out of range");
      dst = static_cast<int>(v);
    };
  };
  auto str = [](std::string& dst) {
    return [&dst](const toml::node& n, const std::string& k) { dst = as_string(n, k); };
  };
  auto boolean = [](bool& dst) { return [&dst](const toml::node& n, const std::string& k) { dst = as_bool(n, k); }; };

  std::map<std::string, Handler> top;
  top["vision"] = [&](const toml::node& n, const std::string& k) {
    VisionConfig& v = c.vision;
    read_table(as_table(n, k), k,
               {{"flood_tolerance", integer(v.flood_tolerance)},
                {"flood_range", str(v.flood_range)},
                {"connectivity", integer(v.connectivity)},
                {"median_size", integer(v.median_size)},
                {"min_area_px", integer(v.min_area_px)},
                {"smoothing_sigma_px", num(v.smoothing_sigma_px)},
                {"band_px", num(v.band_px)},
                {"sample_spacing_px", num(v.sample_spacing_px)},
                {"normal_width_px", num(v.normal_width_px)},
                {"fill_holes", boolean(v.fill_holes)},
                {"seed_window_px", integer(v.seed_window_px)},
                {"edge_reach_px", integer(v.edge_reach_px)},
                {"working_size_px", integer(v.working_size_px)}});
  };
  top["hand"] = [&](const toml::node& n, const std::string& k) {
    HandConfig& h = c.hand;
    std::map<std::string, Handler> hh = {
        {"force_limit", num(h.force_limit)},
        {"range_scale", num(h.range_scale)},
        {"tip_radius_px", [&h](const toml::node& n2, const std::string& k2) { h.tip_radius_px = as_number(n2, k2); }}};
    for (std::size_t i = 0; i < 4; ++i) {
      FingerConfig& f = h.fingers[i];
      hh[kFingerNames[i]] = [&f](const toml::node& n2, const std::string& k2) {
        read_table(as_table(n2, k2), k2,
                   {{"start_px", [&f](const toml::node& n3, const std::string& k3) { f.start_px = as_point(n3, k3); }},
                    {"range_centre_px",
                     [&f](const toml::node& n3, const std::string& k3) { f.range_centre_px = as_point(n3, k3); }},
                    {"range_polygon_px",
                     [&f](const toml::node& n3, const std::string& k3) { f.range_polygon_px = as_polygon(n3, k3); }},
                    {"tip_radius_px",
                     [&f](const toml::node& n3, const std::string& k3) { f.tip_radius_px = as_number(n3, k3); }}});
      };
    }
    read_table(as_table(n, k), k, hh);
  };
  // A section's `preset` is applied first, whatever its place in the file; the section's
  // other keys then override it.
  auto preset_of = [](const toml::node& n, const std::string& k, auto apply) {
    if (const toml::table* t = n.as_table())
      if (const toml::node* p = t->get("preset")) apply(as_string(*p, k + ".preset"), k + ".preset");
  };
  top["quality"] = [&](const toml::node& n, const std::string& k) {
    preset_of(n, k,
              [&](const std::string& name, const std::string& key) { apply_quality_preset(c.quality, name, key); });
    read_table(as_table(n, k), k,
               {{"eps", num(c.quality.eps)},
                {"force_model", str(c.quality.force_model)},
                {"fingertip_fit", boolean(c.quality.fingertip_fit)},
                {"fingertip_fit_tolerance_px", num(c.quality.fingertip_fit_tolerance_px)},
                {"friction", num(c.quality.friction)},
                {"require_force_closure", boolean(c.quality.require_force_closure)},
                {"preset", [](const toml::node&, const std::string&) {}}});
  };
  top["ga"] = [&](const toml::node& n, const std::string& k) {
    GAConfig& g = c.ga;
    preset_of(n, k, [&](const std::string& name, const std::string& key) { apply_ga_preset(g, name, key); });
    read_table(as_table(n, k), k,
               {{"preset", [](const toml::node&, const std::string&) {}},
                {"islands", integer(g.islands)},
                {"migration_interval", integer(g.migration_interval)},
                {"polish_elites", integer(g.polish_elites)},
                {"elite_separation", num(g.elite_separation)},
                {"population", integer(g.population)},
                {"generations", integer(g.generations)},
                {"random_seed",
                 [&g](const toml::node& n2, const std::string& k2) {
                   const long long v = as_int(n2, k2);
                   if (v < 0) fail(k2, "expected a non-negative integer, got " + std::to_string(v));
                   g.random_seed = static_cast<unsigned long long>(v);
                 }},
                {"rate_replication", num(g.rate_replication)},
                {"rate_crossover", num(g.rate_crossover)},
                {"rate_mutation", num(g.rate_mutation)},
                {"rate_interpolation", num(g.rate_interpolation)},
                {"rate_extrapolation", num(g.rate_extrapolation)},
                {"mutation_sigma", num(g.mutation_sigma)},
                {"mutation_sigma_final", num(g.mutation_sigma_final)},
                {"extrapolation_beta", num(g.extrapolation_beta)},
                {"elitism", boolean(g.elitism)},
                {"polish", boolean(g.polish)},
                {"init", str(g.init)}});
  };
  top["exhaustive"] = [&](const toml::node& n, const std::string& k) {
    read_table(as_table(n, k), k, {{"samples", integer(c.exhaustive.samples)}});
  };
  top["trajectory"] = [&](const toml::node& n, const std::string& k) {
    TrajectoryConfig& t = c.trajectory;
    read_table(as_table(n, k), k,
               {{"approach_distance_px", num(t.approach_distance_px)},
                {"clearance_px", num(t.clearance_px)},
                {"points", integer(t.points)}});
  };
  top["simulation"] = section_reader(fields_of(c.simulation));
  top["camera"] = section_reader(fields_of(c.camera));
  top["execution"] = section_reader(fields_of(c.execution));
  top["scene"] = section_reader(fields_of(c.scene));
  top["driver"] = section_reader(fields_of(c.driver));
  top["realism"] = section_reader(fields_of(c.realism));
  // The realism profile comes first: the file's own keys (in any section) override it.
  std::string profile = c.realism.profile;
  if (const toml::node* r = root.get("realism"))
    if (const toml::table* rt = r->as_table())
      if (const toml::node* p = rt->get("profile")) profile = as_string(*p, "realism.profile");
  if (!profile_override.empty()) profile = profile_override;
  apply_profile(c, profile);
  read_table(root, "", top);
  if (!profile_override.empty()) c.realism.profile = profile_override;
  c.validate();
  return c;
}

void require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) fail(key, what);
}

std::string num_str(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// Coordinates and lengths in pixels are bounded: no camera image is larger, and beyond it
// the planner's arithmetic (grids, sample counts) would lose its meaning.
constexpr double kMaxPx = 1e7;

void check_point(const Vec2& p, const std::string& key) {
  require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxPx && std::abs(p.y()) <= kMaxPx, key,
          "expected finite coordinates within +-1e7 px, got [" + num_str(p.x()) + ", " + num_str(p.y()) + "]");
}

void validate_fields(const std::string& section, const std::vector<Field>& fields) {
  for (const Field& f : fields) {
    const std::string key = section + "." + f.name;
    auto check_range = [&](double v) {
      require(std::isfinite(v) && v >= f.lo && v <= f.hi, key,
              "expected a number from " + num_str(f.lo) + " to " + num_str(f.hi) + ", got " + num_str(v));
    };
    switch (f.kind) {
      case Field::kReal:
        check_range(*static_cast<const double*>(f.ptr));
        break;
      case Field::kOptReal:
        if (const auto& o = *static_cast<const std::optional<double>*>(f.ptr)) check_range(*o);
        break;
      case Field::kInt: {
        const int v = *static_cast<const int*>(f.ptr);
        require(v >= f.lo && v <= f.hi, key,
                "expected an integer from " + num_str(f.lo) + " to " + num_str(f.hi) + ", got " + std::to_string(v));
        break;
      }
      case Field::kBool:
        break;
      case Field::kStr: {
        const std::string& v = *static_cast<const std::string*>(f.ptr);
        if (std::string(f.choices) == "**") break;  // any text
        if (std::string(f.choices) == "*") {        // any non-empty text
          require(!v.empty(), key, "expected a non-empty string");
          break;
        }
        const std::string choices = std::string("|") + f.choices + "|";
        if (choices.find("|" + v + "|") == std::string::npos || v.empty())
          fail(key, "expected one of " + choices_display(f.choices) + ", got \"" + v + "\"");
        break;
      }
    }
  }
}

toml::table fields_to_toml(const std::vector<Field>& fields) {
  toml::table t;
  for (const Field& f : fields) {
    switch (f.kind) {
      case Field::kReal:
        t.insert(f.name, *static_cast<const double*>(f.ptr));
        break;
      case Field::kOptReal:
        if (const auto& o = *static_cast<const std::optional<double>*>(f.ptr)) t.insert(f.name, *o);
        break;
      case Field::kInt:
        t.insert(f.name, *static_cast<const int*>(f.ptr));
        break;
      case Field::kBool:
        t.insert(f.name, *static_cast<const bool*>(f.ptr));
        break;
      case Field::kStr:
        t.insert(f.name, *static_cast<const std::string*>(f.ptr));
        break;
    }
  }
  return t;
}

const Field& find_field(const std::vector<Field>& fields, const char* section, const std::string& name) {
  for (const Field& f : fields)
    if (name == f.name) return f;
  throw ConfigError(std::string(section) + "." + name + ": unknown key");
}

std::string value_type_name(const FieldValue& v) {
  switch (v.index()) {
    case 0:
      return "nothing";
    case 1:
      return "a boolean";
    case 2:
      return "an integer";
    case 3:
      return "a number";
    default:
      return "text";
  }
}

}  // namespace

std::string choices_display(const std::string& choices) {
  std::string list = choices;
  std::replace(list.begin(), list.end(), '|', '/');
  return list;
}

template <>
const char* section_name<SimulationConfig>() {
  return "simulation";
}
template <>
const char* section_name<CameraConfig>() {
  return "camera";
}
template <>
const char* section_name<ExecutionConfig>() {
  return "execution";
}
template <>
const char* section_name<SceneConfig>() {
  return "scene";
}
template <>
const char* section_name<DriverConfig>() {
  return "driver";
}
template <>
const char* section_name<RealismConfig>() {
  return "realism";
}

template <class Section>
std::vector<FieldInfo> section_fields() {
  Section s;
  std::vector<FieldInfo> out;
  for (const Field& f : fields_of(s)) {
    static constexpr FieldInfo::Kind kKinds[] = {FieldInfo::Real, FieldInfo::Integer, FieldInfo::Boolean,
                                                 FieldInfo::Text, FieldInfo::OptionalReal};
    out.push_back({kKinds[f.kind], f.name, f.lo, f.hi, f.choices});
  }
  return out;
}

template <class Section>
FieldValue get_field(const Section& s, const std::string& name) {
  const std::vector<Field> fields = const_fields(s);
  const Field& f = find_field(fields, section_name<Section>(), name);
  switch (f.kind) {
    case Field::kReal:
      return *static_cast<const double*>(f.ptr);
    case Field::kOptReal: {
      const auto& o = *static_cast<const std::optional<double>*>(f.ptr);
      return o ? FieldValue(*o) : FieldValue(std::monostate{});
    }
    case Field::kInt:
      return *static_cast<const int*>(f.ptr);
    case Field::kBool:
      return *static_cast<const bool*>(f.ptr);
    case Field::kStr:
      return *static_cast<const std::string*>(f.ptr);
  }
  return std::monostate{};
}

template <class Section>
void set_field(Section& s, const std::string& name, const FieldValue& v) {
  const std::string section = section_name<Section>();
  Section trial = s;  // written and checked on a copy: a rejected value changes nothing
  const std::vector<Field> fields = fields_of(trial);
  const Field& f = find_field(fields, section.c_str(), name);
  const std::string key = section + "." + name;
  auto wrong = [&](const char* expected) {
    fail(key, std::string("expected ") + expected + ", got " + value_type_name(v));
  };
  const double* d = std::get_if<double>(&v);
  const int* i = std::get_if<int>(&v);
  switch (f.kind) {
    case Field::kReal:
      if (!d && !i) wrong("a number");
      *static_cast<double*>(f.ptr) = d ? *d : *i;
      break;
    case Field::kOptReal:
      if (!d && !i && v.index() != 0) wrong("a number or None");
      if (v.index() == 0)
        static_cast<std::optional<double>*>(f.ptr)->reset();
      else
        *static_cast<std::optional<double>*>(f.ptr) = d ? *d : *i;
      break;
    case Field::kInt:
      if (!i) wrong("an integer");
      *static_cast<int*>(f.ptr) = *i;
      break;
    case Field::kBool:
      if (!std::holds_alternative<bool>(v)) wrong("true or false");
      *static_cast<bool*>(f.ptr) = std::get<bool>(v);
      break;
    case Field::kStr:
      if (!std::holds_alternative<std::string>(v)) wrong("a string");
      *static_cast<std::string*>(f.ptr) = std::get<std::string>(v);
      break;
  }
  validate_fields(section, {f});
  s = trial;
}

#define VGRASP_FIELD_ACCESS(S)                                    \
  template std::vector<FieldInfo> section_fields<S>();            \
  template FieldValue get_field<S>(const S&, const std::string&); \
  template void set_field<S>(S&, const std::string&, const FieldValue&);
VGRASP_FIELD_ACCESS(SimulationConfig)
VGRASP_FIELD_ACCESS(CameraConfig)
VGRASP_FIELD_ACCESS(ExecutionConfig)
VGRASP_FIELD_ACCESS(SceneConfig)
VGRASP_FIELD_ACCESS(DriverConfig)
VGRASP_FIELD_ACCESS(RealismConfig)
#undef VGRASP_FIELD_ACCESS

void apply_quality_preset(QualityConfig& q, const std::string& name, const std::string& key) {
  if (name == "default") {
    q = QualityConfig{};
  } else if (name == "paper") {
    q = QualityConfig{};
    q.require_force_closure = false;
  } else {
    fail(key, "expected \"default\" or \"paper\", got \"" + name + "\"");
  }
  q.preset = name;
}

void apply_ga_preset(GAConfig& g, const std::string& name, const std::string& key) {
  if (name == "default") {
    g = GAConfig{};
  } else if (name == "paper") {
    g = GAConfig{};
    g.islands = 1;
    g.polish_elites = 1;
  } else {
    fail(key, "expected \"default\" or \"paper\", got \"" + name + "\"");
  }
  g.preset = name;
}

void Config::validate() const {
  // Values set from C++ or Python bypass the TOML reader: every real number must be finite.
  const std::pair<const char*, double> reals[] = {
      {"vision.smoothing_sigma_px", vision.smoothing_sigma_px},
      {"vision.band_px", vision.band_px},
      {"vision.sample_spacing_px", vision.sample_spacing_px},
      {"vision.normal_width_px", vision.normal_width_px},
      {"hand.force_limit", hand.force_limit},
      {"hand.range_scale", hand.range_scale},
      {"hand.tip_radius_px", hand.tip_radius_px.value_or(1.0)},
      {"quality.eps", quality.eps},
      {"quality.fingertip_fit_tolerance_px", quality.fingertip_fit_tolerance_px},
      {"ga.rate_replication", ga.rate_replication},
      {"ga.rate_crossover", ga.rate_crossover},
      {"ga.rate_mutation", ga.rate_mutation},
      {"ga.rate_interpolation", ga.rate_interpolation},
      {"ga.rate_extrapolation", ga.rate_extrapolation},
      {"ga.mutation_sigma", ga.mutation_sigma},
      {"ga.mutation_sigma_final", ga.mutation_sigma_final},
      {"ga.extrapolation_beta", ga.extrapolation_beta},
      {"trajectory.approach_distance_px", trajectory.approach_distance_px},
      {"trajectory.clearance_px", trajectory.clearance_px},
  };
  for (const auto& [key, value] : reals)
    require(std::isfinite(value), key, "expected a finite number, got " + num_str(value));
  for (std::size_t i = 0; i < 4; ++i)
    if (hand.fingers[i].tip_radius_px)
      require(std::isfinite(*hand.fingers[i].tip_radius_px), std::string("hand.") + kFingerNames[i] + ".tip_radius_px",
              "expected a finite number, got " + num_str(*hand.fingers[i].tip_radius_px));
  require(ga.random_seed <= static_cast<unsigned long long>(std::numeric_limits<std::int64_t>::max()), "ga.random_seed",
          "expected at most 2^63 - 1 (a TOML integer), got " + std::to_string(ga.random_seed));
  const VisionConfig& v = vision;
  require(v.flood_tolerance >= 0 && v.flood_tolerance <= 255, "vision.flood_tolerance",
          "expected 0..255 grey levels, got " + std::to_string(v.flood_tolerance));
  require(v.flood_range == "fixed" || v.flood_range == "floating", "vision.flood_range",
          "expected \"fixed\" or \"floating\", got \"" + v.flood_range + "\"");
  require(v.connectivity == 4 || v.connectivity == 8, "vision.connectivity",
          "expected 4 or 8, got " + std::to_string(v.connectivity));
  require(v.median_size >= 1 && v.median_size % 2 == 1 && v.median_size <= 31, "vision.median_size",
          "expected an odd size from 1 to 31 px, got " + std::to_string(v.median_size));
  require(v.min_area_px >= 1, "vision.min_area_px", "expected at least 1 px, got " + std::to_string(v.min_area_px));
  require(v.smoothing_sigma_px >= 0 && v.smoothing_sigma_px <= 10, "vision.smoothing_sigma_px",
          "expected 0..10 px, got " + num_str(v.smoothing_sigma_px));
  require(v.band_px >= 1 && v.band_px <= 10, "vision.band_px", "expected 1..10 px, got " + num_str(v.band_px));
  require(v.sample_spacing_px >= 0.1 && v.sample_spacing_px <= 1000, "vision.sample_spacing_px",
          "expected 0.1..1000 px, got " + num_str(v.sample_spacing_px));
  require(v.normal_width_px > 0 && v.normal_width_px <= 200, "vision.normal_width_px",
          "expected more than 0 and at most 200 px, got " + num_str(v.normal_width_px));
  require(v.seed_window_px >= 1 && v.seed_window_px % 2 == 1 && v.seed_window_px <= 31, "vision.seed_window_px",
          "expected an odd size from 1 to 31 px, got " + std::to_string(v.seed_window_px));
  require(v.edge_reach_px >= 0 && v.edge_reach_px <= 20, "vision.edge_reach_px",
          "expected 0..20 px, got " + std::to_string(v.edge_reach_px));
  require(v.working_size_px == 0 || (v.working_size_px >= 160 && v.working_size_px <= 100000), "vision.working_size_px",
          "expected 0 (off) or 160..100000 px, got " + std::to_string(v.working_size_px));

  require(hand.force_limit > 0, "hand.force_limit", "expected a positive ratio, got " + num_str(hand.force_limit));
  require(hand.range_scale > 0 && hand.range_scale <= 100, "hand.range_scale",
          "expected a factor in (0, 100], got " + num_str(hand.range_scale));
  if (hand.tip_radius_px)
    require(*hand.tip_radius_px > 0 && *hand.tip_radius_px <= kMaxPx, "hand.tip_radius_px",
            "expected a radius in (0, 1e7] px, got " + num_str(*hand.tip_radius_px));
  for (std::size_t i = 0; i < 4; ++i) {
    const FingerConfig& f = hand.fingers[i];
    const std::string k = std::string("hand.") + kFingerNames[i];
    if (f.start_px) check_point(*f.start_px, k + ".start_px");
    if (f.range_centre_px) check_point(*f.range_centre_px, k + ".range_centre_px");
    if (f.range_polygon_px) {
      require(f.range_polygon_px->size() >= 3, k + ".range_polygon_px",
              "expected at least 3 points, got " + std::to_string(f.range_polygon_px->size()));
      for (const Vec2& p : *f.range_polygon_px) check_point(p, k + ".range_polygon_px");
      require(std::abs(signed_area(*f.range_polygon_px)) > 1e-9, k + ".range_polygon_px",
              "the polygon encloses no area");
    }
    if (f.tip_radius_px)
      require(*f.tip_radius_px > 0 && *f.tip_radius_px <= kMaxPx, k + ".tip_radius_px",
              "expected a radius in (0, 1e7] px, got " + num_str(*f.tip_radius_px));
  }

  require(quality.eps > 0, "quality.eps", "expected a positive constant, got " + num_str(quality.eps));
  require(quality.force_model == "paper" || quality.force_model == "relaxed", "quality.force_model",
          "expected \"paper\" or \"relaxed\", got \"" + quality.force_model + "\"");
  require(quality.fingertip_fit_tolerance_px >= 0, "quality.fingertip_fit_tolerance_px",
          "expected a non-negative distance, got " + num_str(quality.fingertip_fit_tolerance_px));

  require(static_cast<double>(ga.population) * (ga.generations + 1.0) <= 1e8, "ga.population",
          "population x (generations + 1) may be at most 1e8 evaluations, got " + std::to_string(ga.population) +
              " x " + std::to_string(ga.generations + 1));
  require(ga.population >= 2 && ga.population <= 1000000, "ga.population",
          "expected 2..1000000 individuals, got " + std::to_string(ga.population));
  require(ga.generations >= 0 && ga.generations <= 1000000, "ga.generations",
          "expected 0..1000000, got " + std::to_string(ga.generations));
  const double rates[] = {ga.rate_replication, ga.rate_crossover, ga.rate_mutation, ga.rate_interpolation,
                          ga.rate_extrapolation};
  const char* rate_keys[] = {"ga.rate_replication", "ga.rate_crossover", "ga.rate_mutation", "ga.rate_interpolation",
                             "ga.rate_extrapolation"};
  double total = 0;
  for (int i = 0; i < 5; ++i) {
    require(rates[i] >= 0, rate_keys[i], "expected a non-negative rate, got " + num_str(rates[i]));
    total += rates[i];
  }
  require(total > 0, "ga.rate_*", "at least one operator rate must be positive");
  require(ga.mutation_sigma > 0 && ga.mutation_sigma <= 1, "ga.mutation_sigma",
          "expected more than 0 and at most 1, got " + num_str(ga.mutation_sigma));
  require(ga.mutation_sigma_final > 0 && ga.mutation_sigma_final <= 1, "ga.mutation_sigma_final",
          "expected more than 0 and at most 1, got " + num_str(ga.mutation_sigma_final));
  require(ga.extrapolation_beta > 0, "ga.extrapolation_beta",
          "expected beta > 0, got " + num_str(ga.extrapolation_beta));
  require(quality.friction >= 0 && quality.friction <= 10, "quality.friction",
          "expected a friction coefficient in [0, 10], got " + num_str(quality.friction));
  require(ga.islands >= 1 && ga.islands <= ga.population / 2, "ga.islands",
          "expected 1 .. population / 2 islands (each of at least 2 individuals), got " + std::to_string(ga.islands));
  require(ga.migration_interval >= 1, "ga.migration_interval",
          "expected a positive number of generations, got " + std::to_string(ga.migration_interval));
  require(ga.polish_elites >= 1 && ga.polish_elites <= 64, "ga.polish_elites",
          "expected 1 .. 64 elites, got " + std::to_string(ga.polish_elites));
  require(ga.elite_separation >= 0 && ga.elite_separation <= 0.5, "ga.elite_separation",
          "expected a distance in s within [0, 0.5], got " + num_str(ga.elite_separation));
  require(ga.init == "range" || ga.init == "uniform", "ga.init",
          "expected \"range\" or \"uniform\", got \"" + ga.init + "\"");

  require(exhaustive.samples >= 4 && exhaustive.samples <= 512, "exhaustive.samples",
          "expected 4..512 samples per finger, got " + std::to_string(exhaustive.samples));

  require(trajectory.approach_distance_px > 0 && trajectory.approach_distance_px <= kMaxPx,
          "trajectory.approach_distance_px",
          "expected a positive distance up to 1e7 px, got " + num_str(trajectory.approach_distance_px));
  require(trajectory.clearance_px >= 0 && trajectory.clearance_px <= kMaxPx, "trajectory.clearance_px",
          "expected a non-negative distance up to 1e7 px, got " + num_str(trajectory.clearance_px));
  require(trajectory.points >= 8 && trajectory.points <= 100000, "trajectory.points",
          "expected 8..100000 points, got " + std::to_string(trajectory.points));
  validate_fields("simulation", const_fields(simulation));
  validate_fields("camera", const_fields(camera));
  validate_fields("execution", const_fields(execution));
  validate_fields("scene", const_fields(scene));
  validate_fields("driver", const_fields(driver));
  validate_fields("realism", const_fields(realism));
  {
    const RealismConfig& r = realism;
    require(r.object_height_min_mm <= r.object_height_max_mm, "realism.object_height_min_mm",
            "expected at most realism.object_height_max_mm (" + num_str(r.object_height_max_mm) + "), got " +
                num_str(r.object_height_min_mm));
    require(r.object_height_max_mm == 0 || r.object_height_min_mm >= 1, "realism.object_height_min_mm",
            "expected at least 1 mm when heights are drawn, got " + num_str(r.object_height_min_mm));
    require(r.table_friction_min <= r.table_friction_max, "realism.table_friction_min",
            "expected at most realism.table_friction_max (" + num_str(r.table_friction_max) + "), got " +
                num_str(r.table_friction_min));
    require(r.table_friction_max == 0 || r.table_friction_min > 0, "realism.table_friction_min",
            "expected more than 0 when frictions are drawn, got " + num_str(r.table_friction_min));
    require(r.fingertip_friction_min <= r.fingertip_friction_max, "realism.fingertip_friction_min",
            "expected at most realism.fingertip_friction_max (" + num_str(r.fingertip_friction_max) + "), got " +
                num_str(r.fingertip_friction_min));
    require(r.fingertip_friction_max == 0 || r.fingertip_friction_min > 0, "realism.fingertip_friction_min",
            "expected more than 0 when frictions are drawn, got " + num_str(r.fingertip_friction_min));
  }
  {
    // "sim" or udp://HOST:PORT with a port 1..65535 (the camera channel takes PORT+1).
    const std::string& d = driver.driver;
    bool ok = d == "sim";
    if (!ok && d.rfind("udp://", 0) == 0) {
      const auto colon = d.rfind(':');
      const std::string host = d.substr(6, colon == std::string::npos || colon < 6 ? 0 : colon - 6);
      const std::string port = colon == std::string::npos || colon < 6 ? "" : d.substr(colon + 1);
      ok = !host.empty() && !port.empty() && port.size() <= 5 &&
           port.find_first_not_of("0123456789") == std::string::npos && std::stoi(port) >= 1 &&
           std::stoi(port) <= 65534;
    }
    require(ok, "driver.driver", "expected \"sim\" or \"udp://HOST:PORT\" (PORT 1..65534), got \"" + d + "\"");
    require(driver.force_clamp_n <= driver.force_limit_n, "driver.force_clamp_n",
            "expected at most driver.force_limit_n (" + num_str(driver.force_limit_n) + "), got " +
                num_str(driver.force_clamp_n));
    require(driver.force_filter_n <= driver.force_filter_m, "driver.force_filter_n",
            "expected at most driver.force_filter_m (" + std::to_string(driver.force_filter_m) + "), got " +
                std::to_string(driver.force_filter_n));
    require(driver.lift_min_mm <= driver.lift_max_mm, "driver.lift_min_mm",
            "expected at most driver.lift_max_mm (" + num_str(driver.lift_max_mm) + "), got " +
                num_str(driver.lift_min_mm));
    require(
        execution.lift_mm <= driver.lift_max_mm, "driver.lift_max_mm",
        "expected at least execution.lift_mm (" + num_str(execution.lift_mm) + "), got " + num_str(driver.lift_max_mm));
    require(driver.link_timeout_ms >= driver.period_ms, "driver.link_timeout_ms",
            "expected at least one period (driver.period_ms = " + num_str(driver.period_ms) + "), got " +
                num_str(driver.link_timeout_ms));
    require(driver.degraded_window_ms >= 10 * driver.period_ms, "driver.degraded_window_ms",
            "expected at least 10 periods (driver.period_ms = " + num_str(driver.period_ms) + "), got " +
                num_str(driver.degraded_window_ms));
  }
  require(simulation.contact_timeconst_s >= 2 * simulation.timestep_s, "simulation.contact_timeconst_s",
          "expected at least twice simulation.timestep_s (MuJoCo's stability rule), got " +
              num_str(simulation.contact_timeconst_s));
  require(camera.distance_jitter_mm < 0.5 * camera.distance_mm, "camera.distance_jitter_mm",
          "expected less than half of camera.distance_mm, got " + num_str(camera.distance_jitter_mm));
  require(execution.frame_period_s >= simulation.timestep_s, "execution.frame_period_s",
          "expected at least simulation.timestep_s, got " + num_str(execution.frame_period_s));
}

Config Config::from_toml_string(const std::string& text, const std::string& source) {
  return from_toml_string(text, source, "");
}

Config Config::from_toml_file(const std::string& path) { return from_toml_file(path, ""); }

Config Config::from_toml_string(const std::string& text, const std::string& source, const std::string& profile) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << source << ":" << e.source().begin.line << ":" << e.source().begin.column << ": " << e.description();
    throw ConfigError(os.str());
  }
  return parse_table(root, profile);
}

Config Config::from_toml_file(const std::string& path, const std::string& profile) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open configuration file");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ConfigError(path + ": cannot read configuration file");
  return from_toml_string(ss.str(), path, profile);
}

toml::table config_table(const Config& c) {
  const auto& vision = c.vision;
  const auto& hand = c.hand;
  const auto& quality = c.quality;
  const auto& ga = c.ga;
  const auto& exhaustive = c.exhaustive;
  const auto& trajectory = c.trajectory;
  auto point = [](const Vec2& p) { return toml::array{p.x(), p.y()}; };
  toml::table root;
  root.insert("vision", toml::table{{"flood_tolerance", vision.flood_tolerance},
                                    {"flood_range", vision.flood_range},
                                    {"connectivity", vision.connectivity},
                                    {"median_size", vision.median_size},
                                    {"min_area_px", vision.min_area_px},
                                    {"smoothing_sigma_px", vision.smoothing_sigma_px},
                                    {"band_px", vision.band_px},
                                    {"sample_spacing_px", vision.sample_spacing_px},
                                    {"normal_width_px", vision.normal_width_px},
                                    {"fill_holes", vision.fill_holes},
                                    {"seed_window_px", vision.seed_window_px},
                                    {"edge_reach_px", vision.edge_reach_px},
                                    {"working_size_px", vision.working_size_px}});
  toml::table h{{"force_limit", hand.force_limit}, {"range_scale", hand.range_scale}};
  if (hand.tip_radius_px) h.insert("tip_radius_px", *hand.tip_radius_px);
  for (std::size_t i = 0; i < 4; ++i) {
    const FingerConfig& f = hand.fingers[i];
    toml::table ft;
    if (f.start_px) ft.insert("start_px", point(*f.start_px));
    if (f.range_centre_px) ft.insert("range_centre_px", point(*f.range_centre_px));
    if (f.range_polygon_px) {
      toml::array a;
      for (const Vec2& p : *f.range_polygon_px) a.push_back(point(p));
      ft.insert("range_polygon_px", a);
    }
    if (f.tip_radius_px) ft.insert("tip_radius_px", *f.tip_radius_px);
    if (!ft.empty()) h.insert(kFingerNames[i], ft);
  }
  root.insert("hand", h);
  root.insert("quality", toml::table{{"eps", quality.eps},
                                     {"force_model", quality.force_model},
                                     {"fingertip_fit", quality.fingertip_fit},
                                     {"fingertip_fit_tolerance_px", quality.fingertip_fit_tolerance_px},
                                     {"friction", quality.friction},
                                     {"require_force_closure", quality.require_force_closure},
                                     {"preset", quality.preset}});
  root.insert("ga", toml::table{{"population", ga.population},
                                {"generations", ga.generations},
                                {"random_seed", static_cast<int64_t>(ga.random_seed)},
                                {"rate_replication", ga.rate_replication},
                                {"rate_crossover", ga.rate_crossover},
                                {"rate_mutation", ga.rate_mutation},
                                {"rate_interpolation", ga.rate_interpolation},
                                {"rate_extrapolation", ga.rate_extrapolation},
                                {"mutation_sigma", ga.mutation_sigma},
                                {"mutation_sigma_final", ga.mutation_sigma_final},
                                {"extrapolation_beta", ga.extrapolation_beta},
                                {"elitism", ga.elitism},
                                {"polish", ga.polish},
                                {"init", ga.init},
                                {"islands", ga.islands},
                                {"migration_interval", ga.migration_interval},
                                {"polish_elites", ga.polish_elites},
                                {"elite_separation", ga.elite_separation},
                                {"preset", ga.preset}});
  root.insert("exhaustive", toml::table{{"samples", exhaustive.samples}});
  root.insert("trajectory", toml::table{{"approach_distance_px", trajectory.approach_distance_px},
                                        {"clearance_px", trajectory.clearance_px},
                                        {"points", trajectory.points}});
  root.insert("simulation", fields_to_toml(const_fields(c.simulation)));
  root.insert("camera", fields_to_toml(const_fields(c.camera)));
  root.insert("execution", fields_to_toml(const_fields(c.execution)));
  root.insert("scene", fields_to_toml(const_fields(c.scene)));
  root.insert("driver", fields_to_toml(const_fields(c.driver)));
  root.insert("realism", fields_to_toml(const_fields(c.realism)));
  return root;
}

std::string Config::to_toml() const {
  std::ostringstream os;
  os << config_table(*this);
  return os.str();
}

}  // namespace vgrasp
