#include "grasp/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "grasp/epsilon.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VGRASP_Q_AVX2 1
#include <immintrin.h>
#else
#define VGRASP_Q_AVX2 0
#endif

namespace vgrasp {

namespace {

// For each finger and contour sample: does the fingertip (radius r), touching at the
// sample, i.e. centred at q = P_k + r N_k, stay out of the object? It does when no contour
// sample lies closer to q than r - tolerance (samples are ~1 px apart, so the distance to
// the nearest sample exceeds the distance to the outline by ~0.01 px at these radii; and
// since P_k itself is at r, q cannot be inside the object without some sample being
// closer). Nearby samples are found through a uniform grid of cell size r_max.
void compute_fingertip_fit(const Contour& c, const Hand& hand, const QualityConfig& cfg,
                           std::array<std::vector<unsigned char>, 4>& fits) {
  const std::size_t n = c.size();
  for (auto& f : fits) f.assign(n, 1);
  if (!cfg.fingertip_fit) return;
  const std::vector<Vec2>& P = c.points();
  double rmax = 0;
  for (const Finger& f : hand.fingers) rmax = std::max(rmax, f.tip_radius);
  const Box box = bounding_box(P);
  const double x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  // Cells of at least the largest radius (so a query looks at 3 x 3 cells), coarser when the
  // outline is large next to the fingertips, so the grid stays within 2000 x 2000 cells.
  const double cell = std::max({rmax, (x1 - x0) / 2000.0, (y1 - y0) / 2000.0, 1e-6});
  const long gw = static_cast<long>((x1 - x0) / cell) + 1, gh = static_cast<long>((y1 - y0) / cell) + 1;
  std::vector<int> head(static_cast<std::size_t>(gw * gh), -1), next(n, -1);
  auto cell_of = [&](double x, double y, long& cx, long& cy) {
    cx = static_cast<long>(std::floor((x - x0) / cell));
    cy = static_cast<long>(std::floor((y - y0) / cell));
  };
  for (std::size_t k = 0; k < n; ++k) {
    long cx, cy;
    cell_of(P[k].x(), P[k].y(), cx, cy);
    const std::size_t h = static_cast<std::size_t>(cy * gw + cx);
    next[k] = head[h];
    head[h] = static_cast<int>(k);
  }
  for (std::size_t f = 0; f < 4; ++f) {
    const double r = hand.fingers[f].tip_radius;
    // Fingers with the same fingertip (the usual hand) share the test: copy an earlier one's.
    std::size_t same = 0;
    while (same < f && hand.fingers[same].tip_radius != r) ++same;
    if (same < f) {
      fits[f] = fits[same];
      continue;
    }
    const double need = std::max(0.0, r - cfg.fingertip_fit_tolerance_px);
    const double need2 = need * need;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 q = P[k] + r * c.normals()[k];
      long cx, cy;
      cell_of(q.x(), q.y(), cx, cy);
      bool ok = true;
      for (long yy = std::max(0L, cy - 1); ok && yy <= std::min(gh - 1, cy + 1); ++yy)
        for (long xx = std::max(0L, cx - 1); ok && xx <= std::min(gw - 1, cx + 1); ++xx)
          for (int j = head[static_cast<std::size_t>(yy * gw + xx)]; j >= 0; j = next[static_cast<std::size_t>(j)])
            if ((P[static_cast<std::size_t>(j)] - q).squaredNorm() < need2) {
              ok = false;
              break;
            }
      fits[f][k] = ok ? 1 : 0;
    }
  }
}

}  // namespace

