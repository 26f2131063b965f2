// §5.1 genetic algorithm: periodic operators, determinism, elitism, bookkeeping, and the
// GA held against the exhaustive reference on the paper's nine objects.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "../test_support.h"
#include "core/errors.h"
#include "core/rng.h"
#include "grasp/exhaustive.h"
#include "grasp/ga.h"
#include "grasp/planner.h"
#include "grasp/quality.h"
#include "hand/hand_model.h"
#include "sim/objects.h"
#include "vision/image_io.h"

using namespace vgrasp;

namespace {

/// Circle of radius 100 about (320, 240) with the default hand of a 640x480 frame.
GraspQuality circle_quality() {
  const Vec2 c(320, 240);
  return GraspQuality(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                      Hand::for_frame(0, 0, 640, 480));
}

/// A rendered object analysed by the planner's vision, with the default hand of its image.
GraspQuality object_quality(const std::string& name) {
  const RenderedObject ro = render_object(object_spec(name).outline_mm);
  Planner planner;
  Contour contour = planner.analyse(to_grey(ro.image), ro.centroid_px);
  return GraspQuality(std::move(contour), Hand::for_frame(0, 0, 640, 480));
}

void expect_in_unit(const GraspParams& s) {
  for (double x : s) {
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------
// Operators

TEST(GAOperators, CrossoverPointSemantics) {
  const GraspParams a = {0.1, 0.2, 0.3, 0.4}, b = {0.6, 0.7, 0.8, 0.9};
  GraspParams c1, c2;
  GeneticAlgorithm::crossover(a, b, 0, c1, c2);
  EXPECT_EQ(c1, (GraspParams{0.1, 0.7, 0.8, 0.9}));  // first gene from a, the rest from b
  EXPECT_EQ(c2, (GraspParams{0.6, 0.2, 0.3, 0.4}));
  GeneticAlgorithm::crossover(a, b, 1, c1, c2);
  EXPECT_EQ(c1, (GraspParams{0.1, 0.2, 0.8, 0.9}));
  EXPECT_EQ(c2, (GraspParams{0.6, 0.7, 0.3, 0.4}));
  GeneticAlgorithm::crossover(a, b, 2, c1, c2);
  EXPECT_EQ(c1, (GraspParams{0.1, 0.2, 0.3, 0.9}));
  EXPECT_EQ(c2, (GraspParams{0.6, 0.7, 0.8, 0.4}));
}

TEST(GAOperators, InterpolationIsThePeriodicMidpoint) {
  GraspParams m = GeneticAlgorithm::interpolate({0.2, 0.4, 0.0, 0.9}, {0.4, 0.2, 0.5, 0.3});
  EXPECT_NEAR(m[0], 0.3, 1e-15);
  EXPECT_NEAR(m[1], 0.3, 1e-15);
  EXPECT_TRUE(std::abs(m[2] - 0.25) < 1e-15 || std::abs(m[2] - 0.75) < 1e-15) << m[2];  // antipodal: either
  EXPECT_NEAR(m[3], 0.1, 1e-15);  // 0.9 and 0.3 are 0.4 apart through 0: the midpoint is 0.1, not 0.6
  // Across the seam: 0.95 and 0.05 meet at 0 (1 wraps to 0).
  for (const auto& ab : {std::pair<double, double>{0.95, 0.05}, {0.05, 0.95}, {0.999, 0.001}, {0.75, 0.25 + 1e-9}}) {
    m = GeneticAlgorithm::interpolate({ab.first, 0, 0, 0}, {ab.second, 0, 0, 0});
    EXPECT_GE(m[0], 0.0);
    EXPECT_LT(m[0], 1.0);
    if (ab.first > 0.9 || ab.second > 0.9) {
      EXPECT_LT(std::abs(periodic_diff(m[0], 0.0)), 1e-12) << ab.first << " " << ab.second;
    }
  }
  m = GeneticAlgorithm::interpolate({0.95, 0.5, 0.5, 0.5}, {0.05, 0.5, 0.5, 0.5});
  EXPECT_TRUE(m[0] == 0.0 || std::abs(periodic_diff(m[0], 0.0)) < 1e-12);
  EXPECT_LT(m[0], 1.0);
  EXPECT_EQ(m[1], 0.5);
}

TEST(GAOperators, ExtrapolationWraps) {
  GraspParams z = GeneticAlgorithm::extrapolate({0.02, 0.5, 0.98, 0.3}, {0.1, 0.4, 0.02, 0.3}, 0.5);
  EXPECT_NEAR(z[0], 0.98, 1e-12);  // 0.02 + 0.5 (0.02 - 0.1) = -0.02 -> 0.98
  EXPECT_NEAR(z[1], 0.55, 1e-12);
  EXPECT_NEAR(z[2], 0.96, 1e-12);  // 0.98 is 0.04 behind 0.02 through 0: moves further back
  EXPECT_EQ(z[3], 0.3);
  z = GeneticAlgorithm::extrapolate({0.02, 0.5, 0.5, 0.5}, {0.98, 0.5, 0.5, 0.5}, 1.0);
  EXPECT_NEAR(z[0], 0.06, 1e-12);
  z = GeneticAlgorithm::extrapolate({0.999, 0.5, 0.5, 0.5}, {0.9, 0.5, 0.5, 0.5}, 2.0);
  EXPECT_NEAR(z[0], 0.197, 1e-12);  // 0.999 + 0.198 = 1.197 -> 0.197
  expect_in_unit(z);
}

TEST(GAOperators, MutationStaysInUnitInterval) {
  Rng rng(3);
  double max_step = 0;
  for (int n = 0; n < 20000; ++n) {
    const GraspParams a = {0.999, 0.0005, 0.9999999999, 0.0};
    const GraspParams big = GeneticAlgorithm::mutate(a, 0.7, rng);
    for (double x : big) {
      ASSERT_GE(x, 0.0);
      ASSERT_LT(x, 1.0);
    }
    const GraspParams small = GeneticAlgorithm::mutate(a, 0.001, rng);
    for (std::size_t i = 0; i < 4; ++i) {
      ASSERT_GE(small[i], 0.0);
      ASSERT_LT(small[i], 1.0);
      max_step = std::max(max_step, std::abs(periodic_diff(small[i], a[i])));
    }
  }
  // The step is sigma-sized along the shortest arc, not a jump across the interval.
  EXPECT_LT(max_step, 0.001 * 7);
  EXPECT_GT(max_step, 0.001 * 2);
}

TEST(GAOperators, MutationStepHasTheConfiguredSigma) {
  Rng rng(5);
  const double sigma = 0.02;
  double sum = 0, sum2 = 0;
  const int n = 50000;
  for (int k = 0; k < n; ++k) {
    const GraspParams c = GeneticAlgorithm::mutate({0.5, 0.5, 0.5, 0.5}, sigma, rng);
    for (double x : c) {
      sum += x - 0.5;
      sum2 += (x - 0.5) * (x - 0.5);
    }
  }
  const double mean = sum / (4.0 * n), sd = std::sqrt(sum2 / (4.0 * n) - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5e-4);
  EXPECT_NEAR(sd, sigma, 0.02 * sigma);
}

TEST(GAOperators, OperatorsEqualTheirGeneByGeneDefinitionsToTheBit) {
  // The operators work on two genes per register; each gene must come out as wrap01 and
  // periodic_diff (core/geometry.h) give it, one gene at a time.
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  Rng rng(11);
  const double edges[] = {
      0.0,    0.5, 0.25, 0.75, std::nextafter(1.0, 0.0), std::nextafter(0.5, 0.0), std::nextafter(0.5, 1.0),
      1e-300, 0.1, 0.9};
  auto gene = [&]() { return rng.below(3) == 0 ? edges[rng.below(10)] : rng.uniform(); };
  for (int n = 0; n < 200000; ++n) {
    GraspParams a, b;
    for (std::size_t i = 0; i < 4; ++i) a[i] = gene(), b[i] = gene();
    const double beta = n % 5 == 0 ? 2.5 : 0.5;
    const double sigma = n % 7 == 0 ? 3.0 : 0.03;  // 3.0: steps beyond [-1, 2) take the general path
    const GraspParams in = GeneticAlgorithm::interpolate(a, b), ex = GeneticAlgorithm::extrapolate(a, b, beta);
    Rng r2 = rng;
    const GraspParams mu = GeneticAlgorithm::mutate(a, sigma, rng);
    GraspParams c1, c2;
    const int point = n % 3;
    GeneticAlgorithm::crossover(a, b, point, c1, c2);
    for (std::size_t i = 0; i < 4; ++i) {
      ASSERT_TRUE(same(in[i], wrap01(b[i] + 0.5 * periodic_diff(a[i], b[i])))) << n << " " << i;
      ASSERT_TRUE(same(ex[i], wrap01(a[i] + beta * periodic_diff(a[i], b[i])))) << n << " " << i;
      ASSERT_TRUE(same(mu[i], wrap01(a[i] + sigma * r2.normal_ziggurat()))) << n << " " << i;
      ASSERT_TRUE(same(c1[i], static_cast<int>(i) <= point ? a[i] : b[i]));
      ASSERT_TRUE(same(c2[i], static_cast<int>(i) <= point ? b[i] : a[i]));
    }
  }
}

// ---------------------------------------------------------------------------------
// Runs

TEST(GARun, SameSeedSameResultDifferentSeedDifferentRun) {
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga;
  const GAResult a = ga.run(q, 7);
  const GAResult b = ga.run(q, 7);
  GeneticAlgorithm other;
  const GAResult c = other.run(q, 7);
  for (const GAResult* r : {&b, &c}) {
    EXPECT_EQ(r->best_s, a.best_s);
    EXPECT_EQ(r->best_q, a.best_q);
    EXPECT_EQ(r->history_best, a.history_best);
    EXPECT_EQ(r->history_mean, a.history_mean);
    EXPECT_EQ(r->evaluations, a.evaluations);
    EXPECT_EQ(r->operator_counts, a.operator_counts);
  }
  const GAResult d = ga.run(q, 8);
  EXPECT_NE(d.history_mean, a.history_mean);
  EXPECT_TRUE(d.best_s != a.best_s || d.history_best != a.history_best);
  // The configured seed is the default of run(q).
  GAConfig cfg;
  cfg.random_seed = 7;
  GeneticAlgorithm seeded(cfg);
  EXPECT_EQ(seeded.run(q).best_s, a.best_s);
}

TEST(GARun, EverySimdPathRunsTheSameGA) {
  // The whole run, the force-closure objective and the polish included, is the same on the
  // scalar, AVX2 and AVX-512 paths of the batched Q (those this processor has): the same
  // best grasp, histories and evaluation counts to the bit, on an outline of the paper's.
  const GraspQuality q = object_quality("star");
  GAResult want;
  test::for_each_simd_path([&](SimdPath p) {
    GeneticAlgorithm ga;
    const GAResult r = ga.run(q, 11);
    if (p == SimdPath::Scalar) {
      want = r;
      EXPECT_GT(r.best_q, 0.0);
      return;
    }
    EXPECT_EQ(std::memcmp(r.best_s.data(), want.best_s.data(), sizeof r.best_s), 0);
    EXPECT_EQ(std::memcmp(&r.best_q, &want.best_q, sizeof r.best_q), 0);
    EXPECT_EQ(r.history_best, want.history_best);
    EXPECT_EQ(r.history_mean, want.history_mean);
    EXPECT_EQ(r.evaluations, want.evaluations);
    EXPECT_EQ(r.force_closure, want.force_closure);
  });
}

TEST(GARun, ElitismKeepsTheBestAndHistoryIsNonDecreasing) {
  const GraspQuality q = object_quality("star");
  GeneticAlgorithm ga;
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL}) {
    const GAResult& r = ga.run(q, seed);
    ASSERT_EQ(r.history_best.size(), 101u);
    ASSERT_EQ(r.history_mean.size(), 101u);
    for (std::size_t g = 1; g < r.history_best.size(); ++g)
      ASSERT_GE(r.history_best[g], r.history_best[g - 1]) << "generation " << g << " seed " << seed;
    for (std::size_t g = 0; g < r.history_best.size(); ++g) ASSERT_LE(r.history_mean[g], r.history_best[g] + 1e-15);
    EXPECT_EQ(r.ga_q, r.history_best.back());
    EXPECT_GE(r.best_q, r.ga_q);  // the polish only accepts improvements
    EXPECT_EQ(r.best_q, q(r.best_s));
    EXPECT_GT(r.best_q, 0.0);
    EXPECT_GT(r.best_q, r.history_best.front());  // it does improve on the initial population
    expect_in_unit(r.best_s);
  }
}

TEST(GARun, WithoutElitismBestIsOfTheFinalPopulation) {
  GAConfig cfg;
  cfg.elitism = false;
  cfg.generations = 30;
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 4);
  ASSERT_EQ(r.history_best.size(), 31u);
  EXPECT_EQ(r.ga_q, r.history_best.back());
  EXPECT_EQ(r.best_q, q(r.best_s));
}

