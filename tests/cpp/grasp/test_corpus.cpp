// The GA held against the exhaustive reference on a fixed subset of the shape corpus
// (tests/shape_corpus.py; outlines written into tests/data/corpus_subset.txt by
// bench/corpus_eval.py): N = 128, the same constraints (force closure where the preset
// requires it), 10 seeds per shape, with the default and the paper presets. The whole
// corpus is bench/bench_plan.py --corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/config.h"
#include "grasp/exhaustive.h"
#include "grasp/ga.h"
#include "grasp/quality.h"
#include "hand/hand_model.h"

using namespace vgrasp;

namespace {

struct CorpusShape {
  std::string name;
  Polygon outline;
  Vec2 centre;
};

std::vector<CorpusShape> read_subset() {
  std::ifstream in(std::string(VGRASP_TEST_DATA_DIR) + "/corpus_subset.txt");
  std::vector<CorpusShape> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream head(line);
    CorpusShape s;
    std::size_t n = 0;
    head >> s.name >> n >> s.centre.x() >> s.centre.y();
    for (std::size_t i = 0; i < n && std::getline(in, line); ++i) {
      std::istringstream pt(line);
      double x, y;
      pt >> x >> y;
      s.outline.emplace_back(x, y);
    }
    out.push_back(std::move(s));
  }
  return out;
}

void run_preset(const std::string& preset, bool worst_target) {
  const std::vector<CorpusShape> shapes = read_subset();
  ASSERT_GE(shapes.size(), 5u) << "tests/data/corpus_subset.txt is missing or short";
  Config cfg;
  apply_quality_preset(cfg.quality, preset);
  apply_ga_preset(cfg.ga, preset);
  GeneticAlgorithm ga(cfg.ga);
  int runs = 0, pass = 0;
  double worst = 1e9;
  std::printf("preset %s: GA / exhaustive (N = 128, force closure %s)\n", preset.c_str(),
              cfg.quality.require_force_closure ? "required" : "not required");
  for (const CorpusShape& s : shapes) {
    SCOPED_TRACE(s.name);
    const GraspQuality q(
        Contour::from_outline(s.outline, s.centre, cfg.vision.sample_spacing_px, cfg.vision.normal_width_px),
        Hand::for_frame(0, 0, 640, 480, cfg.hand), cfg.quality);
    const ExhaustiveResult ex = exhaustive_search(q, 128, cfg.quality.require_force_closure);
    ASSERT_GT(ex.best_q, 0.0);
    std::printf("  %-14s exhaustive %.5f%s:", s.name.c_str(), ex.best_q, ex.force_closure ? " (fc)" : "");
    for (unsigned long long seed = 1; seed <= 10; ++seed) {
      const GAResult& r = ga.run(q, seed);
      const GraspEvaluation e = q.evaluate(r.best_s);
      const double ratio = e.Q / ex.best_q;
      std::printf(" %.3f", ratio);
      ++runs;
      pass += ratio >= 0.98;
      worst = std::min(worst, ratio);
      if (ex.force_closure) {
        EXPECT_GT(e.epsilon, 0.0) << "seed " << seed << ": the plan is not force closure";
      }
    }
    std::printf("\n");
  }
  std::printf("  %d of %d runs >= 0.98, worst %.4f\n", pass, runs, worst);
  EXPECT_GE(pass, 0.95 * runs);
  if (worst_target) {
    EXPECT_GE(worst, 0.95);
  }
}

}  // namespace

TEST(GACorpus, DefaultPresetReachesTheOptimum) { run_preset("default", true); }
// The paper's single population: the same targets since the polish sweeps with their
// alternatives (before them, one seed in ten on gear_coarse stayed in a basin at 0.33 of
// the optimum).
TEST(GACorpus, PaperPresetReachesTheOptimum) { run_preset("paper", true); }

// A T whose best grasp moves one finger from one arm to the other with the other three
// following by a few samples (a shape of the corpus drawn with seed 2, not in the subset):
// without the sweeps' alternatives most seeds keep the first grasp, about 2.5 % worse; with
// them every seed reaches the better one.
TEST(GACorpus, SweepAlternativesReachTheGraspTheOtherFingersMustFollow) {
  const Polygon letter_t = {{239.25193792083374, 260.1640997581168},  {291.59958532921326, 242.89819009214696},
                            {326.13140466115294, 347.593484908906},   {378.4790520695325, 330.3275752429362},
                            {343.94723273759274, 225.63228042617712}, {396.2948801459723, 208.36637076020727},
                            {379.02897048000244, 156.01872335182776}, {221.9860282548639, 207.8164523497373}};
  Config cfg;
  const GraspQuality q(
      Contour::from_outline(letter_t, Vec2(319.5, 239.5), cfg.vision.sample_spacing_px, cfg.vision.normal_width_px),
      Hand::for_frame(0, 0, 640, 480, cfg.hand), cfg.quality);
  std::vector<double> with, without;
  for (int alternatives : {2, 0}) {
    GAConfig g = cfg.ga;
    g.polish_alternatives = alternatives;
    GeneticAlgorithm ga(g);
    for (unsigned long long seed = 1; seed <= 10; ++seed)
      (alternatives ? with : without).push_back(ga.run(q, seed).best_q);
  }
  const double best =
      std::max(*std::max_element(with.begin(), with.end()), *std::max_element(without.begin(), without.end()));
  const auto below = [best](const std::vector<double>& v) {
    return std::count_if(v.begin(), v.end(), [best](double x) { return x < 0.99 * best; });
  };
  EXPECT_GE(below(without), 3) << "the premise: without the alternatives seeds stay in the worse grasp";
  EXPECT_EQ(below(with), 0);
}
