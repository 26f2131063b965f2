#include "grasp/quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "core/errors.h"
#include "grasp/epsilon.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define VGRASP_Q_SIMD 1
#include <immintrin.h>
#else
#define VGRASP_Q_SIMD 0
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

namespace {

// The batched path: q_fast over several grasps at once (q_lanes.inc), compiled for AVX2
// (four lanes) and AVX-512 (eight), chosen at run time by what the processor has
// (SimdPath). What the kernels read of a GraspQuality, gathered once per batch:
struct LaneTables {
  const double* tp;      // (x, y, nx, ny) rows of samples 0..n-1, then 0 and 1 again
  const double* rho[4];  // finger f's rho at both ends of each segment (+inf where the tip does not fit)
  double touch2[4][4];
  double n, cx, cy, force_limit, g3_num0, eps, g3_den;
};

// The kernels read a group's genes as 4 W consecutive doubles.
static_assert(sizeof(GraspParams) == 4 * sizeof(double), "GraspParams: four doubles, no padding");

#if VGRASP_Q_SIMD
// No fused multiply-add may be formed from the kernels' products and sums (AVX-512 implies
// FMA): CMakeLists.txt compiles this file with -ffp-contract=off.
#pragma GCC push_options
#pragma GCC target("avx2")
namespace lanes4 {
constexpr std::size_t W = 4;
using D = __m256d;
using M = __m256d;
inline D set1(double x) { return _mm256_set1_pd(x); }
inline D add(D a, D b) { return _mm256_add_pd(a, b); }
inline D sub(D a, D b) { return _mm256_sub_pd(a, b); }
inline D mul(D a, D b) { return _mm256_mul_pd(a, b); }
inline D div(D a, D b) { return _mm256_div_pd(a, b); }
inline D sqrtv(D a) { return _mm256_sqrt_pd(a); }
inline D minv(D a, D b) { return _mm256_min_pd(a, b); }
inline D absv(D a) { return _mm256_andnot_pd(_mm256_set1_pd(-0.0), a); }
inline D neg(D a) { return _mm256_xor_pd(a, _mm256_set1_pd(-0.0)); }
inline M lt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LT_OQ); }
inline M le(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_LE_OQ); }
inline M ge(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GE_OQ); }
inline M gt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_GT_OQ); }
inline M nlt(D a, D b) { return _mm256_cmp_pd(a, b, _CMP_NLT_UQ); }
inline M mor(M a, M b) { return _mm256_or_pd(a, b); }
inline M mand(M a, M b) { return _mm256_and_pd(a, b); }
inline M mnot(M a) { return _mm256_xor_pd(a, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))); }
inline M none() { return _mm256_setzero_pd(); }
inline int bits(M m) { return _mm256_movemask_pd(m); }
inline D blend(M m, D a, D b) { return _mm256_blendv_pd(b, a, m); }
inline D load(const double* p) { return _mm256_loadu_pd(p); }
inline void store(double* p, D x) { _mm256_storeu_pd(p, x); }
// locate(): x = s n truncated (x >= 0), t = x - k.
inline void locate(const GraspParams* s, std::size_t i, D n, int* k, D& t) {
  const D x = mul(_mm256_set_pd(s[3][i], s[2][i], s[1][i], s[0][i]), n);
  const __m128i kv = _mm256_cvttpd_epi32(x);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(k), kv);
  t = sub(x, _mm256_cvtepi32_pd(kv));
}
// Each lane's pair (tab[S k], tab[S k + 1]) as one vector of the pairs' first and one of
// their second values: four 16-byte loads where two gathers would take longer.
template <std::size_t S>
inline void load_pairs(const double* tab, const int* k, D& first, D& second) {
  auto at = [tab, k](std::size_t j) { return _mm_loadu_pd(tab + S * static_cast<std::size_t>(k[j])); };
  const D a = _mm256_insertf128_pd(_mm256_castpd128_pd256(at(0)), at(2), 1);  // lanes 0, 2
  const D b = _mm256_insertf128_pd(_mm256_castpd128_pd256(at(1)), at(3), 1);  // lanes 1, 3
  first = _mm256_unpacklo_pd(a, b);
  second = _mm256_unpackhi_pd(a, b);
}
#include "grasp/q_lanes.inc"
}  // namespace lanes4
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx2,avx512f,avx512dq")
namespace lanes8 {
constexpr std::size_t W = 8;
using D = __m512d;
using M = __mmask8;
// GCC 12's unmasked forms of some intrinsics start from an uninitialised register, which
// -Wuninitialized reports once inlined; their zero-masked forms with every lane set are
// the same instruction.
constexpr M kAll = 0xFF;
inline D set1(double x) { return _mm512_set1_pd(x); }
inline D add(D a, D b) { return _mm512_add_pd(a, b); }
inline D sub(D a, D b) { return _mm512_sub_pd(a, b); }
inline D mul(D a, D b) { return _mm512_mul_pd(a, b); }
inline D div(D a, D b) { return _mm512_div_pd(a, b); }
inline D sqrtv(D a) { return _mm512_maskz_sqrt_pd(kAll, a); }
inline D minv(D a, D b) { return _mm512_maskz_min_pd(kAll, a, b); }
inline D absv(D a) { return _mm512_andnot_pd(_mm512_set1_pd(-0.0), a); }
inline D neg(D a) { return _mm512_xor_pd(a, _mm512_set1_pd(-0.0)); }
inline M lt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LT_OQ); }
inline M le(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_LE_OQ); }
inline M ge(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GE_OQ); }
inline M gt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_GT_OQ); }
inline M nlt(D a, D b) { return _mm512_cmp_pd_mask(a, b, _CMP_NLT_UQ); }
inline M mor(M a, M b) { return static_cast<M>(a | b); }
inline M mand(M a, M b) { return static_cast<M>(a & b); }
inline M mnot(M a) { return static_cast<M>(~a); }
inline M none() { return 0; }
inline int bits(M m) { return m; }
inline D blend(M m, D a, D b) { return _mm512_mask_blend_pd(m, b, a); }  // the second operand where m is set
inline D load(const double* p) { return _mm512_loadu_pd(p); }
inline void store(double* p, D x) { _mm512_storeu_pd(p, x); }
inline void locate(const GraspParams* s, std::size_t i, D n, int* k, D& t) {
  const D x = mul(_mm512_set_pd(s[7][i], s[6][i], s[5][i], s[4][i], s[3][i], s[2][i], s[1][i], s[0][i]), n);
  const __m256i kv = _mm512_maskz_cvttpd_epi32(kAll, x);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(k), kv);
  t = sub(x, _mm512_maskz_cvtepi32_pd(kAll, kv));
}
inline D join(__m256d lo, __m256d hi) { return _mm512_maskz_insertf64x4(kAll, _mm512_castpd256_pd512(lo), hi, 1); }
// Lanes 0..3 and 4..7 as the four-lane path loads them.
template <std::size_t S>
inline void load_pairs(const double* tab, const int* k, D& first, D& second) {
  __m256d f0, s0, f1, s1;
  lanes4::load_pairs<S>(tab, k, f0, s0);
  lanes4::load_pairs<S>(tab, k + 4, f1, s1);
  first = join(f0, f1);
  second = join(s0, s1);
}
#include "grasp/q_lanes.inc"
}  // namespace lanes8
#pragma GCC pop_options

