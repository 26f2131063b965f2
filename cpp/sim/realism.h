// The realism of one simulated trial: the values drawn, from the trial's seed, within the
// [realism] bounds (core/config.h, docs/configuration.md): the plant's true hand (link
// lengths, bases, fingertip radius: the controller keeps its own nominal model), the
// joints' servo lag, play, reading noise, quantisation and zero offsets, the fingertips'
// compliance, the tactile sensors' errors, and the object's physical data. Everything here
// is the trial's truth: it reaches the plant and the trial's record, never the controller.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "core/config.h"
#include "core/geometry.h"
#include "hand/kinematics.h"

namespace vgrasp {

/// What the plant does differently from an exact hand (all zero: the ideal plant).
struct PlantRealism {
  double servo_lag_s = 0;                     ///< first-order time constant on every joint set-point
  double backlash_rad = 0;                    ///< play of every joint drive
  double joint_noise_rad = 0;                 ///< sigma on the readings
  double joint_quantum_rad = 0;               ///< reading resolution; 0: exact
  std::array<JointVec, 4> zero_offset_rad{};  ///< reading = true angle + offset; set-point likewise shifted
  std::array<double, 4> servo_kp{};           ///< N m / rad per finger; 0: SimulationConfig::servo_kp
  bool link_collisions = false;               ///< links, fingertips and palm collide with object, table, each other
  // tactile sensors (tactile_model false: MuJoCo's touch sensor plus simulation.touch_noise_n, as ever)
  bool tactile_model = false;
  std::array<double, 4> tactile_gain{1.0, 1.0, 1.0, 1.0};
  std::array<double, 4> tactile_drift_n_per_s{};
  std::array<double, 4> tactile_tilt_rad{};     ///< the sensor's normal off the true one
  std::array<double, 4> tactile_azimuth_rad{};  ///< ... toward this tangent direction
  double tactile_hysteresis_n = 0, tactile_saturation_n = 0, tactile_dead_zone_n = 0, tactile_noise_n = 0;
  double table_friction = 0;          ///< 0: SimulationConfig::table_friction
  Vec2 com_offset_mm = Vec2::Zero();  ///< centre of mass off the area centroid, object frame
  bool ideal() const;
};

/// One trial's drawn truth.
struct WorldTruth {
  std::string profile;
  HandGeometry hand;  ///< the plant's hand (the controller's is default_hand_geometry())
  PlantRealism plant;
  std::array<std::array<double, 3>, 4> link_scale{};  ///< plant / model link length
  std::array<Vec2, 4> base_offset_mm{};
  double tip_radius_mm = 0;
  double object_height_mm = 0, object_mass_g = 0, fingertip_friction = 0, table_friction = 0;
  double tip_compliance_mm_per_n = 0;  ///< as realised by servo_kp (0: the configured servo's)
};

/// The object's physical data before realism (its documented height, mass, friction).
struct ObjectPhysics {
  Polygon outline_mm;  ///< centred on its area centroid
  double height_mm = 25, mass_g = 40, friction = 0.8;
};

/// Draws a trial's truth from `seed`. `model` is the controller's hand. Deterministic.
WorldTruth draw_world_truth(const RealismConfig& r, const SimulationConfig& sim, const HandGeometry& model,
                            const ObjectPhysics& object, std::uint64_t seed);

/// The fingertip's compliance (mm per N) along its closing direction (horizontal, toward
/// the hand's centre) at the finger's start posture, for a servo of stiffness kp on every joint.
double tip_compliance_mm_per_n(const FingerGeometry& g, double base_height_mm, double kp);

}  // namespace vgrasp