bool solve_forces(const std::array<Vec2, 4>& u, ForceModel model, double limit, std::array<double, 4>& m) {
  m = {1.0, 0.0, 0.0, 0.0};
  if (model == ForceModel::Paper) {
    // m1 u1 + m2 (u2 + u3) = -u0
    const double a = u[1].x(), b = u[2].x() + u[3].x();
    const double c = u[1].y(), d = u[2].y() + u[3].y();
    const double det = a * d - b * c;
    if (std::abs(det) < 1e-12) return false;
    const double rx = -u[0].x(), ry = -u[0].y();
    const double m1 = (rx * d - b * ry) / det;
    const double m2 = (a * ry - c * rx) / det;
    if (!(m1 >= 0.0 && m2 >= 0.0 && m1 <= limit && m2 <= limit)) return false;
    m = {1.0, m1, m2, m2};
    return true;
  }
  // Relaxed: w = m - 1/2 on fingers 1..3; A w = b with A = [u1 u2 u3], b = -u0 - A 1/2.
  // Minimum-norm w_p = A^T (A A^T)^-1 b; the solutions are w_p + t k with k spanning
  // the null space (k perpendicular to w_p), so the objective |w_p|^2 + t^2 |k|^2 is
  // least at the t nearest 0 that keeps every m_i within [0, limit].
  double s00 = 0, s01 = 0, s11 = 0;
  for (int i = 1; i < 4; ++i) {
    s00 += u[i].x() * u[i].x();
    s01 += u[i].x() * u[i].y();
    s11 += u[i].y() * u[i].y();
  }
  const double det = s00 * s11 - s01 * s01;
  if (std::abs(det) < 1e-12) return false;
  const Vec2 b = -u[0] - 0.5 * (u[1] + u[2] + u[3]);
  const double y0 = (s11 * b.x() - s01 * b.y()) / det;
  const double y1 = (s00 * b.y() - s01 * b.x()) / det;
  double wp[3], k[3];
  for (int i = 0; i < 3; ++i) wp[i] = u[i + 1].x() * y0 + u[i + 1].y() * y1;
  k[0] = u[2].x() * u[3].y() - u[3].x() * u[2].y();
  k[1] = u[3].x() * u[1].y() - u[1].x() * u[3].y();
  k[2] = u[1].x() * u[2].y() - u[2].x() * u[1].y();
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const double mp = 0.5 + wp[i];
    if (std::abs(k[i]) < 1e-15) {
      if (mp < 0.0 || mp > limit) return false;
      continue;
    }
    double t0 = (0.0 - mp) / k[i], t1 = (limit - mp) / k[i];
    if (t0 > t1) std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (lo > hi) return false;
  const double t = std::clamp(0.0, lo, hi);
  for (int i = 0; i < 3; ++i) m[static_cast<std::size_t>(i + 1)] = std::max(0.0, 0.5 + wp[i] + t * k[i]);
  return true;
}

