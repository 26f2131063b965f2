// The scene's MJCF: the MuJoCo model text generated from the hand, the object and the
// configuration, in SI units (metres, kilograms, seconds), for the plant (sim/plant.h) to
// load. docs/simulation.md describes the scene and why its contact settings are what
// they are. The plant finds the model's parts by these names: the lift joint and servo
// "lift"; per finger F (0..3) and joint K (0..3) the hinge and its position servo "fF_qK";
// the fingertip geom "fF_tip" with its touch site and sensor "fF_touch"; the table geom
// "table"; the object body "object" whose first geoms are its convex pieces
// "object_piece0", "object_piece1", ...
//
// The same inputs give the same text, byte for byte (numbers in full precision and the C
// locale), so a trial's model is reproducible.
#pragma once

#include <string>
#include <vector>

#include "core/config.h"
#include "core/geometry.h"
#include "hand/kinematics.h"
#include "sim/plant.h"
#include "sim/realism.h"

namespace vgrasp {

namespace mjcf {
constexpr double kMm = 1e-3;           ///< metres per millimetre
constexpr double kG = 1e-3;            ///< kilograms per gram
constexpr double kLiftMax_mm = 500.0;  ///< the lift servo's control range is 0 .. this
}  // namespace mjcf

/// The scene's MJCF. `outline_local` is the object's outline and `pieces` its convex
/// pieces, both in the object's frame (the outline's centroid at the origin); `mp` its mass
/// properties in that frame. `real` adds the trial's plant errors (the ideal plant: none).
std::string build_mjcf(const HandGeometry& hand, const SceneObject& obj, const Polygon& outline_local,
                       const std::vector<Polygon>& pieces, const PrismMassProperties& mp, const SimulationConfig& cfg,
                       const PlantRealism& real);

}  // namespace vgrasp