#endif

}  // namespace

void GraspQuality::fitness_batch(const GraspParams* s, std::size_t n, double* f, unsigned char* force_closure) const {
  std::size_t i = 0;
  auto one_by_one = [&](std::size_t from, std::size_t to) {
    for (std::size_t j = from; j < to; ++j) {
      bool fc = false;
      f[j] = fitness(s[j], &fc);
      if (force_closure) force_closure[j] = fc ? 1 : 0;
    }
  };
#if VGRASP_Q_SIMD
  const SimdPath path = model_ == ForceModel::Paper ? simd_path() : SimdPath::Scalar;
  if (path != SimdPath::Scalar) {
    LaneTables T{tp_.data(), {trho_[0].data(), trho_[1].data(), trho_[2].data(), trho_[3].data()}, {}, 0, 0, 0, 0, 0, 0,
                 0};
    for (std::size_t a = 0; a < 4; ++a)
      for (std::size_t b = 0; b < 4; ++b) T.touch2[a][b] = touch2_[a][b];
    T.n = static_cast<double>(contour_.size());
    T.cx = contour_.centroid().x();
    T.cy = contour_.centroid().y();
    T.force_limit = hand_.force_limit;
    T.g3_num0 = g3_num0_;
    T.eps = eps_;
    T.g3_den = g3_den_;
    // Groups of W grasps through the kernel, which writes their fitness straight into f;
    // a group with a gene outside [0, 1) (or not finite) it leaves, one by one.
    auto groups = [&](auto width, auto kernel) {
      constexpr std::size_t W = decltype(width)::value;
      std::array<Contacts, W> c;
      for (; i + W <= n; i += W) {
        if (!kernel(T, s + i, f + i, require_fc_ ? c.data() : nullptr)) {
          one_by_one(i, i + W);
        } else if (require_fc_) {
          for (std::size_t j = 0; j < W; ++j) {
            const bool fc = f[i + j] > 0.0 && closure_of(c[j]);
            if (!fc) f[i + j] *= kNonClosurePenalty;
            if (force_closure) force_closure[i + j] = fc ? 1 : 0;
          }
        } else if (force_closure) {
          std::fill(force_closure + i, force_closure + i + W, static_cast<unsigned char>(0));
        }
      }
    };
    if (path == SimdPath::Avx512)
      groups(std::integral_constant<std::size_t, 8>{}, [](const LaneTables& t, const GraspParams* x, double* q,
                                                          Contacts* out) { return lanes8::q_lanes(t, x, q, out); });
    groups(std::integral_constant<std::size_t, 4>{}, [](const LaneTables& t, const GraspParams* x, double* q,
                                                        Contacts* out) { return lanes4::q_lanes(t, x, q, out); });
  }
#endif
  one_by_one(i, n);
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
