#include "grasp/epsilon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"

namespace vgrasp {

namespace {
struct W3 {
  double x, y, z;
};
inline W3 sub(const W3& a, const W3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline W3 cross(const W3& a, const W3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline double dot(const W3& a, const W3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
}  // namespace

double ferrari_canny_epsilon(const Vec2* p, const Vec2* n, std::size_t k, const Vec2& c, double mu, double rho) {
  if (k > 4) throw InputError("epsilon: at most 4 contacts");
  if (!(mu >= 0.0) || !std::isfinite(mu)) throw InputError("epsilon: the friction coefficient must be finite and >= 0");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw InputError("epsilon: the torque scale must be positive");
  W3 w[8];
  std::size_t m = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double len = n[i].norm();
    if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(p[i].x()) || !std::isfinite(p[i].y())) return 0.0;
    const Vec2 nn = n[i] / len, t(-nn.y(), nn.x());
    const Vec2 r = p[i] - c;
    const int edges = mu > 0.0 ? 2 : 1;
    for (int e = 0; e < edges; ++e) {
      const Vec2 f = edges == 1 ? nn : Vec2(nn + (e == 0 ? mu : -mu) * t);
      w[m++] = {f.x(), f.y(), (r.x() * f.y() - r.y() * f.x()) / rho};
    }
  }
  if (m < 4) return 0.0;  // fewer than 4 wrenches cannot surround the origin in 3 dimensions
  // Every plane through three wrenches with all others on one side supports the hull; the
  // origin is strictly inside when it lies strictly inside every supporting plane, and
  // epsilon is then its least distance to them. Tolerance relative to the wrenches' size.
  double scale = 0.0;
  for (std::size_t i = 0; i < m; ++i) scale = std::max(scale, std::sqrt(dot(w[i], w[i])));
  const double tol = 1e-12 * scale;
  double eps = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b)
      for (std::size_t d = b + 1; d < m; ++d) {
        W3 nrm = cross(sub(w[b], w[a]), sub(w[d], w[a]));
        const double len = std::sqrt(dot(nrm, nrm));
        if (len < 1e-12 * scale * scale) continue;  // collinear triple
        nrm = {nrm.x / len, nrm.y / len, nrm.z / len};
        const double off = dot(nrm, w[a]);
        bool pos = false, neg = false;
        for (std::size_t j = 0; j < m; ++j) {
          const double s = dot(nrm, w[j]) - off;
          if (s > tol) pos = true;
          else if (s < -tol) neg = true;
        }
        if (pos && neg) continue;  // not a supporting plane
        any = true;
        // Orient the plane so the hull lies on its non-positive side: the origin's slack is
        // then off (for an all-on-the-plane hull, both sides count, so eps ends at <= 0).
        if (!pos && !neg) {
          eps = std::min(eps, -std::abs(off));
        } else {
          eps = std::min(eps, pos ? -off : off);
        }
        if (eps <= 0.0) return 0.0;
      }
  return any && eps > 0.0 && std::isfinite(eps) ? eps : 0.0;
}

}  // namespace vgrasp
