// Realism profiles: see profiles.h. docs/configuration.md ([realism]) gives every value's
// source; a change here is a change of the documented world, not a tuning knob.
#include "core/profiles.h"

#include "core/config.h"
#include "core/errors.h"

namespace vgrasp {

RealismConfig realism_profile(const std::string& profile) {
  RealismConfig r;  // the struct's defaults are "realistic"
  r.profile = profile;
  if (profile == "ideal") {
    // Today's exact world: every error, lag, play and drawn bound is zero (0 = exact / the
    // object's own documented data).
    r.tip_compliance_mm_per_n = 0;
    r.servo_lag_s = 0;
    r.backlash_deg = 0;
    r.joint_noise_deg = 0;
    r.joint_quantum_deg = 0;
    r.model_link_error = 0;
    r.model_base_error_mm = 0;
    r.model_zero_error_deg = 0;
    r.model_tip_radius_error_mm = 0;
    r.tactile_gain_error = 0;
    r.tactile_drift_n = 0;
    r.tactile_hysteresis_n = 0;
    r.tactile_saturation_n = 0;
    r.tactile_dead_zone_n = 0;
    r.tactile_noise_n = 0;
    r.tactile_frame_error_deg = 0;
    r.object_mass_error = 0;
    r.object_height_min_mm = r.object_height_max_mm = 0;
    r.table_friction_min = r.table_friction_max = 0;
    r.fingertip_friction_min = r.fingertip_friction_max = 0;
    r.com_offset = 0;
    r.link_collisions = false;
  } else if (profile == "harsh") {
    r.tip_compliance_mm_per_n = 3.0;
    r.servo_lag_s = 0.06;
    r.backlash_deg = 1.0;
    r.joint_noise_deg = 0.1;
    r.joint_quantum_deg = 0.1;
    r.model_link_error = 0.05;
    r.model_base_error_mm = 4.0;
    r.model_zero_error_deg = 4.0;
    r.model_tip_radius_error_mm = 1.0;
    r.tactile_gain_error = 0.25;
    r.tactile_drift_n = 0.05;
    r.tactile_hysteresis_n = 0.05;
    r.tactile_saturation_n = 3.0;
    r.tactile_dead_zone_n = 0.04;
    r.tactile_noise_n = 0.02;
    r.tactile_frame_error_deg = 10.0;
    r.object_mass_error = 0.45;
    r.object_height_min_mm = 13.0;
    r.object_height_max_mm = 45.0;
    r.table_friction_min = 0.2;
    r.table_friction_max = 0.8;
    r.fingertip_friction_min = 0.3;
    r.fingertip_friction_max = 0.9;
    r.com_offset = 0.20;
    r.link_collisions = true;
  }
  return r;
}

void apply_profile(Config& c, const std::string& profile) {
  bool known = false;
  for (const char* p : kRealismProfiles) known = known || profile == p;
  if (!known)
    throw ConfigError("realism.profile: expected \"ideal\", \"realistic\" or \"harsh\", got \"" + profile + "\"");
  c.realism = realism_profile(profile);
  apply_camera_profile(c.camera, profile);
}

}  // namespace vgrasp
