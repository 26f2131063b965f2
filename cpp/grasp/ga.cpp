#include "grasp/ga.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <numeric>

#include "core/errors.h"

namespace vgrasp {

GeneticAlgorithm::GeneticAlgorithm(const GAConfig& cfg) : cfg_(cfg) {
  if (cfg_.population < 2)
    throw ConfigError("ga.population: expected at least 2 individuals, got " + std::to_string(cfg_.population));
  if (cfg_.generations < 0) throw ConfigError("ga.generations: expected a non-negative count");
  const double r[5] = {cfg_.rate_replication, cfg_.rate_crossover, cfg_.rate_mutation, cfg_.rate_interpolation,
                       cfg_.rate_extrapolation};
  double total = 0;
  for (double x : r) {
    if (x < 0) throw ConfigError("ga.rate_*: rates must be non-negative");
    total += x;
  }
  if (!(total > 0)) throw ConfigError("ga.rate_*: at least one operator rate must be positive");
  // The cumulative rates as thresholds on a uniform's 53 bits: u = k 2^-53 reaches the
  // cumulative rate c exactly when k >= ceil(c 2^53), so an operator is the number of
  // thresholds its draw's bits reach (integer compares, free of branches).
  double acc = 0;
  for (std::size_t j = 0; j < 4; ++j)
    op_at_[j] = static_cast<std::uint64_t>(std::ceil(std::ldexp(acc += r[j] / total, 53)));
  const std::size_t P = static_cast<std::size_t>(cfg_.population);
  auto reserve = [P](auto&... buffers) { (buffers.reserve(P + 2), ...); };
  reserve(pop_, next_, fit_, next_fit_, alias_prob_, alias_, small_, large_, children_from_);
  result_.history_best.reserve(static_cast<std::size_t>(cfg_.generations) + 1);
  result_.history_mean.reserve(static_cast<std::size_t>(cfg_.generations) + 1);
}

namespace {

// The operators on four genes without a branch on a gene's value: the operators' inputs
// are random, so any such branch would be mispredicted about every other time, and each
// miss would expose the whole chain of a parent's selection. On x86-64 (SSE2, always
// there) two genes per register, the lanes' compares as masks and the selections as bit
// operations; elsewhere the same arithmetic one gene at a time.
#if defined(__SSE2__)
struct Genes {  // genes 0, 1 and 2, 3
  __m128d lo, hi;
};
inline Genes load_genes(const double* p) { return {_mm_loadu_pd(p), _mm_loadu_pd(p + 2)}; }
inline void store_genes(double* p, const Genes& g) {
  _mm_storeu_pd(p, g.lo);
  _mm_storeu_pd(p + 2, g.hi);
}
inline Genes operator+(const Genes& a, const Genes& b) { return {_mm_add_pd(a.lo, b.lo), _mm_add_pd(a.hi, b.hi)}; }
inline Genes operator-(const Genes& a, const Genes& b) { return {_mm_sub_pd(a.lo, b.lo), _mm_sub_pd(a.hi, b.hi)}; }
inline Genes operator*(double k, const Genes& a) {
  const __m128d kk = _mm_set1_pd(k);
  return {_mm_mul_pd(kk, a.lo), _mm_mul_pd(kk, a.hi)};
}
// wrap01 (core/geometry.h) of two genes in [-1, 2): there floor(x) is -1, 0 or 1, so
// x - floor(x) is x + 1, x + 0 or x + (-1), the same roundings (x + 0.0 also turns -0 into
// the +0 that x - floor(x) gives); a result of exactly 1 becomes 0 as in wrap01.
inline __m128d wrap2(__m128d x) {
  const __m128d one = _mm_set1_pd(1.0);
  const __m128d step =
      _mm_sub_pd(_mm_and_pd(_mm_cmplt_pd(x, _mm_setzero_pd()), one), _mm_and_pd(_mm_cmpge_pd(x, one), one));
  const __m128d w = _mm_add_pd(x, step);
  return _mm_and_pd(_mm_cmplt_pd(w, one), w);
}
// Whether all four lie in [-1, 2) (false for a NaN).
inline bool wrappable(const Genes& x) {
  const __m128d lo = _mm_set1_pd(-1.0), hi = _mm_set1_pd(2.0);
  const __m128d ok = _mm_and_pd(_mm_and_pd(_mm_cmpge_pd(x.lo, lo), _mm_cmplt_pd(x.lo, hi)),
                                _mm_and_pd(_mm_cmpge_pd(x.hi, lo), _mm_cmplt_pd(x.hi, hi)));
  return _mm_movemask_pd(ok) == 3;
}
// wrap01 of each gene to the bit, into c. The operators' results lie in [-1, 2) (a child's
// gene is a parent's in [0, 1) plus a step; a difference of two genes lies in (-1, 1));
// anything else (a huge step, not finite) goes through wrap01 itself.
inline void wrap_genes(const Genes& x, double* c) {
  if (wrappable(x)) return store_genes(c, {wrap2(x.lo), wrap2(x.hi)});
  store_genes(c, x);
  for (int i = 0; i < 4; ++i) c[i] = wrap01(c[i]);
}
// periodic_diff(a[i], b[i]) of each gene: the wrapped difference, less 1 from 0.5 on.
inline Genes periodic_diff_genes(const double* a, const double* b) {
  double w[4];
  wrap_genes(load_genes(a) - load_genes(b), w);
  const __m128d half = _mm_set1_pd(0.5), one = _mm_set1_pd(1.0);
  const __m128d lo = _mm_loadu_pd(w), hi = _mm_loadu_pd(w + 2);
  return {_mm_sub_pd(lo, _mm_and_pd(_mm_cmpge_pd(lo, half), one)),
          _mm_sub_pd(hi, _mm_and_pd(_mm_cmpge_pd(hi, half), one))};
}
inline Genes normal_steps(Rng& rng) {
  const double n0 = rng.normal_ziggurat(), n1 = rng.normal_ziggurat();
  const double n2 = rng.normal_ziggurat(), n3 = rng.normal_ziggurat();
  return {_mm_set_pd(n1, n0), _mm_set_pd(n3, n2)};
}
// Crossover: genes 0..point from the first parent, the rest from the second; c2 (the
// second child, the other way round) may be null.
inline void crossover_genes(const double* a, const double* b, int point, double* c1, double* c2) {
  const __m128d p = _mm_set1_pd(static_cast<double>(point));
  const __m128d first_lo = _mm_cmple_pd(_mm_set_pd(1.0, 0.0), p), first_hi = _mm_cmple_pd(_mm_set_pd(3.0, 2.0), p);
  const Genes va = load_genes(a), vb = load_genes(b);
  auto blend = [](__m128d m, __m128d x, __m128d y) { return _mm_or_pd(_mm_and_pd(m, x), _mm_andnot_pd(m, y)); };
  store_genes(c1, {blend(first_lo, va.lo, vb.lo), blend(first_hi, va.hi, vb.hi)});
  if (c2) store_genes(c2, {blend(first_lo, vb.lo, va.lo), blend(first_hi, vb.hi, va.hi)});
}
#else
struct Genes {
  double g[4];
};
inline Genes load_genes(const double* p) { return {{p[0], p[1], p[2], p[3]}}; }
inline Genes operator+(const Genes& a, const Genes& b) {
  return {{a.g[0] + b.g[0], a.g[1] + b.g[1], a.g[2] + b.g[2], a.g[3] + b.g[3]}};
}
inline Genes operator-(const Genes& a, const Genes& b) {
  return {{a.g[0] - b.g[0], a.g[1] - b.g[1], a.g[2] - b.g[2], a.g[3] - b.g[3]}};
}
inline Genes operator*(double k, const Genes& a) { return {{k * a.g[0], k * a.g[1], k * a.g[2], k * a.g[3]}}; }
inline void wrap_genes(const Genes& x, double* c) {
  for (int i = 0; i < 4; ++i) c[i] = wrap01(x.g[i]);
}
inline Genes periodic_diff_genes(const double* a, const double* b) {
  return {{periodic_diff(a[0], b[0]), periodic_diff(a[1], b[1]), periodic_diff(a[2], b[2]), periodic_diff(a[3], b[3])}};
}
inline Genes normal_steps(Rng& rng) {
  Genes s;
  for (double& x : s.g) x = rng.normal_ziggurat();
  return s;
}
inline void crossover_genes(const double* a, const double* b, int point, double* c1, double* c2) {
  for (int i = 0; i < 4; ++i) {
    const bool first = i <= point;
    c1[i] = first ? a[i] : b[i];
    if (c2) c2[i] = first ? b[i] : a[i];
  }
}
#endif

// The index of the first largest of f[0, n) (n >= 1), std::max_element's answer: the
// largest value found two lanes at a time (the order does not matter to a maximum), then
// its first place (a fitness is never NaN; should one be, std::max_element answers).
inline std::size_t first_max(const double* f, std::size_t n) {
#if defined(__SSE2__)
  __m128d m0 = _mm_set1_pd(f[0]), m1 = m0;
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    m0 = _mm_max_pd(m0, _mm_loadu_pd(f + i));
    m1 = _mm_max_pd(m1, _mm_loadu_pd(f + i + 2));
  }
  m0 = _mm_max_pd(m0, m1);
  double best = std::max(_mm_cvtsd_f64(m0), _mm_cvtsd_f64(_mm_unpackhi_pd(m0, m0)));
  for (; i < n; ++i) best = std::max(best, f[i]);
  for (std::size_t j = 0; j < n; ++j)
    if (f[j] == best) return j;
#endif
  return static_cast<std::size_t>(std::max_element(f, f + n) - f);
}

// Whether a polish move to (cf, cfc) beats the grasp (f, fc). Under the force-closure
// requirement a force-closure grasp is never given up for one that is not, whatever the
// penalised objective says (GraspQuality::fitness: 0.1 Q for those).
inline bool polish_takes(bool need_fc, double cf, bool cfc, double f, bool fc) {
  return cf > f && !(need_fc && fc && !cfc);
}

// The operators write their child in place (the GA's straight into the next population).
inline void mutate_to(const GraspParams& a, double sigma, Rng& rng, GraspParams& c) {
  wrap_genes(load_genes(a.data()) + sigma * normal_steps(rng), c.data());
}

inline void interpolate_to(const GraspParams& a, const GraspParams& b, GraspParams& c) {
  wrap_genes(load_genes(b.data()) + 0.5 * periodic_diff_genes(a.data(), b.data()), c.data());
}

inline void extrapolate_to(const GraspParams& x, const GraspParams& y, double beta, GraspParams& c) {
  wrap_genes(load_genes(x.data()) + beta * periodic_diff_genes(x.data(), y.data()), c.data());
}

}  // namespace

