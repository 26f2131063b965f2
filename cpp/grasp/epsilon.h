// Force closure beside Q: the planar Ferrari-Canny epsilon of a grasp with point contacts
// and Coulomb friction (the L1 measure). Each contact i, at p_i with inward normal n_i
// and tangent t_i, contributes the two edge forces of its friction cone,
// f = n_i +- mu t_i (unit normal component), as planar wrenches w = (f_x, f_y, tau / rho),
// tau = (p_i - c) x f about the centre of mass c, rho the largest distance from c to the
// contour. The grasp wrench space is the convex hull of these 2k wrenches (the normal
// forces summing to at most 1); epsilon is the radius of the largest ball about the
// origin inside it, 0 when the origin is not strictly inside (no force closure).
// Frictionless (mu = 0): one wrench per contact. Allocation-free, exact (enumerates the
// hull's supporting planes), about a microsecond for four contacts.
#pragma once

#include <array>
#include <cstddef>

#include "vision/contour.h"

namespace vgrasp {

/// epsilon of up to 4 contacts (n_contacts of them used); normals point into the object.
double ferrari_canny_epsilon(const Vec2* contacts, const Vec2* inward_normals, std::size_t n_contacts,
                             const Vec2& centre, double mu, double torque_scale);

/// Whether those contacts are force closure, i.e. ferrari_canny_epsilon(...) > 0, decided
/// without computing epsilon: the 28 planes through the origin and two wrenches instead
/// of the 56 through three, each left at the first wrench on either side. A few hundred
/// instructions; what the search's force-closure requirement calls.
bool is_force_closure(const Vec2* contacts, const Vec2* inward_normals, std::size_t n_contacts, const Vec2& centre,
                      double mu, double torque_scale);

inline double ferrari_canny_epsilon(const std::array<Vec2, 4>& contacts, const std::array<Vec2, 4>& inward_normals,
                                    const Vec2& centre, double mu, double torque_scale) {
  return ferrari_canny_epsilon(contacts.data(), inward_normals.data(), 4, centre, mu, torque_scale);
}

}  // namespace vgrasp