TEST(GARun, OperatorCountsAddUpToTheChildren) {
  const GraspQuality q = circle_quality();
  for (bool elitism : {true, false}) {
    SCOPED_TRACE(elitism ? "elitism" : "no elitism");
    GAConfig cfg;
    cfg.population = 51;  // odd, so that a crossover's second child may not fit
    cfg.generations = 20;
    cfg.elitism = elitism;
    GeneticAlgorithm ga(cfg);
    const GAResult& r = ga.run(q, 9);
    // One elite per island is carried over (the default preset runs several islands).
    const long long children = static_cast<long long>(cfg.generations) * (cfg.population - (elitism ? r.islands : 0));
    const long long total = std::accumulate(r.operator_counts.begin(), r.operator_counts.end(), 0LL);
    EXPECT_EQ(total, children) << "operator_counts are documented as children made by each operator";
    for (long long n : r.operator_counts) EXPECT_GT(n, 0);
    // Every child but a replicated one is evaluated, and so is the initial population.
    EXPECT_EQ(r.evaluations - r.polish_evaluations, cfg.population + children - r.operator_counts[0]);
  }
}

TEST(GARun, CrossoverOnlyCountsBothChildren) {
  GAConfig cfg;
  cfg.population = 10;
  cfg.generations = 5;
  cfg.elitism = false;
  cfg.rate_replication = cfg.rate_mutation = cfg.rate_interpolation = cfg.rate_extrapolation = 0.0;
  cfg.rate_crossover = 1.0;
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 1);
  EXPECT_EQ(r.evaluations - r.polish_evaluations, 10 + 5 * 10);
  EXPECT_EQ(r.operator_counts[static_cast<std::size_t>(GAOperator::Crossover)], 5 * 10)
      << "5 generations of 10 children, all made by crossover";
}

