// Kinematics of the Utah/MIT-like hand: a thumb and three fingers, each a chain of four
// revolute joints (abduction, then three flexion joints), hanging from a palm held
// horizontally above the table. The fingertips work in one horizontal plane (the "tip
// plane", a fixed height above the table); in that plane each finger has forward and
// inverse kinematics and a range (centre and boundary) derived from its joint limits.
//
// Frames. World/table frame: millimetres, z up, z = 0 the table's top surface, x and y
// as the nominal camera under the table images them (x to the right, y down the image).
// Hand frame: the same axes, fixed to the palm; at the start of a trial it coincides with
// the world frame in x and y, and its z = 0 is the tip plane. The arm only lifts the hand,
// so x and y stay world x and y throughout.
//
// A finger in its own chain: the abduction joint q0 turns about the vertical axis through
// the finger's base point; the flexion joints q1, q2, q3 turn about horizontal axes
// perpendicular to the finger's heading (direction + q0). With q1 = q2 = q3 = 0 the finger
// points horizontally along its heading; positive flexion bends it down. In the finger's
// vertical plane, with r the horizontal distance along the heading and z the height:
//   r = L1 cos(a1) + L2 cos(a1+a2) + L3 cos(a1+a2+a3),  z = base_z - (L1 sin a1 + ...),
// with a_k the cumulative flexion angles. The fingertip centre is the end of link 3.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "core/geometry.h"

namespace vgrasp {

using JointVec = std::array<double, 4>;  ///< q0 abduction, q1..q3 flexion, radians

struct FingerGeometry {
  std::string name;
  Vec2 base_mm = Vec2::Zero();      ///< base joint's position in the hand frame (x, y)
  double heading_rad = 0.0;         ///< finger's horizontal direction at q0 = 0 (atan2 in x, y)
  std::array<double, 3> link_mm{};  ///< proximal, middle, distal (distal ends at the tip centre)
  JointVec q_min{}, q_max{};        ///< joint limits
  JointVec q_comfort{};             ///< posture preferred when resolving the redundancy
  Vec2 start_mm = Vec2::Zero();     ///< fingertip's start position in the tip plane
};

struct HandGeometry {
  std::array<FingerGeometry, 4> fingers;  ///< thumb, index, middle, ring
  double tip_radius_mm = 6.0;             ///< fingertip sphere
  double tip_plane_height_mm = 12.0;      ///< tip plane above the table
  double base_height_mm = 50.0;           ///< finger bases above the tip plane
};

/// The default hand (docs/hand.md gives its numbers and where they come from).
HandGeometry default_hand_geometry();

/// The tip-plane posture solver alone, without the range FingerKinematics derives and
/// validates: joints (within the limits, the redundancy resolved toward q_comfort) that put
/// the fingertip centre at p, or false. For a simulated plant, whose true geometry (the
/// model's plus its error) need not make a valid planning range -- a finger whose links
/// are a few per cent long may reach the point below its base -- but must still be posed.
bool solve_finger_posture(const FingerGeometry& g, double base_height_mm, const Vec2& p, JointVec& q) noexcept;

/// Forward kinematics of one finger (FingerKinematics::forward without the range).
Eigen::Vector3d finger_forward(const FingerGeometry& g, double base_height_mm, const JointVec& q) noexcept;

/// One finger's kinematics. Every method is bounded, allocation-free and noexcept after
/// construction, so it may run in the real-time cycle.
class FingerKinematics {
 public:
  FingerKinematics() = default;
  /// Throws InputError if the geometry is impossible (non-positive links, empty limits,
  /// the start or comfortable posture not reachable in the tip plane).
  FingerKinematics(const FingerGeometry& g, double base_height_mm);

  /// Fingertip centre in the hand frame (x, y in mm; z in mm above the tip plane).
  Eigen::Vector3d forward(const JointVec& q) const noexcept;

  /// Joints that put the fingertip centre at p (tip plane, hand frame), within the joint
  /// limits, the redundancy resolved toward q_comfort. Returns false (q untouched) when p
  /// is outside the finger's range.
  /// The distal joint stays flexed (q3 >= 0, one elbow branch over the whole range), so
  /// nearby targets give nearby joints; the straight finger at r_max is singular (joints
  /// move as the square root of the distance to it). Fixed iteration counts, ~5 us.
  bool inverse(const Vec2& p, JointVec& q) const noexcept;
  /// The same with the fingertip centre z_mm above the tip plane (below it for z_mm < 0):
  /// a height correction of a few millimetres (GraspExecutor's table reference). p must lie
  /// in the tip plane's range; false (q untouched) when the joints cannot reach it at z_mm.
  bool inverse(const Vec2& p, double z_mm, JointVec& q) const noexcept;

  /// The nearest point of the range to p (p itself when inside).
  Vec2 clamp_to_range(const Vec2& p) const noexcept;

  /// Signed distance from p to the range's boundary, mm: positive inside.
  double range_margin(const Vec2& p) const noexcept;

  /// Range centre d_i: the fingertip at the comfortable posture (tip plane).
  Vec2 range_centre() const noexcept { return centre_; }
  /// Range boundary in the tip plane (hand frame, mm), counter-clockwise as displayed.
  const Polygon& range_polygon() const noexcept { return polygon_; }
  /// The range shrunk by inset_mm on every side (the annular sector's inward offset: radii
  /// r_min + inset and r_max - inset, straight edges moved inward by inset), for a planner
  /// that must stay clear of the boundary by what the model may be wrong by. Allocates; not
  /// for the real-time cycle. Throws InputError when the inset range would not contain the
  /// range centre with room to spare (inset >= the centre's own margin) or inset < 0.
  Polygon range_polygon_inset(double inset_mm) const;
  const FingerGeometry& geometry() const noexcept { return g_; }
  /// The range's radii about the base: the horizontal reach in the tip plane (mm).
  double r_min() const noexcept { return r_min_; }
  double r_max() const noexcept { return r_max_; }

 private:
  Polygon sector_polygon(double inset) const;  ///< the range's sector, offset inward by inset (mm)

  FingerGeometry g_;
  double base_h_ = 0;
  Vec2 centre_ = Vec2::Zero();
  Polygon polygon_;
  // implementation-defined precomputed tables follow
  double r_min_ = 0, r_max_ = 0;  ///< reach along the heading in the tip plane (the sector's radii)
  double q0_mid_ = 0;             ///< middle of the abduction limits
  double phi_mid_ = 0;            ///< heading + q0_mid_: the sector's middle direction
  double half_span_ = 0;          ///< half the abduction span
};

/// The whole hand's kinematics.
class HandKinematics {
 public:
  explicit HandKinematics(const HandGeometry& g = default_hand_geometry());
  const FingerKinematics& finger(int i) const { return fingers_[static_cast<std::size_t>(i)]; }
  const HandGeometry& geometry() const { return g_; }

 private:
  HandGeometry g_;
  std::array<FingerKinematics, 4> fingers_;
};

}  // namespace vgrasp
