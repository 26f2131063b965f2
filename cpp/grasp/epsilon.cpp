#include "grasp/epsilon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "core/simd.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VGRASP_FC_AVX2 1
#include <immintrin.h>
#else
#define VGRASP_FC_AVX2 0
#endif

namespace vgrasp {

namespace {
struct W3 {
  double x, y, z;
};
inline W3 sub(const W3& a, const W3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline W3 cross(const W3& a, const W3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double dot(const W3& a, const W3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
// The 2k cone-edge wrenches (k with mu = 0) of the contacts; 0 when a contact has no
// usable normal or a coordinate is not finite.
void check_arguments(std::size_t k, double mu, double rho) {
  if (k > 4) throw InputError("epsilon: at most 4 contacts");
  if (!(mu >= 0.0) || !std::isfinite(mu)) throw InputError("epsilon: the friction coefficient must be finite and >= 0");
  if (!(rho > 0.0) || !std::isfinite(rho)) throw InputError("epsilon: the torque scale must be positive");
}

// Every contact has finite coordinates and a finite, non-zero normal.
bool usable_contacts(const Vec2* p, const Vec2* n, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i) {
    const double n2 = n[i].squaredNorm();
    if (!(n2 > 0.0) || !std::isfinite(n2) || !std::isfinite(p[i].x()) || !std::isfinite(p[i].y())) return false;
  }
  return true;
}

std::size_t contact_wrenches(const Vec2* p, const Vec2* n, std::size_t k, const Vec2& c, double mu, double rho, W3* w) {
  check_arguments(k, mu, rho);
  std::size_t m = 0;
  for (std::size_t i = 0; i < k; ++i) {
    const double len = n[i].norm();
    if (!(len > 0.0) || !std::isfinite(len) || !std::isfinite(p[i].x()) || !std::isfinite(p[i].y())) return 0;
    const Vec2 nn = n[i] / len, t(-nn.y(), nn.x());
    const Vec2 r = p[i] - c;
    const int edges = mu > 0.0 ? 2 : 1;
    for (int e = 0; e < edges; ++e) {
      const Vec2 f = edges == 1 ? nn : Vec2(nn + (e == 0 ? mu : -mu) * t);
      w[m++] = {f.x(), f.y(), (r.x() * f.y() - r.y() * f.x()) / rho};
    }
  }
  return m;
}

double wrench_scale(const W3* w, std::size_t m) {
  double scale = 0.0;
  for (std::size_t i = 0; i < m; ++i) scale = std::max(scale, std::sqrt(dot(w[i], w[i])));
  return scale;
}

// Whether the m wrenches positively span the wrench space (is_force_closure's last step):
// no plane through the origin and two linearly independent of them has all of them on one
// closed side. Tolerance as ferrari_canny_epsilon's side test (relative to a unit normal,
// without normalising it), so that the two agree away from 1e-12 of a boundary.
bool spans(const W3* w, std::size_t m, double scale) {
  const double tol = 1e-12 * scale;
  bool any = false;
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = a + 1; b < m; ++b) {
      const W3 nrm = cross(w[a], w[b]);
      const double len = std::sqrt(dot(nrm, nrm));
      if (len < 1e-12 * scale * scale) continue;  // parallel pair
      any = true;
      const double tol_len = tol * len;
      bool pos = false, neg = false;
      for (std::size_t j = 0; j < m && !(pos && neg); ++j) {
        const double s = dot(nrm, w[j]);
        pos = pos || s > tol_len;
        neg = neg || s < -tol_len;
      }
      if (!(pos && neg)) return false;  // every wrench on one closed side: no force closure
    }
  return any;
}

#if VGRASP_FC_AVX2
// spans() four planes at a time: wrench a with wrenches b = a + 1 .. a + 4, each plane's
// normal, length and side test per lane with spans()'s operations in its order (no fused
// multiply-add), so the answer is spans()'s. The wrenches by coordinate, padded with zero
// wrenches: a pair with one is parallel (a zero normal), skipped as spans() skips its
// parallel pairs, and a zero wrench lies on every plane.
__attribute__((target("avx2"))) bool spans_avx2(const W3* w, std::size_t m, double scale) {
  alignas(32) double wx[12] = {}, wy[12] = {}, wz[12] = {};
  for (std::size_t j = 0; j < m; ++j) wx[j] = w[j].x, wy[j] = w[j].y, wz[j] = w[j].z;
  const __m256d tol = _mm256_set1_pd(1e-12 * scale), parallel = _mm256_set1_pd(1e-12 * scale * scale);
  const __m256d sign = _mm256_set1_pd(-0.0);
  int any = 0;
  for (std::size_t a = 0; a + 1 < m; ++a) {
    const __m256d ax = _mm256_set1_pd(wx[a]), ay = _mm256_set1_pd(wy[a]), az = _mm256_set1_pd(wz[a]);
    for (std::size_t b = a + 1; b < m; b += 4) {
      const __m256d bx = _mm256_loadu_pd(wx + b), by = _mm256_loadu_pd(wy + b), bz = _mm256_loadu_pd(wz + b);
      const __m256d nx = _mm256_sub_pd(_mm256_mul_pd(ay, bz), _mm256_mul_pd(az, by));
      const __m256d ny = _mm256_sub_pd(_mm256_mul_pd(az, bx), _mm256_mul_pd(ax, bz));
      const __m256d nz = _mm256_sub_pd(_mm256_mul_pd(ax, by), _mm256_mul_pd(ay, bx));
      const __m256d len = _mm256_sqrt_pd(
          _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, nx), _mm256_mul_pd(ny, ny)), _mm256_mul_pd(nz, nz)));
      const __m256d valid = _mm256_cmp_pd(len, parallel, _CMP_NLT_UQ);  // !(len < 1e-12 scale^2)
      const __m256d tl = _mm256_mul_pd(tol, len), ntl = _mm256_xor_pd(tl, sign);
      __m256d pos = _mm256_setzero_pd(), neg = _mm256_setzero_pd();
      for (std::size_t j = 0; j < m; ++j) {
        const __m256d s = _mm256_add_pd(
            _mm256_add_pd(_mm256_mul_pd(nx, _mm256_set1_pd(wx[j])), _mm256_mul_pd(ny, _mm256_set1_pd(wy[j]))),
            _mm256_mul_pd(nz, _mm256_set1_pd(wz[j])));
        pos = _mm256_or_pd(pos, _mm256_cmp_pd(s, tl, _CMP_GT_OQ));
        neg = _mm256_or_pd(neg, _mm256_cmp_pd(s, ntl, _CMP_LT_OQ));
      }
      if (_mm256_movemask_pd(_mm256_andnot_pd(_mm256_and_pd(pos, neg), valid)) != 0) return false;
      any |= _mm256_movemask_pd(valid);
    }
  }
  return any != 0;
}
#endif
}  // namespace