TEST(GARun, ReplicationOnlyEvaluatesNothingNew) {
  GAConfig cfg;
  cfg.population = 20;
  cfg.generations = 6;
  cfg.rate_crossover = cfg.rate_mutation = cfg.rate_interpolation = cfg.rate_extrapolation = 0.0;
  cfg.rate_replication = 1.0;
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 1);
  EXPECT_EQ(r.evaluations - r.polish_evaluations, 20);
  EXPECT_EQ(r.operator_counts[0], 6 * (20 - r.islands));  // all but the islands' elites
  // Replication cannot create anything new: the best never changes.
  for (double b : r.history_best) EXPECT_EQ(b, r.history_best.front());
}

TEST(GARun, EvaluationsOfTheDefaultRun) {
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga;
  const GAResult& r = ga.run(q, 1);
  EXPECT_EQ(r.islands, 4);
  EXPECT_EQ(r.evaluations - r.polish_evaluations, 200 + 100LL * (200 - r.islands) - r.operator_counts[0]);
  EXPECT_GT(r.evaluations, 100LL * 150);
  // The paper preset: one population, one elite, the polish of the best alone.
  GAConfig paper;
  apply_ga_preset(paper, "paper");
  GeneticAlgorithm pga(paper);
  const GAResult& pr = pga.run(q, 1);
  EXPECT_EQ(pr.islands, 1);
  EXPECT_EQ(pr.polished_elites, 1);
  EXPECT_EQ(pr.evaluations - pr.polish_evaluations, 200 + 100LL * 199 - pr.operator_counts[0]);
}

