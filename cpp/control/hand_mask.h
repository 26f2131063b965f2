// The hand in the image, as the controller knows it: where its fingers lie, from its own
// kinematic model, its joint readings and each finger's image Jacobian anchored at the
// finger's tracked LED. Used to keep finger silhouettes that touch the object's out of the
// segmented region (docs/camera.md, "Fingers touching the object"). Frame: image pixels.
#pragma once

#include <Eigen/Core>
#include <array>
#include <opencv2/core.hpp>

#include "core/geometry.h"
#include "hand/kinematics.h"

namespace vgrasp {

/// The finger's joint chain in the hand frame's (x, y), mm: the base, the two inner
/// flexion joints and the tip centre (the points FingerKinematics::forward walks through).
/// With `height_mm`, each point's height above the tip centre.
std::array<Vec2, 4> finger_chain_mm(const FingerGeometry& g, const JointVec& q,
                                    std::array<double, 4>* height_mm = nullptr);

/// The chain in the image: led_px + J (p - tip_mm) for each chain point p, where tip_mm is
/// the chain's last point (the fingertip the LED sits under). An affine map of the tip
/// plane: the links above it image a little off (perspective), which the mask's margin absorbs.
std::array<Vec2, 4> finger_chain_px(const std::array<Vec2, 4>& chain_mm, const Vec2& led_px, const Eigen::Matrix2d& J);

/// Paints each finger (its chain as a thick polyline, each segment of the larger radius
/// radius_px[f][k] of its two ends, round ends)
/// with `level` in the grey image, so a region grown from inside the object stops at the
/// fingers. With keep_at_most >= 0, pixels under the fingers at or below that grey level
/// are kept: where a finger reaches over the object (above it, so the object hides it
/// from the camera below) the darker object stays whole. Throws InputError for an empty or
/// non-grey image, a negative radius or a level outside 0..255. Points not finite are skipped.
void erase_fingers(cv::Mat& grey, const std::array<std::array<Vec2, 4>, 4>& chains_px,
                   const std::array<std::array<double, 4>, 4>& radius_px, int level = 255, int keep_at_most = -1);

}  // namespace vgrasp
