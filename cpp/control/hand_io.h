// What the grasp executor may touch of the world: the hand's servo electronics (joint
// set-points in, joint and tactile readings out), the arm's lift axis, the camera, and
// the passing of time. The simulation implements it in lockstep with the physics
// (sim/trial.h); a driver for real hardware implements the same calls.
#pragma once

#include <array>
#include <opencv2/core.hpp>
#include <optional>
#include <stdexcept>

#include "hand/kinematics.h"

namespace vgrasp {

/// Thrown by a HandIO call when the hand has gone to its safe state (a watchdog, a limit,
/// a signal) and the execution cannot go on; the executor ends the phase with it.
class HandStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HandIO {
 public:
  virtual ~HandIO() = default;
  /// The control period: every call to cycle() advances time by this much.
  virtual double period_s() const = 0;
  /// Sends the current set-points, lets one period pass, and refreshes the readings.
  virtual void cycle() = 0;
  virtual double time_s() const = 0;

  virtual void set_joint_targets(int finger, const JointVec& q) = 0;
  virtual void set_lift_mm(double mm) = 0;
  virtual JointVec joint_positions(int finger) const = 0;
  virtual std::array<double, 4> touch() const = 0;  ///< N

  /// A camera frame (CV_8UC1) taken now; nullopt when the camera delivered none.
  virtual std::optional<cv::Mat> capture() = 0;
};

}  // namespace vgrasp
