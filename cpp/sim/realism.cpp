#include "sim/realism.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"
#include "core/rng.h"

namespace vgrasp {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDriftRef_s = 10.0;  // realism.tactile_drift_n is the offset reached after this long

// Sum over the joints of (d tip / d q_k . u)^2 at the start posture, mm^2 / rad^2: the tip's
// compliance along u is this / kp (joint stiffness kp on every joint, the links rigid).
double closing_leverage_mm2(const FingerGeometry& g, double base_height_mm) {
  // The plant's true geometry: posed by the solver alone (its range need not be a valid
  // planning range, hand/kinematics.h).
  JointVec q{};
  if (!solve_finger_posture(g, base_height_mm, g.start_mm, q))
    throw Error("realism: the " + g.name + "'s start is out of its reach");
  const auto fwd = [&](const JointVec& j) { return finger_forward(g, base_height_mm, j); };
  const Eigen::Vector3d p0 = fwd(q);
  Eigen::Vector3d u(-p0.x(), -p0.y(), 0.0);
  if (u.norm() < 1e-9) u = Eigen::Vector3d(std::cos(g.heading_rad), std::sin(g.heading_rad), 0.0);
  u.normalize();
  double s = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const double h = 1e-6;
    JointVec qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const double d = (fwd(qp) - fwd(qm)).dot(u) / (2 * h);
    s += d * d;
  }
  return s;
}
}  // namespace

bool PlantRealism::ideal() const {
  bool zero = true;
  for (const JointVec& z : zero_offset_rad)
    for (double v : z) zero = zero && v == 0.0;
  for (double k : servo_kp) zero = zero && k == 0.0;
  return zero && servo_lag_s == 0 && backlash_rad == 0 && joint_noise_rad == 0 && joint_quantum_rad == 0 &&
         !link_collisions && !tactile_model && table_friction == 0 && com_offset_mm.isZero(0);
}

double tip_compliance_mm_per_n(const FingerGeometry& g, double base_height_mm, double kp) {
  // mm^2/rad^2 / (N m / rad) = mm^2 / (N m) = 1e-3 mm / N.
  return closing_leverage_mm2(g, base_height_mm) / kp * 1e-3;
}