void GeneticAlgorithm::crossover(const GraspParams& a, const GraspParams& b, int point, GraspParams& c1,
                                 GraspParams& c2) {
  crossover_genes(a.data(), b.data(), point, c1.data(), c2.data());
}

GraspParams GeneticAlgorithm::mutate(const GraspParams& a, double sigma, Rng& rng) {
  GraspParams c;
  mutate_to(a, sigma, rng, c);
  return c;
}

GraspParams GeneticAlgorithm::interpolate(const GraspParams& a, const GraspParams& b) {
  GraspParams c;
  interpolate_to(a, b, c);
  return c;
}

GraspParams GeneticAlgorithm::extrapolate(const GraspParams& x, const GraspParams& y, double beta) {
  GraspParams c;
  extrapolate_to(x, y, beta, c);
  return c;
}

bool GeneticAlgorithm::build_selection(std::size_t b, std::size_t e) {
  const std::size_t n = e - b;
  double total = 0.0;
  for (std::size_t i = b; i < e; ++i) total += fit_[i];
  if (!(total > 0.0)) return true;
  // Vose's method with the two work lists as stacks; each index is written to both and
  // counted in one (no branch on the random fitnesses), so the lists, and the table, are
  // those of pushing each index onto its own list. A small entry carries 1 - p, a large one
  // p (what the pairing needs of each). Slots -2 and -1 of each stack are sentinels: read
  // when a stack runs out, never used.
  small_.resize(n + 2);
  large_.resize(n + 2);
  AliasSlot* const sm = small_.data() + 2;
  AliasSlot* const lg = large_.data() + 2;
  sm[-2] = sm[-1] = lg[-2] = lg[-1] = AliasSlot{0.0, static_cast<int>(b)};
  std::size_t ns = 0, nl = 0;
  const double scale = static_cast<double>(n) / total;
  for (std::size_t i = b; i < e; ++i) {
    const double p = fit_[i] * scale;
    alias_prob_[i] = p;
    alias_[i] = static_cast<int>(i);
    const std::size_t is_small = p < 1.0 ? 1 : 0;
    sm[ns] = AliasSlot{1.0 - p, static_cast<int>(i)};
    lg[nl] = AliasSlot{p, static_cast<int>(i)};
    ns += is_small;
    nl += 1 - is_small;
  }
  // The pairing: the small top sj takes the large top l as its alias, l gives up 1 - p_sj
  // and becomes small when its probability falls below 1 (and is then the next small top).
  if (ns > 0 && nl > 0) pair_alias(sm, ns, lg, nl);
  for (std::size_t j = 0; j < nl; ++j) alias_prob_[static_cast<std::size_t>(lg[j].i)] = 1.0;  // rounding leftovers
  for (std::size_t j = 0; j < ns; ++j) alias_prob_[static_cast<std::size_t>(sm[j].i)] = 1.0;
  return false;
}