GraspQuality::GraspQuality(Contour contour, Hand hand, const QualityConfig& cfg)
    : contour_(std::move(contour)),
      hand_(std::move(hand)),
      eps_(cfg.eps),
      mu_(cfg.friction),
      cone_cos_(1.0 / std::sqrt(1.0 + cfg.friction * cfg.friction)),
      require_fc_(cfg.require_force_closure) {
  if (contour_.size() < 3) throw InputError("grasp quality: the contour has fewer than 3 samples");
  if (!(mu_ >= 0.0) || !std::isfinite(mu_)) throw ConfigError("quality.friction: expected a finite coefficient >= 0");
  if (cfg.force_model == "paper")
    model_ = ForceModel::Paper;
  else if (cfg.force_model == "relaxed")
    model_ = ForceModel::Relaxed;
  else
    throw ConfigError("quality.force_model: expected \"paper\" or \"relaxed\", got \"" + cfg.force_model + "\"");
  compute_fingertip_fit(contour_, hand_, cfg, fits_);
  // The per-evaluation tests that depend on one finger and one segment alone, tabulated:
  // the fingertip fits at both ends of segment k (samples k and k + 1), and the squared
  // distance two fingertips need.
  const std::size_t n = contour_.size();
  for (std::size_t f = 0; f < 4; ++f) {
    seg_fits_[f].resize(n);
    for (std::size_t k = 0; k < n; ++k) seg_fits_[f][k] = fits_[f][k] && fits_[f][k + 1 == n ? 0 : k + 1];
    for (std::size_t j = 0; j < 4; ++j) {
      const double rr = hand_.fingers[f].tip_radius + hand_.fingers[j].tip_radius;
      touch2_[f][j] = rr * rr;
    }
  }
  L_ = contour_.max_radius();
  l_ = contour_.min_radius();
  for (int f = 0; f < 4; ++f) {
    const FingerRange& r = hand_.fingers[static_cast<std::size_t>(f)].range;
    std::vector<double>& rho = rho_[static_cast<std::size_t>(f)];
    rho.resize(contour_.size());
    for (std::size_t k = 0; k < contour_.size(); ++k) {
      rho[k] = r.ratio(contour_.points()[k]);
      if (rho[k] < 1.0) in_range_[static_cast<std::size_t>(f)].push_back(static_cast<int>(k));
    }
    std::vector<int>& start = start_[static_cast<std::size_t>(f)];
    for (int k : in_range_[static_cast<std::size_t>(f)])
      if (fits_[static_cast<std::size_t>(f)][static_cast<std::size_t>(k)]) start.push_back(k);
    if (start.empty()) start = in_range_[static_cast<std::size_t>(f)];
  }
  // The batched path's tables, padded (sample n is sample 0, n + 1 is sample 1).
  auto padded = [n](auto& out, auto at) {
    out.resize(n + 2);
    for (std::size_t k = 0; k < n + 2; ++k) out[k] = at(k < n ? k : k - n);
  };
  tp_.resize(4 * (n + 2));
  for (std::size_t k = 0; k < n + 2; ++k) {
    const std::size_t j = k < n ? k : k - n;
    tp_[4 * k] = contour_.points()[j].x();
    tp_[4 * k + 1] = contour_.points()[j].y();
    tp_[4 * k + 2] = contour_.normals()[j].x();
    tp_[4 * k + 3] = contour_.normals()[j].y();
  }
  const double no_fit = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < 4; ++f) {
    std::vector<double> at_k, at_k1;
    padded(at_k, [&](std::size_t k) { return seg_fits_[f][k] ? rho_[f][k] : no_fit; });
    padded(at_k1, [&](std::size_t k) { return seg_fits_[f][k] ? rho_[f][k + 1 == n ? 0 : k + 1] : no_fit; });
    trho_[f].resize(2 * (n + 2));
    for (std::size_t k = 0; k < n + 2; ++k) trho_[f][2 * k] = at_k[k], trho_[f][2 * k + 1] = at_k1[k];
  }
  g3_num0_ = 4.0 * L_;
  g3_den_ = 4.0 * (L_ - l_) + eps_;
}

double GraspQuality::operator()(const GraspParams& s) const { return q_fast(s, nullptr); }

double GraspQuality::q_fast(const GraspParams& s, Contacts* out) const {
  for (double x : s)
    if (!std::isfinite(x)) return 0.0;
  const std::vector<Vec2>& P = contour_.points();
  const std::vector<Vec2>& Nrm = contour_.normals();
  std::size_t k[4], k1[4];
  double t[4];
  for (std::size_t i = 0; i < 4; ++i) contour_.locate(s[i], k[i], k1[i], t[i]);
  // g5 (tabulated part): each fingertip must fit where it touches, i.e. at both ends of its segment.
  for (std::size_t i = 0; i < 4; ++i)
    if (!seg_fits_[i][k[i]]) return 0.0;
  // g4: every contact inside its finger's range.
  double g4 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double rho = (1.0 - t[i]) * rho_[i][k[i]] + t[i] * rho_[i][k1[i]];
    if (!(rho < 1.0)) return 0.0;
    g4 += 1.0 - rho;
  }
  g4 *= 0.25;
  // g5: fingertips must not overlap.
  std::array<Vec2, 4> p;
  for (std::size_t i = 0; i < 4; ++i) p[i] = (1.0 - t[i]) * P[k[i]] + t[i] * P[k1[i]];
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if ((p[i] - p[j]).squaredNorm() < touch2_[i][j]) return 0.0;
  // g1: forces toward the centre of mass in equilibrium.
  std::array<Vec2, 4> u;
  double sum_v = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 v = p[i] - contour_.centroid();
    const double len = v.norm();
    if (len < 1e-12) return 0.0;
    u[i] = v / len;
    sum_v += len;
  }
  std::array<double, 4> m;
  if (!solve_forces(u, model_, hand_.force_limit, m)) return 0.0;
  // g2: worst ratio of normal to total force (normal interpolated between samples).
  double g2 = 1.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 n = (1.0 - t[i]) * Nrm[k[i]] + t[i] * Nrm[k1[i]];
    const double len = n.norm();
    const double c = len > 0 ? u[i].dot(n) / len : u[i].dot(Nrm[k[i]]);
    g2 = std::min(g2, c);
    if (out) {
      out->p[i] = p[i];
      out->n[i] = len > 0 ? n : Nrm[k[i]];
      out->cos_psi[i] = c;
    }
  }
  if (g2 <= 0.0) return 0.0;
  if (out) out->m = m;
  const double g1 = std::exp(-(std::abs(m[1] - 0.5) + std::abs(m[2] - 0.5) + std::abs(m[3] - 0.5)));
  // g3: contacts near the centre of mass.
  const double g3 = std::clamp((4.0 * L_ - sum_v + eps_) / (4.0 * (L_ - l_) + eps_), 0.0, 1.0);
  return g1 * g2 * g3 * g4;
}

