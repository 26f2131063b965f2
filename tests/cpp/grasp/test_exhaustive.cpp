// The exhaustive reference: its bound-and-prune search must find exactly what a plain
// loop over every in-range combination finds.
#include <gtest/gtest.h>

#include "../test_support.h"
#include "core/errors.h"
#include "grasp/exhaustive.h"
#include "grasp/planner.h"
#include "grasp/quality.h"
#include "hand/hand_model.h"
#include "sim/objects.h"

using namespace vgrasp;

namespace {

struct Brute {
  double best_q = 0;
  GraspParams best_s{};
  std::array<int, 4> candidates{};
  long long combinations = 0;
};

/// Every combination of in-range samples s = k / N, Q evaluated directly.
Brute brute_force(const GraspQuality& q, int N) {
  Brute b;
  std::array<std::vector<double>, 4> cand;
  for (std::size_t f = 0; f < 4; ++f) {
    for (int k = 0; k < N; ++k) {
      const double s = static_cast<double>(k) / N;
      if (q.hand().fingers[f].range.ratio(q.contour().point_at(s)) < 1.0) cand[f].push_back(s);
    }
    b.candidates[f] = static_cast<int>(cand[f].size());
  }
  b.combinations = 1;
  for (const auto& c : cand) b.combinations *= static_cast<long long>(c.size());
  for (double a : cand[0])
    for (double bb : cand[1])
      for (double c : cand[2])
        for (double d : cand[3]) {
          const GraspParams s = {a, bb, c, d};
          const double Q = q(s);
          if (Q > b.best_q) {
            b.best_q = Q;
            b.best_s = s;
          }
        }
  return b;
}

void compare(const GraspQuality& q, int N) {
  const ExhaustiveResult ex = exhaustive_search(q, N);
  const Brute b = brute_force(q, N);
  EXPECT_EQ(ex.samples, N);
  EXPECT_EQ(ex.candidates, b.candidates);
  EXPECT_EQ(ex.combinations, b.combinations);
  EXPECT_LE(ex.evaluations, ex.combinations);
  EXPECT_EQ(ex.best_q, b.best_q);
  if (b.best_q > 0) {
    EXPECT_EQ(q(ex.best_s), ex.best_q);
    for (double s : ex.best_s) {
      const double k = s * N;
      EXPECT_EQ(k, std::round(k)) << "best_s not on the grid";
    }
  }
}

}  // namespace

TEST(Exhaustive, MatchesBruteForceOnEveryObjectN16) {
  Planner planner;
  int feasible = 0;
  for (const std::string& name : object_names()) {
    SCOPED_TRACE(name);
    const RenderedObject ro = render_object(object_spec(name).outline_mm);
    const GraspQuality q(planner.analyse(to_grey(ro.image), ro.centroid_px), Hand::for_frame(0, 0, 640, 480));
    compare(q, 16);
    if (exhaustive_search(q, 16).best_q > 0) ++feasible;
  }
  EXPECT_GE(feasible, 5) << "too few objects with a feasible grasp on the 16-sample grid to test the pruning";
}

TEST(Exhaustive, MatchesBruteForceWhenEverySampleIsInRange) {
  // Circle with ranges that contain the whole object: 16^4 combinations, the bound does the work.
  const Vec2 c(320, 240);
  const Contour contour = Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0);
  Hand h;
  for (std::size_t i = 0; i < 4; ++i) {
    h.fingers[i].name = kFingerNames[i];
    h.fingers[i].range = FingerRange(c, test::square_polygon(c, 400));
    h.fingers[i].tip_radius = 10;
  }
  const GraspQuality q(contour, h);
  compare(q, 16);
  const ExhaustiveResult ex = exhaustive_search(q, 16);
  EXPECT_EQ(ex.combinations, 16LL * 16 * 16 * 16);
  EXPECT_LT(ex.evaluations, ex.combinations) << "the bound never pruned anything";
  // Relaxed model as well, and a finer grid.
  QualityConfig relaxed;
  relaxed.force_model = "relaxed";
  compare(GraspQuality(contour, h, relaxed), 20);
}

TEST(Exhaustive, DefaultHandOnCircleN24) {
  const Vec2 c(320, 240);
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480));
  compare(q, 24);
}

TEST(Exhaustive, NoCandidateMeansNoGrasp) {
  const Vec2 c(320, 240);
  HandConfig hc;
  hc.fingers[2].range_centre_px = Vec2(2000, 2000);
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480, hc));
  const ExhaustiveResult ex = exhaustive_search(q, 32);
  EXPECT_EQ(ex.candidates[2], 0);
  EXPECT_EQ(ex.best_q, 0.0);
  EXPECT_EQ(ex.evaluations, 0);
}

TEST(Exhaustive, RejectsTooFewSamples) {
  const Vec2 c(320, 240);
  const GraspQuality q(Contour::from_outline(test::circle_polygon(c, 100, 360), c, 1.0, 6.0),
                       Hand::for_frame(0, 0, 640, 480));
  EXPECT_THROW(exhaustive_search(q, 3), InputError);
  EXPECT_THROW(exhaustive_search(q, 0), InputError);
}