#if defined(__SSE2__)
// The tops of both stacks and the entries below them live in registers, and each step
// chooses the next ones for either outcome by a mask, loading the entries two below the
// tops ahead of time: the loop's chain is the subtraction, the compare and the masks, not
// a load through a stack position that depends on the last compare (the plain loop's 20
// cycles a step). The table is that of the plain loop (#else) to the bit.
void GeneticAlgorithm::pair_alias(AliasSlot* sm, std::size_t& ns, AliasSlot* lg, std::size_t& nl) {
  const __m128d one = _mm_set_sd(1.0);
  auto blend = [](__m128d m, __m128d a, __m128d b) { return _mm_or_pd(_mm_and_pd(m, a), _mm_andnot_pd(m, b)); };
  __m128d lp = _mm_set_sd(lg[nl - 1].p), l1p = _mm_set_sd(lg[nl - 2].p);  // large top, below it: p (top: as reduced)
  __m128d sq = _mm_set_sd(sm[ns - 1].p), s1q = _mm_set_sd(sm[ns - 2].p);  // small top, below it: 1 - p
  std::int64_t li = lg[nl - 1].i, l1i = lg[nl - 2].i, si = sm[ns - 1].i, s1i = sm[ns - 2].i;
  for (;;) {
    const AliasSlot l2 = lg[nl - 3], s2 = sm[ns - 3];  // two below the tops (nl, ns >= 1: slot -2 at least)
    alias_[static_cast<std::size_t>(si)] = static_cast<int>(li);
    const __m128d pl = _mm_sub_sd(lp, sq);
    alias_prob_[static_cast<std::size_t>(li)] = _mm_cvtsd_f64(pl);
    sm[ns - 1].i = static_cast<int>(li);       // l's push if it moves (else a slot being popped)
    const __m128d mv = _mm_cmplt_sd(pl, one);  // all ones where l moves to the small stack
    const std::int64_t moves = _mm_movemask_pd(mv) & 1, mi = -moves;
    const __m128d next_lp = blend(mv, l1p, pl), next_sq = blend(mv, _mm_sub_sd(one, pl), s1q);
    l1p = blend(mv, _mm_set_sd(l2.p), l1p);
    s1q = blend(mv, s1q, _mm_set_sd(s2.p));
    lp = next_lp;
    sq = next_sq;
    auto pick = [mi](std::int64_t a, std::int64_t b) { return b ^ ((a ^ b) & mi); };  // a if l moves
    const std::int64_t next_li = pick(l1i, li), next_si = pick(li, s1i);
    l1i = pick(l2.i, l1i);
    s1i = pick(s1i, s2.i);
    li = next_li;
    si = next_si;
    nl -= static_cast<std::size_t>(moves);
    ns -= static_cast<std::size_t>(1 - moves);
    if (ns == 0 || nl == 0) return;
  }
}
#else
void GeneticAlgorithm::pair_alias(AliasSlot* sm, std::size_t& ns, AliasSlot* lg, std::size_t& nl) {
  while (ns > 0 && nl > 0) {
    const int sj = sm[--ns].i, l = lg[nl - 1].i;
    alias_[static_cast<std::size_t>(sj)] = l;
    double& pl = alias_prob_[static_cast<std::size_t>(l)];
    pl -= 1.0 - alias_prob_[static_cast<std::size_t>(sj)];
    const std::size_t moves = pl < 1.0 ? 1 : 0;  // l becomes small
    nl -= moves;
    sm[ns].i = l;
    ns += moves;
  }
}
#endif