#if VGRASP_Q_AVX2
namespace {
#define VGRASP_AVX2_INLINE __attribute__((target("avx2"), always_inline)) inline
// Rows r0..r3 of four quantities each -> out[c] = (r0[c], r1[c], r2[c], r3[c]).
VGRASP_AVX2_INLINE void transpose4(__m256d r0, __m256d r1, __m256d r2, __m256d r3, __m256d* out) {
  const __m256d a = _mm256_unpacklo_pd(r0, r1), b = _mm256_unpackhi_pd(r0, r1);
  const __m256d c = _mm256_unpacklo_pd(r2, r3), d = _mm256_unpackhi_pd(r2, r3);
  out[0] = _mm256_permute2f128_pd(a, c, 0x20);
  out[1] = _mm256_permute2f128_pd(b, d, 0x20);
  out[2] = _mm256_permute2f128_pd(a, c, 0x31);
  out[3] = _mm256_permute2f128_pd(b, d, 0x31);
}
VGRASP_AVX2_INLINE bool all_lanes(__m256d mask) { return _mm256_movemask_pd(mask) == 0xF; }
// Each lane's pair of row k of a table of pairs (t[2 k], t[2 k + 1]), as one vector of
// the pairs' first and one of their second values: four 16-byte loads where two gathers
// would take longer.
VGRASP_AVX2_INLINE void load_pairs(const double* tab, const int* k, __m256d& first, __m256d& second) {
  const __m256d a = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + 2 * k[0])),
                                         _mm_loadu_pd(tab + 2 * k[2]), 1);  // lanes 0, 2
  const __m256d b = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + 2 * k[1])),
                                         _mm_loadu_pd(tab + 2 * k[3]), 1);  // lanes 1, 3
  first = _mm256_unpacklo_pd(a, b);
  second = _mm256_unpackhi_pd(a, b);
}
// One contact per lane from the table `tp` of (x, y, nx, ny) rows: each lane's rows k and
// k + 1, turned into one vector per quantity, interpolated ((1 - t) row k + t row k + 1);
// also row k's normal (nkx, nky).
VGRASP_AVX2_INLINE void lerp_rows(const double* tp, __m128i k, __m256d t, __m256d omt, __m256d& px, __m256d& py,
                                  __m256d& nx, __m256d& ny, __m256d& nkx, __m256d& nky) {
  alignas(16) int kk[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(kk), k);
  const double* row[4] = {&tp[4 * static_cast<std::size_t>(kk[0])], &tp[4 * static_cast<std::size_t>(kk[1])],
                          &tp[4 * static_cast<std::size_t>(kk[2])], &tp[4 * static_cast<std::size_t>(kk[3])]};
  __m256d at_k[4], at_k1[4];
  transpose4(_mm256_loadu_pd(row[0]), _mm256_loadu_pd(row[1]), _mm256_loadu_pd(row[2]), _mm256_loadu_pd(row[3]), at_k);
  transpose4(_mm256_loadu_pd(row[0] + 4), _mm256_loadu_pd(row[1] + 4), _mm256_loadu_pd(row[2] + 4),
             _mm256_loadu_pd(row[3] + 4), at_k1);
  __m256d* dst[4] = {&px, &py, &nx, &ny};
  for (std::size_t c = 0; c < 4; ++c) *dst[c] = _mm256_add_pd(_mm256_mul_pd(omt, at_k[c]), _mm256_mul_pd(t, at_k1[c]));
  nkx = at_k[2];
  nky = at_k[3];
}
#undef VGRASP_AVX2_INLINE
}  // namespace

