#include "grasp/exhaustive.h"

#include <algorithm>
#include <vector>

#include "core/errors.h"

namespace vgrasp {

ExhaustiveResult exhaustive_search(const GraspQuality& q, int samples, bool require_force_closure) {
  if (samples < 4 || samples > 512)
    throw InputError("exhaustive search: expected 4..512 samples per finger, got " + std::to_string(samples));
  ExhaustiveResult r;
  r.samples = samples;
  const Contour& c = q.contour();
  const double L = c.max_radius(), l = c.min_radius(), eps = q.eps();
  struct Cand {
    double s, v, rho;
  };
  std::array<std::vector<Cand>, 4> cand;
  std::array<double, 4> min_v{}, min_rho{};
  for (std::size_t f = 0; f < 4; ++f) {
    const FingerRange& range = q.hand().fingers[f].range;
    for (int k = 0; k < samples; ++k) {
      const double s = static_cast<double>(k) / samples;
      const Vec2 p = c.point_at(s);
      const double rho = range.ratio(p);
      if (rho < 1.0) cand[f].push_back({s, (p - c.centroid()).norm(), rho});
    }
    r.candidates[f] = static_cast<int>(cand[f].size());
    if (cand[f].empty()) return r;  // no grasp: a finger reaches no sample
    // Visit the most promising candidates first so the bound bites early.
    std::sort(cand[f].begin(), cand[f].end(), [](const Cand& a, const Cand& b) { return a.rho < b.rho; });
    min_v[f] =
        std::min_element(cand[f].begin(), cand[f].end(), [](const Cand& a, const Cand& b) { return a.v < b.v; })->v;
    min_rho[f] = cand[f].front().rho;
  }
  r.combinations = 1;
  for (auto& v : cand) r.combinations *= static_cast<long long>(v.size());

  // Upper bound on Q from partial sums of |v_i| and rho_i (the rest at their minima).
  const double den = 4.0 * (L - l) + eps;
  auto bound = [&](double sum_v, double sum_rho) {
    const double g3 = std::clamp((4.0 * L - sum_v + eps) / den, 0.0, 1.0);
    const double g4 = std::max(0.0, 1.0 - 0.25 * sum_rho);
    return g3 * g4;
  };
  const double rest3_v = min_v[3], rest3_r = min_rho[3];
  const double rest23_v = min_v[2] + min_v[3], rest23_r = min_rho[2] + min_rho[3];
  const double rest123_v = min_v[1] + rest23_v, rest123_r = min_rho[1] + rest23_r;
  GraspParams s, any_s{};
  double any_q = 0.0;
  for (const Cand& a : cand[0]) {
    if (bound(a.v + rest123_v, a.rho + rest123_r) <= r.best_q) continue;
    s[0] = a.s;
    for (const Cand& b : cand[1]) {
      const double v01 = a.v + b.v, r01 = a.rho + b.rho;
      if (bound(v01 + rest23_v, r01 + rest23_r) <= r.best_q) continue;
      s[1] = b.s;
      for (const Cand& cc : cand[2]) {
        const double v012 = v01 + cc.v, r012 = r01 + cc.rho;
        if (bound(v012 + rest3_v, r012 + rest3_r) <= r.best_q) continue;
        s[2] = cc.s;
        for (const Cand& d : cand[3]) {
          if (bound(v012 + d.v, r012 + d.rho) <= r.best_q) continue;
          s[3] = d.s;
          ++r.evaluations;
          const double Q = q(s);
          if (Q > r.best_q && (!require_force_closure || q.force_closure(s))) {
            r.best_q = Q;
            r.best_s = s;
            r.force_closure = require_force_closure;
          } else if (require_force_closure && !r.force_closure && Q > any_q) {
            // No force-closure grasp so far: the bound prunes nothing above 0 yet, so the
            // best Q of all is exact whenever no force-closure grasp exists.
            any_q = Q;
            any_s = s;
          }
        }
      }
    }
  }
  if (require_force_closure && !r.force_closure && any_q > 0.0) {
    r.best_q = any_q;
    r.best_s = any_s;
  }
  return r;
}

}  // namespace vgrasp