inline int GeneticAlgorithm::select(Rng& rng, std::size_t b, std::size_t e, bool all_zero) const {
  const int n = static_cast<int>(e - b);
  const double u = rng.uniform() * n;
  int i = static_cast<int>(u);
  if (i >= n) i = n - 1;
  const std::size_t g = b + static_cast<std::size_t>(i);
  if (all_zero) return static_cast<int>(g);
  // g itself or its alias, chosen by a mask: the draw is random, a branch on it would miss.
  const int own = static_cast<int>(g), alt = alias_[g];
  const int keep = -static_cast<int>((u - i) < alias_prob_[g]);
  return alt ^ ((own ^ alt) & keep);
}

GraspParams GeneticAlgorithm::random_individual(const GraspQuality& q, Rng& rng) const {
  GraspParams s;
  const double n = static_cast<double>(q.contour().size());
  for (int i = 0; i < 4; ++i) {
    const std::vector<int>& allowed = q.samples_to_start(i);
    if (cfg_.init == "range" && !allowed.empty()) {
      const int k = allowed[static_cast<std::size_t>(rng.below(static_cast<int>(allowed.size())))];
      s[static_cast<std::size_t>(i)] = wrap01((k + rng.uniform() - 0.5) / n);
    } else {
      s[static_cast<std::size_t>(i)] = rng.uniform();
    }
  }
  return s;
}