// q_fast for four grasps, one per lane, operation for operation: the same products, sums,
// quotients and square roots in the same order (IEEE results, no fused multiply-add), the
// same comparisons (an early exit of q_fast is a lane marked bad), and the same libm exp
// per lane. Every gene must lie in [0, 1) (the caller checks).
__attribute__((target("avx2"))) void GraspQuality::q_avx2(const GraspParams* s, double* q, Contacts* out) const {
  const __m256d one = _mm256_set1_pd(1.0), zero = _mm256_setzero_pd();
  const __m256d nd = _mm256_set1_pd(static_cast<double>(contour_.size()));
  const __m256d sign = _mm256_set1_pd(-0.0);
  __m128i k[4];
  __m256d t[4], omt[4];
  for (std::size_t i = 0; i < 4; ++i) {
    const __m256d x = _mm256_mul_pd(_mm256_set_pd(s[3][i], s[2][i], s[1][i], s[0][i]), nd);
    k[i] = _mm256_cvttpd_epi32(x);  // locate(): truncation (x >= 0), t = x - k
    t[i] = _mm256_sub_pd(x, _mm256_cvtepi32_pd(k[i]));
    omt[i] = _mm256_sub_pd(one, t[i]);
  }
  auto give_zero = [q]() {
    for (int j = 0; j < 4; ++j) q[j] = 0.0;
  };
  // g4 and the tabulated part of g5: every contact inside its finger's range, and the
  // fingertip fits at both ends of its segment (the rho table holds +inf at the segments
  // where it does not, and any interpolation of +inf is +inf or NaN: not below 1).
  __m256d bad = zero, g4 = zero;
  for (std::size_t i = 0; i < 4; ++i) {
    alignas(16) int kk[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(kk), k[i]);
    __m256d at_k, at_k1;
    load_pairs(trho_[i].data(), kk, at_k, at_k1);
    const __m256d rho = _mm256_add_pd(_mm256_mul_pd(omt[i], at_k), _mm256_mul_pd(t[i], at_k1));
    bad = _mm256_or_pd(bad, _mm256_cmp_pd(rho, one, _CMP_NLT_UQ));
    g4 = _mm256_add_pd(g4, _mm256_sub_pd(one, rho));
  }
  if (all_lanes(bad)) return give_zero();
  g4 = _mm256_mul_pd(g4, _mm256_set1_pd(0.25));
  // Contacts and normals: each lane's rows k and k + 1 of (x, y, nx, ny), turned into one
  // vector per quantity, then interpolated.
  __m256d px[4], py[4], nx[4], ny[4], nkx[4], nky[4];
  for (std::size_t i = 0; i < 4; ++i)
    lerp_rows(tp_.data(), k[i], t[i], omt[i], px[i], py[i], nx[i], ny[i], nkx[i], nky[i]);
  // g5: fingertips must not overlap.
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) {
      const __m256d dx = _mm256_sub_pd(px[i], px[j]), dy = _mm256_sub_pd(py[i], py[j]);
      const __m256d d2 = _mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy));
      bad = _mm256_or_pd(bad, _mm256_cmp_pd(d2, _mm256_set1_pd(touch2_[i][j]), _CMP_LT_OQ));
    }
  if (all_lanes(bad)) return give_zero();
  // g1: unit directions toward the centre of mass, forces in equilibrium (the paper model).
  const __m256d cx = _mm256_set1_pd(contour_.centroid().x()), cy = _mm256_set1_pd(contour_.centroid().y());
  __m256d ux[4], uy[4], sum_v = zero;
  for (std::size_t i = 0; i < 4; ++i) {
    const __m256d vx = _mm256_sub_pd(px[i], cx), vy = _mm256_sub_pd(py[i], cy);
    const __m256d len = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(vx, vx), _mm256_mul_pd(vy, vy)));
    bad = _mm256_or_pd(bad, _mm256_cmp_pd(len, _mm256_set1_pd(1e-12), _CMP_LT_OQ));
    ux[i] = _mm256_div_pd(vx, len);
    uy[i] = _mm256_div_pd(vy, len);
    sum_v = _mm256_add_pd(sum_v, len);
  }
  const __m256d a = ux[1], b = _mm256_add_pd(ux[2], ux[3]);
  const __m256d c = uy[1], d = _mm256_add_pd(uy[2], uy[3]);
  const __m256d det = _mm256_sub_pd(_mm256_mul_pd(a, d), _mm256_mul_pd(b, c));
  bad = _mm256_or_pd(bad, _mm256_cmp_pd(_mm256_andnot_pd(sign, det), _mm256_set1_pd(1e-12), _CMP_LT_OQ));
  const __m256d rx = _mm256_xor_pd(ux[0], sign), ry = _mm256_xor_pd(uy[0], sign);
  const __m256d m1 = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(rx, d), _mm256_mul_pd(b, ry)), det);
  const __m256d m2 = _mm256_div_pd(_mm256_sub_pd(_mm256_mul_pd(a, ry), _mm256_mul_pd(c, rx)), det);
  const __m256d limit = _mm256_set1_pd(hand_.force_limit);
  const __m256d feasible =
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(m1, zero, _CMP_GE_OQ), _mm256_cmp_pd(m2, zero, _CMP_GE_OQ)),
                    _mm256_and_pd(_mm256_cmp_pd(m1, limit, _CMP_LE_OQ), _mm256_cmp_pd(m2, limit, _CMP_LE_OQ)));
  bad = _mm256_or_pd(bad, _mm256_andnot_pd(feasible, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))));
  if (all_lanes(bad)) return give_zero();
  // g2: worst ratio of normal to total force (normal interpolated between samples).
  __m256d g2 = one;
  alignas(32) double st[6][4];
  for (std::size_t i = 0; i < 4; ++i) {
    const __m256d len = _mm256_sqrt_pd(_mm256_add_pd(_mm256_mul_pd(nx[i], nx[i]), _mm256_mul_pd(ny[i], ny[i])));
    const __m256d has = _mm256_cmp_pd(len, zero, _CMP_GT_OQ);
    __m256d cpsi = _mm256_div_pd(_mm256_add_pd(_mm256_mul_pd(ux[i], nx[i]), _mm256_mul_pd(uy[i], ny[i])), len);
    __m256d mx = nx[i], my = ny[i];  // the normal kept: the interpolated one, or sample k's where that is zero
    if (!all_lanes(has)) {
      cpsi = _mm256_blendv_pd(_mm256_add_pd(_mm256_mul_pd(ux[i], nkx[i]), _mm256_mul_pd(uy[i], nky[i])), cpsi, has);
      mx = _mm256_blendv_pd(nkx[i], nx[i], has);
      my = _mm256_blendv_pd(nky[i], ny[i], has);
    }
    g2 = _mm256_min_pd(cpsi, g2);  // std::min(g2, c): c where c < g2, else g2
    if (out) {
      _mm256_store_pd(st[0], px[i]);
      _mm256_store_pd(st[1], py[i]);
      _mm256_store_pd(st[2], mx);
      _mm256_store_pd(st[3], my);
      _mm256_store_pd(st[4], cpsi);
      for (std::size_t j = 0; j < 4; ++j) {
        out[j].p[i] = Vec2(st[0][j], st[1][j]);
        out[j].n[i] = Vec2(st[2][j], st[3][j]);
        out[j].cos_psi[i] = st[4][j];
      }
    }
  }
  bad = _mm256_or_pd(bad, _mm256_cmp_pd(g2, zero, _CMP_LE_OQ));
  const int bad_mask = _mm256_movemask_pd(bad);
  alignas(32) double vm1[4], vm2[4], vg2[4], vg4[4], vsum[4];
  _mm256_store_pd(vm1, m1);
  _mm256_store_pd(vm2, m2);
  _mm256_store_pd(vg2, g2);
  _mm256_store_pd(vg4, g4);
  _mm256_store_pd(vsum, sum_v);
  for (std::size_t j = 0; j < 4; ++j) {
    if (bad_mask & (1 << j)) {
      q[j] = 0.0;
      continue;
    }
    const double a2 = std::abs(vm2[j] - 0.5);
    const double g1 = std::exp(-(std::abs(vm1[j] - 0.5) + a2 + a2));
    const double g3 = std::clamp((g3_num0_ - vsum[j] + eps_) / g3_den_, 0.0, 1.0);
    q[j] = g1 * vg2[j] * g3 * vg4[j];
    if (out) out[j].m = {1.0, vm1[j], vm2[j], vm2[j]};
  }
}
#endif