TEST(GARun, ZeroGenerationsGiveTheBestOfTheInitialPopulation) {
  GAConfig cfg;
  cfg.generations = 0;
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 1);
  ASSERT_EQ(r.history_best.size(), 1u);
  EXPECT_EQ(r.evaluations - r.polish_evaluations, 200);
  EXPECT_EQ(r.ga_q, r.history_best[0]);
  EXPECT_EQ(r.best_q, q(r.best_s));
}

TEST(GARun, PolishOnlyImprovesAndIsSwitchable) {
  const GraspQuality q = object_quality("triangle");
  GAConfig off;
  off.polish = false;
  GAConfig compass;  // the compass search alone (the sweeps have their own test)
  compass.polish_sweeps = 0;
  GeneticAlgorithm plain(off), polished(compass);
  for (unsigned long long seed : {1ULL, 2ULL, 3ULL, 4ULL}) {
    const GAResult a = plain.run(q, seed);
    EXPECT_EQ(a.best_q, a.ga_q);
    EXPECT_EQ(a.polish_evaluations, 0);
    const GAResult b = polished.run(q, seed);
    EXPECT_EQ(b.ga_q, a.ga_q) << "the polish runs after the GA and does not change it";
    EXPECT_GE(b.best_q, b.ga_q);
    EXPECT_EQ(b.best_q, q(b.best_s));
    EXPECT_GT(b.polish_evaluations, 0);
    EXPECT_LE(b.polish_evaluations, b.polished_elites * 5 * 20 * 8)
        << "at most 5 step sizes x 20 sweeps x 8 moves per elite";
    EXPECT_EQ(b.evaluations, a.evaluations + b.polish_evaluations);
  }
}

