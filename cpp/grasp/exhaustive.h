// The reference the GA is held against: an exhaustive search over N samples per finger
// (s = k / N), restricted to the samples inside that finger's range. Exact: a branch is
// skipped only when an upper bound on Q (g3 g4, since g1, g2, g5 <= 1) cannot beat the
// best found so far.
#pragma once

#include <array>

#include "grasp/quality.h"

namespace vgrasp {

struct ExhaustiveResult {
  GraspParams best_s{};
  double best_q = 0.0;
  int samples = 0;                  ///< N
  std::array<int, 4> candidates{};  ///< samples inside each finger's range
  long long combinations = 0;       ///< product of the candidates
  long long evaluations = 0;        ///< Q evaluated (the rest were bounded out)
  bool force_closure = false;       ///< best_s is force closure (tested only when required)
};

/// With `require_force_closure`, the best Q among the force-closure grasps (Q > 0 and
/// epsilon > 0 at the quality's friction), or, when there is none, the best Q of all.
ExhaustiveResult exhaustive_search(const GraspQuality& q, int samples, bool require_force_closure = false);

}  // namespace vgrasp