void GeneticAlgorithm::polish(const GraspQuality& q, GraspParams& s, double& f, bool& fc,
                              long long& evaluations) const {
  // Compass search on the objective: each gene in turn, one step either way, keep what
  // improves it; halve the step when no move helps. Bounded: 5 step sizes, 20 sweeps each.
  const double sample = 1.0 / static_cast<double>(q.contour().size());
  const bool need_fc = q.requires_force_closure();
  for (double step = 4.0 * sample; step >= 0.25 * sample - 1e-15; step *= 0.5) {
    for (int sweep = 0; sweep < 20; ++sweep) {
      bool improved = false;
      for (std::size_t g = 0; g < 4; ++g)
        for (double dir : {1.0, -1.0}) {
          GraspParams c = s;
          c[g] = wrap01(c[g] + dir * step);
          bool cfc = false;
          const double cf = q.fitness(c, &cfc);
          ++evaluations;
          if (polish_takes(need_fc, cf, cfc, f, fc)) {
            f = cf;
            s = c;
            fc = cfc;
            improved = true;
          }
        }
      if (!improved) break;
    }
  }
}

const GAResult& GeneticAlgorithm::run(const GraspQuality& q, unsigned long long seed) {
  Rng rng(seed);
  const std::size_t P = static_cast<std::size_t>(cfg_.population);
  const std::size_t K = static_cast<std::size_t>(std::clamp(cfg_.islands, 1, std::max(1, cfg_.population / 2)));
  // Island k holds individuals [bounds[k], bounds[k + 1]); the first P % K islands get one more.
  std::vector<std::size_t>& bounds = order_;
  bounds.assign(K + 1, 0);
  for (std::size_t k = 0; k < K; ++k) bounds[k + 1] = bounds[k] + P / K + (k < P % K ? 1 : 0);
  start_result(static_cast<int>(K));
  resize_buffers(P);
  for (std::size_t i = 0; i < P; ++i) pop_[i] = random_individual(q, rng);
  evaluate(q, pop_, fit_, fc_, 0, P);
  record_generation();

  const double sigma_ratio = cfg_.mutation_sigma_final / cfg_.mutation_sigma;
  for (int gen = 0; gen < cfg_.generations; ++gen) {
    const double sigma =
        cfg_.generations > 1
            ? cfg_.mutation_sigma * std::pow(sigma_ratio, static_cast<double>(gen) / (cfg_.generations - 1))
            : cfg_.mutation_sigma;
    breed(rng, sigma, bounds);
    for (std::size_t k = 0; k < K; ++k) evaluate(q, next_, next_fit_, next_fc_, children_from_[k], bounds[k + 1]);
    pop_.swap(next_);
    fit_.swap(next_fit_);
    fc_.swap(next_fc_);
    if (K > 1 && (gen + 1) % cfg_.migration_interval == 0 && gen + 1 < cfg_.generations) migrate(bounds);
    record_generation();
  }
  finish_result(q);
  return result_;
}

// Clears the result of the last run for a run of K islands.
void GeneticAlgorithm::start_result(int islands) {
  GAResult& r = result_;
  r.history_best.clear();
  r.history_mean.clear();
  r.evaluations = 0;
  r.operator_counts = {};
  r.islands = islands;
  r.force_closure = r.force_closure_found = false;
  r.polished_elites = 0;
  best_fc_s_ = GraspParams{};
  best_fc_f_ = -1.0;
}

// Sizes the population's buffers for P individuals.
void GeneticAlgorithm::resize_buffers(std::size_t P) {
  pop_.resize(P);
  fit_.resize(P);
  fc_.resize(P);
  next_.resize(P);
  next_fit_.resize(P);
  next_fc_.resize(P);
  alias_prob_.resize(P);
  alias_.resize(P);
}

// The generation's best and mean fitness, into the history. The sum in four interleaved
// partial sums (a report, not part of the search: a single running sum would be a chain of
// one addition's latency per individual).
void GeneticAlgorithm::record_generation() {
  const std::size_t n = fit_.size();
  const double* f = fit_.data();
  double best[4] = {0, 0, 0, 0}, sum[4] = {0, 0, 0, 0};
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4)
    for (std::size_t j = 0; j < 4; ++j) {
      best[j] = std::max(best[j], f[i + j]);
      sum[j] += f[i + j];
    }
  for (; i < n; ++i) {
    best[0] = std::max(best[0], f[i]);
    sum[0] += f[i];
  }
  result_.history_best.push_back(std::max(std::max(best[0], best[1]), std::max(best[2], best[3])));
  result_.history_mean.push_back(((sum[0] + sum[1]) + (sum[2] + sum[3])) / static_cast<double>(n));
}

// A generation's children do not depend on each other's fitness (selection reads the
// previous population's), so they are made first, in the order of the random draws, and
// evaluated together afterwards in that same order (GraspQuality::fitness_batch, the same
// values as one fitness() call each): the run is the one of evaluating each child as it is
// made. Evaluates pop[from, to) in place into f and fc, keeping the best force-closure
// grasp seen.
void GeneticAlgorithm::evaluate(const GraspQuality& q, const std::vector<GraspParams>& pop, std::vector<double>& f,
                                std::vector<unsigned char>& fc, std::size_t from, std::size_t to) {
  q.fitness_batch(pop.data() + from, to - from, f.data() + from, fc.data() + from);
  for (std::size_t j = from; j < to; ++j)
    if (fc[j] && f[j] > best_fc_f_) {
      best_fc_f_ = f[j];
      best_fc_s_ = pop[j];
    }
  result_.evaluations += static_cast<long long>(to - from);
}

