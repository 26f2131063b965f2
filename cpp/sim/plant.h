// The physical plant, simulated with MuJoCo (Debian's libmujoco-dev, no renderer): the
// Utah/MIT-like hand of hand/kinematics.h on a vertical lift axis (the arm), joint
// position servos standing in for the hand's servo electronics, fingertip spheres with
// touch sensors (the tactile sensors), the table, gravity, and the object as a prism
// extruded from its outline (decomposed into convex pieces where it is not convex).
// The scene's MJCF is generated at run time. Stepping is deterministic: the same
// construction and the same commands give the same trajectory, bit for bit.
//
// Frames: world/table millimetres (z up, z = 0 the table top), see hand/kinematics.h.
// The controller may read only joint_positions() and touch(); everything under "truth"
// is for the camera simulation, the tests and the experiments' judgement of outcomes.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"
#include "hand/kinematics.h"
#include "sim/realism.h"

namespace vgrasp {

/// An object placed on the table.
struct SceneObject {
  Polygon outline_mm;  ///< simple polygon, any orientation; placed with its area centroid at position
  double height_mm = 25.0;
  double mass_g = 40.0;
  double friction = 0.8;            ///< against the fingertips
  Vec2 position_mm = Vec2::Zero();  ///< area centroid on the table (world x, y)
  double yaw_rad = 0.0;             ///< rotation about the vertical
};

/// Mass properties of a uniform prism extruded from `outline_mm` (any orientation) between
/// z = 0 and z = height_mm: the centre of mass in the outline's own frame (mm; z = height/2)
/// and the full inertia tensor about it, in kg m^2 (the SI value MuJoCo is given). Throws
/// InputError for a degenerate outline or a non-positive height or mass.
struct PrismMassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d centre_of_mass_mm = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();  ///< about the centre of mass, outline axes
};
PrismMassProperties prism_mass_properties(const Polygon& outline_mm, double height_mm, double mass_g);

struct ObjectSpec;  // sim/objects.h

/// One of the paper's objects placed on the table, with SimulationConfig's object overrides
/// (object_height_mm, object_mass_g, object_friction) applied where set.
SceneObject scene_object(const ObjectSpec& spec, const SimulationConfig& cfg, const Vec2& position_mm = Vec2::Zero(),
                         double yaw_rad = 0.0);

struct ObjectPose {
  Eigen::Vector3d position_mm = Eigen::Vector3d::Zero();   ///< the outline's centroid at the bottom face
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< object frame -> world
};

struct FingerChain;  // the finger links' truth, at the end of this file

class Plant {
 public:
  /// Builds and loads the scene; the fingers start at their start postures (IK of start_mm),
  /// the object rests on the table. Throws InputError (bad object) or Error (MuJoCo refused
  /// the generated model, with MuJoCo's message).
  /// `realism`: the trial's drawn plant errors (sim/realism.h); the default is the exact plant.
  Plant(const HandGeometry& hand, const SceneObject& object, const SimulationConfig& cfg, std::uint64_t noise_seed = 1,
        const PlantRealism& realism = PlantRealism{});
  ~Plant();
  Plant(const Plant&) = delete;
  Plant& operator=(const Plant&) = delete;

  /// One physics step (cfg.timestep_s). Allocation-free.
  void step() noexcept;
  double time_s() const noexcept;
  double timestep_s() const noexcept;
  /// MuJoCo met non-finite or huge accelerations, positions or velocities (and reset its
  /// state): the settings make the simulation unstable.
  bool unstable() const noexcept;

  // --- commands (what servo electronics accept) ---
  /// Joint set-points of one finger, clamped to its joint limits.
  void set_joint_targets(int finger, const JointVec& q) noexcept;
  /// Arm lift above its start height, mm (>= 0).
  void set_lift_mm(double mm) noexcept;

  // --- readings (what a real controller gets) ---
  JointVec joint_positions(int finger) const noexcept;
  double lift_mm() const noexcept;  ///< the lift axis reading
  /// Tactile readings, N, never negative: MuJoCo's touch sensors plus Gaussian noise, or
  /// under realism the sensor model (normal component through the sensor's own frame, dead
  /// zone, gain, hysteresis, saturation, drift, noise; docs/simulation.md).
  std::array<double, 4> touch() const noexcept;

  // --- truth (camera, tests, experiments) ---
  Eigen::Vector3d fingertip_world_mm(int finger) const noexcept;  ///< tip sphere centre
  ObjectPose object_pose() const noexcept;
  /// The object's bottom face (its outline) in world coordinates at the current pose.
  std::vector<Eigen::Vector3d> object_bottom_world() const;
  /// The object's top face likewise.
  std::vector<Eigen::Vector3d> object_top_world() const;
  /// Total normal force between each fingertip and the object, N (for tests).
  std::array<double, 4> contact_normal_force() const noexcept;
  /// The true joint angles (the readings under realism carry offsets, noise and quantisation).
  JointVec true_joint_positions(int finger) const noexcept;
  /// The object's lowest point above the table, mm (its 2 n corners), and the tilt of its
  /// plane out of the horizontal, degrees (a turn about the vertical does not count).
  double object_lowest_mm() const noexcept;
  double object_tilt_deg() const noexcept;
  /// Which fingertips touch the object (a MuJoCo contact between tip and object), and
  /// whether the object touches the table.
  std::array<bool, 4> tips_touching_object() const noexcept;
  bool object_on_table() const noexcept;
  /// Mean position of the contacts between fingertip `finger` and the object, world mm (NaN: none).
  Eigen::Vector3d tip_object_contact_mm(int finger) const noexcept;
  /// An external force (N, world axes) on the fingertip's centre from now on (tests: compliance).
  void apply_tip_force(int finger, const Eigen::Vector3d& force_n) noexcept;
  const PlantRealism& realism() const noexcept;
  const std::string& mjcf() const noexcept { return mjcf_; }
  const HandGeometry& hand() const noexcept { return hand_; }
  /// The finger's links as capsules (truth, for the camera), read from the model's geoms.
  FingerChain finger_chain_world_mm(int finger) const noexcept;
  const SceneObject& object() const noexcept { return object_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  HandGeometry hand_;
  SceneObject object_;
  std::string mjcf_;
};

/// A finger's links as the camera sees them (truth): points[k] to points[k + 1] is link
/// k + 1 (proximal, middle, distal; points[3] is the tip sphere's centre), world mm, each a
/// capsule of radius_mm. NaN points when the finger or the model's link geoms are missing.
struct FingerChain {
  std::array<Eigen::Vector3d, 4> points{};
  double radius_mm = 0.0;
};

}  // namespace vgrasp