// The sweeps after the polish: they only add improvements to the same GA run, and where
// they stop no single finger moved to another of its start samples improves the grasp
// (with the default alternatives and without them).
TEST(GARun, SweepsOnlyImproveAndEndWhereNoFingerAloneCanDoBetter) {
  for (const char* name : {"triangle", "cross", "star"}) {
    SCOPED_TRACE(name);
    const GraspQuality q = object_quality(name);
    GAConfig none, many;
    none.polish_sweeps = 0;
    many.polish_sweeps = 100;  // until a sweep changes nothing (its alternatives included)
    for (int alternatives : {0, 2}) {
      many.polish_alternatives = alternatives;
      GeneticAlgorithm a_ga(none), b_ga(many);
      for (unsigned long long seed : {1ULL, 2ULL, 3ULL}) {
        const GAResult a = a_ga.run(q, seed);
        const GAResult b = b_ga.run(q, seed);
        EXPECT_EQ(b.ga_q, a.ga_q) << "the sweeps run after the GA";
        EXPECT_GE(b.best_q, a.best_q);
        if (a.force_closure) {
          EXPECT_TRUE(b.force_closure) << "the sweeps never give up force closure";
        }
        EXPECT_GT(b.polish_evaluations, a.polish_evaluations);
        bool fc = false;
        const double f = q.fitness(b.best_s, &fc);
        EXPECT_EQ(f, b.best_q);
        const double n = static_cast<double>(q.contour().size());
        for (int g = 0; g < 4; ++g)
          for (int k : q.samples_to_start(g)) {
            GraspParams c = b.best_s;
            c[static_cast<std::size_t>(g)] = k / n;
            ASSERT_LE(q.fitness(c), f) << "finger " << g << " at sample " << k;
          }
      }
    }
  }
}

TEST(GARun, RangeInitialisationStartsInsideTheRanges) {
  GAConfig cfg;
  cfg.generations = 0;
  const GraspQuality q = circle_quality();
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 3);
  EXPECT_GT(r.history_mean[0], 0.0);
  for (std::size_t i = 0; i < 4; ++i) {
    const double rho = q.hand().fingers[i].range.ratio(q.contour().point_at(r.best_s[i]));
    EXPECT_LT(rho, 1.0) << i;
  }
  // Uniform initialisation on the same problem: a much weaker start.
  cfg.init = "uniform";
  GeneticAlgorithm uni(cfg);
  EXPECT_LT(uni.run(q, 3).history_mean[0], r.history_mean[0]);
}