// The next generation into next_, island by island: the elite and the replicated kept
// with their fitness, then the new children, to be evaluated: island k's are
// next_[children_from_[k], bounds[k + 1]).
//
// Two passes per island. The first draws the operators, one per child in turn (two
// children for a crossover, one if it falls on the island's last place) until the island
// is full, and counts them; the second makes the children operator by operator. The
// generation is the one of drawing and applying each operator in turn (the operators'
// counts have the same distribution and every child is an independent draw given its
// operator), while the second pass's loops branch the same way every time: a switch on a
// random operator per child would be mispredicted about every other child, and each miss
// would expose the whole chain of a parent's selection to the processor.
void GeneticAlgorithm::breed(Rng& run_rng, double sigma, const std::vector<std::size_t>& bounds) {
  // A local copy of the generator, put back at the end: the stores into the index buffers
  // (std::size_t, the generator's word type) could otherwise be its state, which would then
  // go through memory at every draw.
  Rng rng = run_rng;
  std::size_t w = 0;  // next_[0, w) made so far
  children_from_.resize(bounds.size() - 1);
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    const std::size_t b = bounds[k], e = bounds[k + 1];  // island k, in pop_ and (same places) in next_
    const bool all_zero = build_selection(b, e);
    auto keep = [&](std::size_t a) {  // a copy with its known fitness
      next_[w] = pop_[a];
      next_fit_[w] = fit_[a];
      next_fc_[w] = fc_[a];
      ++w;
    };
    if (cfg_.elitism) keep(b + first_max(fit_.data() + b, e - b));
    // Pass 1: children per operator (a crossover's two counted as two; one if it falls on
    // the island's last place). The draws are counted by the thresholds op_at_ they reach,
    // in registers: an increment through n[op] would wait on the last one's store whenever
    // two draws in a row give the same operator.
    std::size_t draws = 0, c0 = 0, c1 = 0, c2 = 0, c3 = 0, cut = 0;
    for (std::size_t left = e - w; left > 0; ++draws) {
      const std::uint64_t u = rng.next() >> 11;
      const std::size_t ge0 = u >= op_at_[0], ge1 = u >= op_at_[1];
      c0 += ge0;
      c1 += ge1;
      c2 += u >= op_at_[2];
      c3 += u >= op_at_[3];
      const std::size_t cross = ge0 & (ge1 ^ 1);
      cut = cross & (left == 1);  // the last child: a crossover's first alone
      left -= 1 + (cross & (left > 1));
    }
    const std::array<std::size_t, 5> n = {draws - c0, 2 * (c0 - c1) - cut, c1 - c2, c2 - c3, c3};
    for (std::size_t op = 0; op < 5; ++op) result_.operator_counts[op] += static_cast<long long>(n[op]);
    // Pass 2: the children, operator by operator.
    auto add = [&]() -> GraspParams& { return next_[w++]; };  // a new child's place
    auto sel = [&]() { return static_cast<std::size_t>(select(rng, b, e, all_zero)); };
    for (std::size_t j = 0; j < n[static_cast<std::size_t>(GAOperator::Replication)]; ++j) keep(sel());
    children_from_[k] = w;
    for (std::size_t j = n[static_cast<std::size_t>(GAOperator::Crossover)]; j > 0; j -= std::min<std::size_t>(j, 2)) {
      const std::size_t a = sel(), bb = sel();
      const int point = rng.below(3);
      double* const c1 = add().data();
      crossover_genes(pop_[a].data(), pop_[bb].data(), point, c1,
                      j >= 2 ? add().data() : nullptr);  // the last place: one child
    }
    for (std::size_t j = 0; j < n[static_cast<std::size_t>(GAOperator::Mutation)]; ++j) {
      const std::size_t a = sel();
      mutate_to(pop_[a], sigma, rng, add());
    }
    for (std::size_t j = 0; j < n[static_cast<std::size_t>(GAOperator::Interpolation)]; ++j) {
      const std::size_t a = sel(), bb = sel();
      interpolate_to(pop_[a], pop_[bb], add());
    }
    for (std::size_t j = 0; j < n[static_cast<std::size_t>(GAOperator::Extrapolation)]; ++j) {
      const std::size_t a = sel(), bb = sel();
      if (fit_[a] == fit_[bb]) {
        mutate_to(pop_[a], sigma, rng, add());
      } else {  // from the fitter (x) away from the other (y); the order by a mask, not a branch
        const std::size_t a_first = std::size_t{0} - static_cast<std::size_t>(!(fit_[a] < fit_[bb]));
        const std::size_t x = bb ^ ((a ^ bb) & a_first), y = a ^ bb ^ x;
        extrapolate_to(pop_[x], pop_[y], cfg_.extrapolation_beta, add());
      }
    }
  }
  run_rng = rng;
}

