// §5 grasp quality: Q = g1 g2 g3 g4 g5 over four contacts alpha(s_0..3), as docs/design-decisions.md
// reads the paper. Frame: image pixels. Parameters (contour, hand, config) are fixed at
// construction; evaluation allocates nothing and is safe to call from several threads.
#pragma once

#include <array>
#include <vector>

#include "core/config.h"
#include "core/simd.h"
#include "hand/hand_model.h"
#include "vision/contour.h"

namespace vgrasp {

using GraspParams = std::array<double, 4>;  ///< s_0..s_3 in [0, 1)

/// Everything about one grasp: Q, its five factors and the quantities behind them.
struct GraspEvaluation {
  GraspParams s{};
  double Q = 0;
  std::array<double, 5> g{};       ///< g1..g5
  std::array<double, 4> forces{};  ///< m_0 = 1, m_1, m_2, m_3 (0 where infeasible)
  bool forces_feasible = false;
  std::array<Vec2, 4> contacts{};  ///< p_i = alpha(s_i)
  std::array<Vec2, 4> inward_normals{};
  std::array<double, 4> cos_psi{};      ///< cos of the angle between F_i and the inward normal
  std::array<double, 4> range_ratio{};  ///< rho_i = |p_i - d_i| / r_i
  std::array<bool, 4> tip_fits{};       ///< the fingertip touching at p_i stays out of the object
  double epsilon = 0;                   ///< Ferrari-Canny epsilon at quality.friction (0: no force closure)
};

enum class ForceModel { Paper, Relaxed };

/// Solves the force magnitudes for unit directions u_i = v_i / |v_i| with m_0 = 1.
/// Paper model: m_2 = m_3, a 2x2 system. Relaxed: m_1..m_3 >= 0 minimising
/// sum (m_i - 1/2)^2 subject to sum m_i u_i = 0. Returns false when singular,
/// infeasible (a tension force) or over `limit`.
bool solve_forces(const std::array<Vec2, 4>& u, ForceModel model, double limit, std::array<double, 4>& m);

class GraspQuality {
 public:
  GraspQuality(Contour contour, Hand hand, const QualityConfig& cfg = {});

  /// Q alone, with early exits: the GA's fitness.
  double operator()(const GraspParams& s) const;
  /// Q with every component (no early exit), epsilon included.
  GraspEvaluation evaluate(const GraspParams& s) const;
  /// The search's objective. Without quality.require_force_closure it is Q itself. With it,
  /// Q for a force-closure grasp and kNonClosurePenalty * Q otherwise, so that the search
  /// still climbs through grasps that are not force closure toward those that are;
  /// `force_closure` (when given) receives whether the grasp is force closure (Q > 0 and
  /// epsilon > 0; false when the requirement is off and Q alone was computed).
  double fitness(const GraspParams& s, bool* force_closure = nullptr) const;
  /// fitness() of n grasps at once: f[i] = fitness(s[i], &fc) and force_closure[i] = fc,
  /// the same values to the bit, in the same order. On the processor's widest path
  /// (simd_path(): AVX-512, eight grasps at a time, then AVX2, four) Q is evaluated with the
  /// scalar path's arithmetic operation for operation (no fused multiply-add; exp per grasp
  /// from the same libm), so the results do not depend on the path taken. `force_closure`
  /// may be null.
  void fitness_batch(const GraspParams* s, std::size_t n, double* f, unsigned char* force_closure) const;
  /// Whether the grasp has Q > 0 and epsilon > 0.
  bool force_closure(const GraspParams& s) const;
  /// Ferrari-Canny epsilon of the contacts of s (quality.friction; torques over max_radius).
  double epsilon(const GraspParams& s) const;
  bool requires_force_closure() const { return require_fc_; }
  double friction() const { return mu_; }
  static constexpr double kNonClosurePenalty = 0.1;

  const Contour& contour() const { return contour_; }
  const Hand& hand() const { return hand_; }
  ForceModel force_model() const { return model_; }
  double eps() const { return eps_; }
  /// Whether finger i's fingertip, touching at contour sample k, stays out of the object.
  bool tip_fits(int finger, std::size_t k) const { return fits_[static_cast<std::size_t>(finger)][k] != 0; }
  /// Contour sample indices whose point lies inside finger i's range.
  const std::vector<int>& samples_in_range(int finger) const { return in_range_[static_cast<std::size_t>(finger)]; }
  /// The samples inside finger i's range where its fingertip fits: where a grasp can put
  /// that finger (the GA draws its first genes here). All in-range samples when none fits.
  const std::vector<int>& samples_to_start(int finger) const { return start_[static_cast<std::size_t>(finger)]; }

 private:
  struct Contacts {            // what the fast path keeps for the force-closure test
    std::array<Vec2, 4> p, n;  // contacts, outward normals (interpolated, not normalised)
    std::array<double, 4> m, cos_psi;
  };
  double q_fast(const GraspParams& s, Contacts* out) const;
  bool closure_of(const Contacts& c) const;
  Contour contour_;
  Hand hand_;
  ForceModel model_;
  double eps_;
  double mu_ = 0.5;
  double cone_cos_ = 1.0;  // cos of the friction cone's half angle, 1 / sqrt(1 + mu^2)
  bool require_fc_ = false;
  double L_, l_;
  std::array<std::vector<int>, 4> in_range_;
  std::array<std::vector<int>, 4> start_;               // in range and the fingertip fits (or in range, if none fits)
  std::array<std::vector<double>, 4> rho_;              // rho of each finger at each contour sample
  std::array<std::vector<unsigned char>, 4> fits_;      // fingertip fit of each finger at each sample (1 = fits)
  std::array<std::vector<unsigned char>, 4> seg_fits_;  // ... at both ends of segment k (samples k, k + 1)
  std::array<std::array<double, 4>, 4> touch2_{};       // (r_i + r_j)^2: closer contacts overlap
  // The batched path's tables: samples 0..n-1 then samples 0 and 1 again, so that k + 1
  // needs no wrap (and k = n, s * n rounding up to n, reads sample 0 as locate() makes it).
  std::vector<double> tp_;  // row k: x, y, nx, ny of sample k (point, outward normal)
  // finger f, segment k: [2 k] rho at sample k, [2 k + 1] rho at sample k + 1, both +inf
  // where the tip does not fit
  std::array<std::vector<double>, 4> trho_;
  double g3_num0_ = 0, g3_den_ = 1;  // 4 L and 4 (L - l) + eps, as q_fast computes them
};

}  // namespace vgrasp