TEST(GARun, AllZeroFitnessStillRuns) {
  // Ranges far from the object: Q = 0 everywhere; selection falls back to uniform.
  const Vec2 c(320, 240);
  HandConfig hc;
  for (std::size_t i = 0; i < 4; ++i) {
    hc.fingers[i].range_centre_px = Vec2(5000 + 100.0 * i, 5000);
    hc.fingers[i].range_polygon_px = test::square_polygon(Vec2(5000 + 100.0 * i, 5000), 20);
  }
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480, hc));
  for (int f = 0; f < 4; ++f) EXPECT_TRUE(q.samples_in_range(f).empty());
  GAConfig cfg;
  cfg.generations = 10;
  GeneticAlgorithm ga(cfg);
  const GAResult& r = ga.run(q, 1);
  EXPECT_EQ(r.best_q, 0.0);
  for (double b : r.history_best) EXPECT_EQ(b, 0.0);
  expect_in_unit(r.best_s);
}

TEST(GARun, RejectsBadConfiguration) {
  GAConfig cfg;
  cfg.population = 1;
  EXPECT_THROW(GeneticAlgorithm{cfg}, ConfigError);
  GAConfig zero;
  zero.rate_replication = zero.rate_crossover = zero.rate_mutation = zero.rate_interpolation = zero.rate_extrapolation =
      0;
  EXPECT_THROW(GeneticAlgorithm{zero}, ConfigError);
  GAConfig neg;
  neg.rate_mutation = -1;
  EXPECT_THROW(GeneticAlgorithm{neg}, ConfigError);
}

// ---------------------------------------------------------------------------------
// GA against the exhaustive reference (§5.1), N = 96 samples per finger.

TEST(GAvsExhaustive, NineObjectsN96TenSeeds) {
  constexpr int kN = 96;  // exhaustive samples per finger, s = k / 96
  constexpr int kSeeds = 10;
  std::printf("GA (default GAConfig, polish included) vs exhaustive search, N = %d samples per finger, seeds 1..%d\n",
              kN, kSeeds);
  std::printf("%-10s %12s %12s %12s %12s %8s %14s\n", "object", "exhaustive", "GA median", "GA min", "GA max", "pass",
              "before polish");
  GeneticAlgorithm ga;
  for (const std::string& name : object_names()) {
    SCOPED_TRACE(name);
    const GraspQuality q = object_quality(name);
    // Under the same constraints: the default requires force closure where one exists.
    const ExhaustiveResult ex = exhaustive_search(q, kN, q.requires_force_closure());
    ASSERT_GT(ex.best_q, 0.0) << "no feasible grasp on the exhaustive grid";
    std::vector<double> qs;
    int pass = 0, pass_ga_only = 0;
    for (int seed = 1; seed <= kSeeds; ++seed) {
      const GAResult& r = ga.run(q, static_cast<unsigned long long>(seed));
      qs.push_back(r.best_q);
      if (r.best_q >= 0.98 * ex.best_q) ++pass;
      if (r.ga_q >= 0.98 * ex.best_q) ++pass_ga_only;
    }
    std::printf("%-10s %12.5f %12.5f %12.5f %12.5f %5d/%d %11d/%d\n", name.c_str(), ex.best_q, test::median(qs),
                *std::min_element(qs.begin(), qs.end()), *std::max_element(qs.begin(), qs.end()), pass, kSeeds,
                pass_ga_only, kSeeds);
    if (pass < 8) {
      std::printf("%-10s per seed:", name.c_str());
      for (double x : qs) std::printf(" %.5f", x);
      std::printf("  (threshold %.5f)\n", 0.98 * ex.best_q);
    }
    EXPECT_GE(pass, 8) << name << ": GA best_q >= 0.98 x exhaustive (" << ex.best_q << ") on only " << pass << " of "
                       << kSeeds << " seeds";
  }
}