WorldTruth draw_world_truth(const RealismConfig& r, const SimulationConfig& sim, const HandGeometry& model,
                            const ObjectPhysics& object, std::uint64_t seed) {
  // A stream of its own (the camera and the noise keep theirs), consumed in a fixed order
  // whatever the bounds, so that changing one bound changes only the values it governs.
  Rng rng(seed * 0xD1B54A32D192ED03ULL + 0x51A7E5ULL);
  auto pm = [&](double half) { return (2 * rng.uniform() - 1) * half; };
  WorldTruth t;
  t.profile = r.profile;
  t.hand = model;
  PlantRealism& p = t.plant;

  // Kinematic model error.
  for (std::size_t f = 0; f < 4; ++f) {
    FingerGeometry& g = t.hand.fingers[f];
    for (std::size_t k = 0; k < 3; ++k) {
      t.link_scale[f][k] = 1.0 + pm(r.model_link_error);
      g.link_mm[k] *= t.link_scale[f][k];
    }
    {
      // The comfortable posture keeps its tip on the tip plane (a kinematics invariant) and
      // its distal link's direction: the middle joint absorbs the changed lengths.
      JointVec& q = g.q_comfort;
      const double a3 = q[1] + q[2] + q[3];
      const double h = model.base_height_mm - g.link_mm[0] * std::sin(q[1]) - g.link_mm[2] * std::sin(a3);
      const double a2 = std::asin(std::clamp(h / g.link_mm[1], -1.0, 1.0));
      q[2] = std::clamp(a2 - q[1], g.q_min[2], g.q_max[2]);
      q[3] = std::clamp(a3 - q[1] - q[2], g.q_min[3], g.q_max[3]);
    }
    const double bx = pm(r.model_base_error_mm), by = pm(r.model_base_error_mm);
    t.base_offset_mm[f] = Vec2(bx, by);
    g.base_mm += t.base_offset_mm[f];
    for (std::size_t k = 0; k < 4; ++k) p.zero_offset_rad[f][k] = pm(r.model_zero_error_deg) * kDeg;
  }
  t.hand.tip_radius_mm = model.tip_radius_mm + pm(r.model_tip_radius_error_mm);
  t.tip_radius_mm = t.hand.tip_radius_mm;

  // Joint servos.
  p.servo_lag_s = r.servo_lag_s;
  p.backlash_rad = r.backlash_deg * kDeg;
  p.joint_noise_rad = r.joint_noise_deg * kDeg;
  p.joint_quantum_rad = r.joint_quantum_deg * kDeg;
  p.link_collisions = r.link_collisions;
  double compliance = 0;
  for (std::size_t f = 0; f < 4; ++f) {
    const FingerGeometry& g = t.hand.fingers[f];
    if (r.tip_compliance_mm_per_n > 0) {
      p.servo_kp[f] = closing_leverage_mm2(g, t.hand.base_height_mm) * 1e-3 / r.tip_compliance_mm_per_n;
      compliance = r.tip_compliance_mm_per_n;
    } else {
      compliance += 0.25 * tip_compliance_mm_per_n(g, t.hand.base_height_mm, sim.servo_kp);
    }
  }
  t.tip_compliance_mm_per_n = compliance;

  // Tactile sensors.
  p.tactile_model = r.tactile_gain_error > 0 || r.tactile_drift_n > 0 || r.tactile_hysteresis_n > 0 ||
                    r.tactile_saturation_n > 0 || r.tactile_dead_zone_n > 0 || r.tactile_noise_n > 0 ||
                    r.tactile_frame_error_deg > 0;
  for (std::size_t f = 0; f < 4; ++f) {
    p.tactile_gain[f] = 1.0 + pm(r.tactile_gain_error);
    p.tactile_drift_n_per_s[f] = pm(r.tactile_drift_n) / kDriftRef_s;
    p.tactile_tilt_rad[f] = rng.uniform() * r.tactile_frame_error_deg * kDeg;
    p.tactile_azimuth_rad[f] = 2 * kPi * rng.uniform();
  }
  p.tactile_hysteresis_n = r.tactile_hysteresis_n;
  p.tactile_saturation_n = r.tactile_saturation_n;
  p.tactile_dead_zone_n = r.tactile_dead_zone_n;
  p.tactile_noise_n = r.tactile_noise_n;

  // The object. Its height is drawn, its mass follows (same density) times the mass error.
  const double u_h = rng.uniform(), u_m = rng.uniform(), u_tf = rng.uniform(), u_ff = rng.uniform();
  const double u_ca = rng.uniform(), u_cr = rng.uniform();
  t.object_height_mm = r.object_height_max_mm > 0
                           ? r.object_height_min_mm + (r.object_height_max_mm - r.object_height_min_mm) * u_h
                           : object.height_mm;
  t.object_mass_g =
      object.mass_g * (t.object_height_mm / object.height_mm) * (1.0 + (2 * u_m - 1) * r.object_mass_error);
  t.table_friction = r.table_friction_max > 0
                         ? r.table_friction_min + (r.table_friction_max - r.table_friction_min) * u_tf
                         : sim.table_friction;
  p.table_friction = r.table_friction_max > 0 ? t.table_friction : 0.0;
  t.fingertip_friction = r.fingertip_friction_max > 0
                             ? r.fingertip_friction_min + (r.fingertip_friction_max - r.fingertip_friction_min) * u_ff
                             : object.friction;
  if (r.com_offset > 0 && object.outline_mm.size() >= 3) {
    // Up to com_offset x the diameter, in a random direction, kept well inside the convex
    // hull (the footprint it stands on): non-uniform density cannot move the centre of mass
    // outside the body's hull, and on its edge a resting object would tip by itself.
    double diameter = 0;
    for (const Vec2& a : object.outline_mm)
      for (const Vec2& b : object.outline_mm) diameter = std::max(diameter, (a - b).norm());
    Vec2 off = u_cr * r.com_offset * diameter * Vec2(std::cos(2 * kPi * u_ca), std::sin(2 * kPi * u_ca));
    // Support polygon: the hull of the outline.
    const Polygon hull = convex_hull(object.outline_mm);
    const double margin0 = point_in_polygon(hull, Vec2::Zero()) ? distance_to_polyline(hull, Vec2::Zero()) : 0.0;
    for (int i = 0; i < 20; ++i) {
      if (point_in_polygon(hull, off) && distance_to_polyline(hull, off) >= 0.5 * margin0) break;
      off *= 0.5;
    }
    p.com_offset_mm = off;
  }
  return t;
}

}  // namespace vgrasp