void GraspQuality::fitness_batch(const GraspParams* s, std::size_t n, double* f, unsigned char* force_closure) const {
  std::size_t i = 0;
#if VGRASP_Q_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  if (avx2 && model_ == ForceModel::Paper) {
    auto in01 = [](const GraspParams& x) {
      return x[0] >= 0.0 && x[0] < 1.0 && x[1] >= 0.0 && x[1] < 1.0 && x[2] >= 0.0 && x[2] < 1.0 && x[3] >= 0.0 &&
             x[3] < 1.0;
    };
    std::array<Contacts, 4> c;
    double qv[4];
    for (; i + 4 <= n; i += 4) {
      if (!(in01(s[i]) && in01(s[i + 1]) && in01(s[i + 2]) && in01(s[i + 3]))) {
        for (std::size_t j = i; j < i + 4; ++j) {
          bool fc = false;
          f[j] = fitness(s[j], &fc);
          if (force_closure) force_closure[j] = fc ? 1 : 0;
        }
        continue;
      }
      q_avx2(s + i, qv, require_fc_ ? c.data() : nullptr);
      for (std::size_t j = 0; j < 4; ++j) {
        const bool fc = require_fc_ && qv[j] > 0.0 && closure_of(c[j]);
        f[i + j] = !require_fc_ || fc ? qv[j] : kNonClosurePenalty * qv[j];
        if (force_closure) force_closure[i + j] = fc ? 1 : 0;
      }
    }
  }