// Ring migration: a copy of island k's best replaces island k+1's worst.
void GeneticAlgorithm::migrate(const std::vector<std::size_t>& bounds) {
  const std::size_t K = bounds.size() - 1;
  std::array<std::size_t, 64> best_of{};
  const std::size_t KK = std::min<std::size_t>(K, best_of.size());
  for (std::size_t k = 0; k < KK; ++k)
    best_of[k] = static_cast<std::size_t>(
        std::max_element(fit_.begin() + static_cast<long>(bounds[k]), fit_.begin() + static_cast<long>(bounds[k + 1])) -
        fit_.begin());
  std::array<GraspParams, 64> bs;
  std::array<double, 64> bf;
  std::array<unsigned char, 64> bc;
  for (std::size_t k = 0; k < KK; ++k) bs[k] = pop_[best_of[k]], bf[k] = fit_[best_of[k]], bc[k] = fc_[best_of[k]];
  for (std::size_t k = 0; k < KK; ++k) {
    const std::size_t to = (k + 1) % KK;
    const std::size_t worst =
        static_cast<std::size_t>(std::min_element(fit_.begin() + static_cast<long>(bounds[to]),
                                                  fit_.begin() + static_cast<long>(bounds[to + 1])) -
                                 fit_.begin());
    pop_[worst] = bs[k];
    fit_[worst] = bf[k];
    fc_[worst] = bc[k];
  }
}

// The answer from the final population: its best (under the requirement, a force-closure
// grasp found anywhere in the run first), polished if asked.
void GeneticAlgorithm::finish_result(const GraspQuality& q) {
  GAResult& r = result_;
  const bool need_fc = q.requires_force_closure();
  const std::size_t b = static_cast<std::size_t>(std::max_element(fit_.begin(), fit_.end()) - fit_.begin());
  r.best_s = pop_[b];
  r.best_q = fit_[b];
  bool best_fc = fc_[b] != 0;
  r.ga_q = r.best_q;
  r.polish_evaluations = 0;
  if (need_fc && best_fc_f_ > 0.0 && !best_fc) {
    r.best_s = best_fc_s_;
    r.best_q = best_fc_f_;
    best_fc = true;
  }
  if (cfg_.polish && r.best_q > 0.0) polish_elites(q, best_fc);
  r.force_closure = best_fc;
  r.force_closure_found = best_fc_f_ > 0.0 || best_fc;
  if (need_fc && !best_fc && r.best_q > 0.0) {
    r.best_q = q(r.best_s);  // the objective was the penalised Q: report Q itself
    ++r.evaluations;
  }
}

// One sweep: each finger in turn is moved to the best of its start samples (in range, tip
// fitting: GraspQuality::samples_to_start) with the other three held, if that improves the
// objective. The fitness along those samples is the finger's profile; its other peaks (a
// sample no worse than its neighbours in the list, more than elite_separation from where
// the finger is) are where a better grasp may lie once the other fingers follow: the best
// polish_alternatives of them are polished (all four genes) and the best result taken if
// it improves the grasp. Returns whether the grasp changed. A finger's candidates are
// evaluated together (fitness_batch).
bool GeneticAlgorithm::sweep(const GraspQuality& q, GraspParams& s, double& f, bool& fc, long long& evaluations) {
  const double n = static_cast<double>(q.contour().size());
  const bool need_fc = q.requires_force_closure();
  bool moved = false;
  for (int g = 0; g < 4; ++g) {
    const std::vector<int>& cand = q.samples_to_start(g);
    const std::size_t m = cand.size();
    if (m == 0) continue;
    sweep_s_.resize(m);
    sweep_f_.resize(m);
    sweep_fc_.resize(m);
    for (std::size_t j = 0; j < m; ++j) {
      sweep_s_[j] = s;
      sweep_s_[j][static_cast<std::size_t>(g)] = static_cast<double>(cand[j]) / n;
    }
    q.fitness_batch(sweep_s_.data(), m, sweep_f_.data(), sweep_fc_.data());
    evaluations += static_cast<long long>(m);
    std::size_t best = m;
    double best_f = f;
    for (std::size_t j = 0; j < m; ++j)
      if (polish_takes(need_fc, sweep_f_[j], sweep_fc_[j] != 0, best_f, fc)) best_f = sweep_f_[j], best = j;
    if (best < m) {
      s = sweep_s_[best];
      f = best_f;
      fc = sweep_fc_[best] != 0;
      moved = true;
    }
    if (cfg_.polish_alternatives > 0 && polish_peaks(q, g, s, f, fc, evaluations)) moved = true;
  }
  return moved;
}