bool is_force_closure(const Vec2* p, const Vec2* n, std::size_t k, const Vec2& c, double mu, double rho) {
  check_arguments(k, mu, rho);
  if (k < 2 || !usable_contacts(p, n, k)) return false;
  // Sufficient and cheap (Nguyen's two-finger condition): two contacts whose connecting
  // segment lies strictly inside both friction cones make a force-closure pair in the
  // plane, and more contacts only add wrenches. The margin keeps every case near a cone's
  // edge for the exact test below, so that both answers agree with epsilon's side test.
  if (mu > 0.0) {
    const double cos2 = 1.0 / (1.0 + mu * mu);  // cos^2 of the cone's half-angle
    const double margin = 1e-9;
    for (std::size_t a = 0; a < k; ++a)
      for (std::size_t b = a + 1; b < k; ++b) {
        const Vec2 d = p[b] - p[a];
        const double d2 = d.squaredNorm();
        if (!(d2 > 0.0)) continue;
        const double ca = d.dot(n[a]), cb = -d.dot(n[b]);
        if (ca <= 0.0 || cb <= 0.0) continue;
        const double need_a = (cos2 + margin) * d2 * n[a].squaredNorm();
        const double need_b = (cos2 + margin) * d2 * n[b].squaredNorm();
        if (ca * ca > need_a && cb * cb > need_b) return true;
      }
  }
  W3 w[8];
  const std::size_t m = contact_wrenches(p, n, k, c, mu, rho, w);
  if (m < 4) return false;
  // The origin is strictly inside the hull of the wrenches exactly when they positively
  // span the wrench space, i.e. when no plane through the origin has them all on one
  // closed side. If such a plane exists, one exists through two linearly independent
  // wrenches (an extreme ray of the cone of such planes' normals is orthogonal to two of
  // them; when the wrenches span less than the space, any two independent ones give its
  // normal), so the 28 planes through the origin and a pair decide it: spans(), or
  // spans_avx2() (the same answer, four planes at a time) where simd_path() allows.
  const double scale = wrench_scale(w, m);
#if VGRASP_FC_AVX2
  if (simd_path() != SimdPath::Scalar) return spans_avx2(w, m, scale);
#endif
  return spans(w, m, scale);
}

double ferrari_canny_epsilon(const Vec2* p, const Vec2* n, std::size_t k, const Vec2& c, double mu, double rho) {
  W3 w[8];
  const std::size_t m = contact_wrenches(p, n, k, c, mu, rho, w);
  if (m < 4) return 0.0;  // fewer than 4 wrenches cannot surround the origin in 3 dimensions
  // Every plane through three wrenches with all others on one side supports the hull; the
  // origin is strictly inside when it lies strictly inside every supporting plane, and
  // epsilon is then its least distance to them. Tolerance relative to the wrenches' size.
  const double scale = wrench_scale(w, m);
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
          if (s > tol)
            pos = true;
          else if (s < -tol)
            neg = true;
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