#endif
  for (; i < n; ++i) {
    bool fc = false;
    f[i] = fitness(s[i], &fc);
    if (force_closure) force_closure[i] = fc ? 1 : 0;
  }
}

bool GraspQuality::closure_of(const Contacts& c) const {
  // Sufficient and cheap: the equilibrium forces of Q (through the centre of mass, all
  // positive) lie strictly inside every friction cone. A zero net wrench made of interior
  // points of the contact wrench cones makes their sum a linear subspace, and with two or
  // more distinct contacts and friction it spans the planar wrench space: force closure.
  bool interior = mu_ > 0.0;
  for (std::size_t i = 0; interior && i < 4; ++i) interior = c.m[i] > 1e-9 && c.cos_psi[i] > cone_cos_ + 1e-9;
  if (interior) return true;
  std::array<Vec2, 4> inward;
  for (std::size_t i = 0; i < 4; ++i) inward[i] = -c.n[i];
  return is_force_closure(c.p.data(), inward.data(), 4, contour_.centroid(), mu_, L_);
}

double GraspQuality::fitness(const GraspParams& s, bool* force_closure) const {
  if (!require_fc_) {
    if (force_closure) *force_closure = false;
    return q_fast(s, nullptr);
  }
  Contacts c;
  const double Q = q_fast(s, &c);
  const bool fc = Q > 0.0 && closure_of(c);
  if (force_closure) *force_closure = fc;
  return fc ? Q : kNonClosurePenalty * Q;
}

bool GraspQuality::force_closure(const GraspParams& s) const {
  Contacts c;
  return q_fast(s, &c) > 0.0 && closure_of(c);
}