// The alternatives of finger g's profile in sweep_s_/sweep_f_ (see sweep): polished from
// the best polish_alternatives peaks; s takes the best result if it beats f.
bool GeneticAlgorithm::polish_peaks(const GraspQuality& q, int g, GraspParams& s, double& f, bool& fc,
                                    long long& evaluations) {
  const std::size_t m = sweep_s_.size(), gi = static_cast<std::size_t>(g);
  peaks_.clear();
  for (std::size_t j = 0; j < m; ++j) {
    const double fj = sweep_f_[j];
    if (!(fj > 0.0) || (j > 0 && sweep_f_[j - 1] > fj) || (j + 1 < m && sweep_f_[j + 1] > fj)) continue;
    if (std::abs(periodic_diff(sweep_s_[j][gi], s[gi])) > cfg_.elite_separation) peaks_.emplace_back(fj, j);
  }
  const std::size_t take = std::min(peaks_.size(), static_cast<std::size_t>(cfg_.polish_alternatives));
  std::partial_sort(
      peaks_.begin(), peaks_.begin() + static_cast<long>(take), peaks_.end(),
      [](const auto& a, const auto& b) { return a.first > b.first || (a.first == b.first && a.second < b.second); });
  bool improved = false;
  for (std::size_t t = 0; t < take; ++t) {
    GraspParams c = sweep_s_[peaks_[t].second];
    double cf = peaks_[t].first;
    bool cfc = sweep_fc_[peaks_[t].second] != 0;
    polish(q, c, cf, cfc, evaluations);
    if (polish_takes(q.requires_force_closure(), cf, cfc, f, fc)) {
      s = c;
      f = cf;
      fc = cfc;
      improved = true;
    }
  }
  return improved;
}

// Polishes the best and up to polish_elites - 1 more of the final population, in order of
// fitness, each differing from every one taken so far (some contact more than
// elite_separation apart in s); the best of them is the answer.
void GeneticAlgorithm::polish_elites(const GraspQuality& q, bool& best_fc) {
  GAResult& r = result_;
  const bool need_fc = q.requires_force_closure();
  const std::size_t P = pop_.size();
  // Under the requirement the answer is ranked by (force closure, objective): a force-closure
  // grasp found anywhere in the run beats every grasp that is not.
  auto better = [&](bool fa, double qa, bool fb, double qb) { return need_fc && fa != fb ? fa : qa > qb; };
  std::array<GraspParams, 64> start;
  std::array<double, 64> start_f;
  std::array<bool, 64> start_fc;
  std::size_t n_start = 0;
  start[n_start] = r.best_s, start_f[n_start] = r.best_q, start_fc[n_start] = best_fc, ++n_start;
  const std::size_t want = static_cast<std::size_t>(std::clamp(cfg_.polish_elites, 1, 64));
  if (want > 1) {
    std::vector<std::size_t>& idx = order_;  // the island bounds are no longer needed
    idx.resize(P);
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(),
              [&](std::size_t x, std::size_t y) { return fit_[x] > fit_[y] || (fit_[x] == fit_[y] && x < y); });
    for (std::size_t j = 0; j < P && n_start < want; ++j) {
      const std::size_t i = idx[j];
      if (!(fit_[i] > 0.0)) break;
      bool distinct = true;
      for (std::size_t t = 0; distinct && t < n_start; ++t) {
        double d = 0.0;
        for (std::size_t g = 0; g < 4; ++g) d = std::max(d, std::abs(periodic_diff(pop_[i][g], start[t][g])));
        distinct = d > cfg_.elite_separation;
      }
      if (distinct) start[n_start] = pop_[i], start_f[n_start] = fit_[i], start_fc[n_start] = fc_[i] != 0, ++n_start;
    }
  }
  for (std::size_t t = 0; t < n_start; ++t) {
    polish(q, start[t], start_f[t], start_fc[t], r.polish_evaluations);
    if (t == 0 || better(start_fc[t], start_f[t], best_fc, r.best_q)) {
      r.best_s = start[t];
      r.best_q = start_f[t];
      best_fc = start_fc[t];
    }
  }
  for (int k = 0; k < cfg_.polish_sweeps; ++k) {
    if (!sweep(q, r.best_s, r.best_q, best_fc, r.polish_evaluations)) break;
    polish(q, r.best_s, r.best_q, best_fc, r.polish_evaluations);
  }
  r.polished_elites = static_cast<int>(n_start);
  r.evaluations += r.polish_evaluations;
}

}  // namespace vgrasp