double GraspQuality::epsilon(const GraspParams& s) const {
  std::array<Vec2, 4> p, n;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(s[i])) return 0.0;
    std::size_t k, k1;
    double t;
    contour_.locate(wrap01(s[i]), k, k1, t);
    p[i] = (1.0 - t) * contour_.points()[k] + t * contour_.points()[k1];
    const Vec2 nn = (1.0 - t) * contour_.normals()[k] + t * contour_.normals()[k1];
    n[i] = -(nn.norm() > 0 ? nn : contour_.normals()[k]);
  }
  return ferrari_canny_epsilon(p, n, contour_.centroid(), mu_, L_);
}

GraspEvaluation GraspQuality::evaluate(const GraspParams& s_in) const {
  GraspEvaluation e;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!std::isfinite(s_in[i])) {  // no grasp: Q and every g are 0
      e.forces = {1.0, 0.0, 0.0, 0.0};
      return e;
    }
    e.s[i] = wrap01(s_in[i]);
  }
  std::array<Vec2, 4> u;
  double sum_v = 0.0;
  bool degenerate = false;
  for (std::size_t i = 0; i < 4; ++i) {
    // The same arithmetic as operator(), so that evaluate(s).Q == operator()(s) to the bit.
    std::size_t k, k1;
    double t;
    contour_.locate(e.s[i], k, k1, t);
    e.contacts[i] = (1.0 - t) * contour_.points()[k] + t * contour_.points()[k1];
    const Vec2 n = (1.0 - t) * contour_.normals()[k] + t * contour_.normals()[k1];
    const double nlen = n.norm();
    e.inward_normals[i] = nlen > 0 ? Vec2(-n / nlen) : Vec2(-contour_.normals()[k]);
    const Vec2 v = e.contacts[i] - contour_.centroid();
    const double len = v.norm();
    if (len < 1e-12) degenerate = true;
    u[i] = len > 0 ? Vec2(v / len) : Vec2(0, 0);
    sum_v += len;
    e.cos_psi[i] = nlen > 0 ? u[i].dot(n) / nlen : u[i].dot(contour_.normals()[k]);
    e.range_ratio[i] = (1.0 - t) * rho_[i][k] + t * rho_[i][k1];
    e.tip_fits[i] = fits_[i][k] && fits_[i][k1];
  }
  e.forces_feasible = !degenerate && solve_forces(u, model_, hand_.force_limit, e.forces);
  if (!e.forces_feasible) e.forces = {1.0, 0.0, 0.0, 0.0};
  e.g[0] = e.forces_feasible
               ? std::exp(-(std::abs(e.forces[1] - 0.5) + std::abs(e.forces[2] - 0.5) + std::abs(e.forces[3] - 0.5)))
               : 0.0;
  e.g[1] = std::max(0.0, std::min(1.0, *std::min_element(e.cos_psi.begin(), e.cos_psi.end())));
  e.g[2] = std::clamp((4.0 * L_ - sum_v + eps_) / (4.0 * (L_ - l_) + eps_), 0.0, 1.0);
  bool in_range = true;
  double g4 = 0.0;
  for (double rho : e.range_ratio) {
    in_range = in_range && rho < 1.0;
    g4 += 1.0 - rho;
  }
  e.g[3] = in_range ? 0.25 * g4 : 0.0;
  e.g[4] = 1.0;
  for (std::size_t i = 0; i < 4; ++i)
    if (!e.tip_fits[i]) e.g[4] = 0.0;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if ((e.contacts[i] - e.contacts[j]).squaredNorm() <
          (hand_.fingers[i].tip_radius + hand_.fingers[j].tip_radius) *
              (hand_.fingers[i].tip_radius + hand_.fingers[j].tip_radius))
        e.g[4] = 0.0;
  e.Q = e.g[0] * e.g[1] * e.g[2] * e.g[3] * e.g[4];
  e.epsilon = ferrari_canny_epsilon(e.contacts, e.inward_normals, contour_.centroid(), mu_, L_);
  return e;
}

}  // namespace vgrasp
