// §5.1 the real-valued genetic algorithm that finds four contact parameters
// s = (s_0..s_3) in [0, 1)^4 maximising Q(s). Parameters in GAConfig; the population
// and scratch buffers live in the GeneticAlgorithm object and are reused, so repeated
// runs of the same size allocate nothing.
//
// Each child of a new generation comes from one operator drawn by its rate:
// replication, crossover (point p in {0,1,2}, two children), Gaussian mutation of all
// four genes, interpolation (periodic midpoint) or extrapolation s_x + beta (s_x - s_y)
// with f(s_x) > f(s_y) (falls back to mutation of s_x when the fitnesses are equal).
// Parents are drawn in proportion to fitness (uniformly when every fitness is zero),
// through an alias table (Walker/Vose) so that a draw costs one random number.
// Differences and averages follow the shortest arc; every result wraps into [0, 1).
//
// Around that core (docs/design-decisions.md, each switchable, all off in the `paper`
// preset): islands (ga.islands sub-populations evolving apart, the best of each migrating
// to the next every ga.migration_interval generations), a polish from the best few
// distinct elites (ga.polish_elites), and the objective GraspQuality::fitness, which
// under quality.require_force_closure prefers force-closure grasps.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/config.h"
#include "core/rng.h"
#include "grasp/quality.h"

namespace vgrasp {

enum class GAOperator { Replication = 0, Crossover, Mutation, Interpolation, Extrapolation };

struct GAResult {
  GraspParams best_s{};
  double best_q = 0.0;
  std::vector<double> history_best;  ///< best Q of each population, initial one first
  std::vector<double> history_mean;  ///< mean Q of each population
  long long evaluations = 0;         ///< calls of Q (the polish's included)
  double ga_q = 0.0;                 ///< best Q of the final population, before the polish
  long long polish_evaluations = 0;
  std::array<long long, 5> operator_counts{};  ///< children made by each operator drawn (an extrapolation
                                               ///< that fell back to mutation counts as extrapolation)
  bool force_closure = false;        ///< best_s is force closure (only tested under quality.require_force_closure)
  bool force_closure_found = false;  ///< some individual evaluated was force closure (likewise)
  int islands = 1;                   ///< sub-populations used
  int polished_elites = 0;           ///< distinct elites the polish started from
};

class GeneticAlgorithm {
 public:
  explicit GeneticAlgorithm(const GAConfig& cfg = {});
  /// Runs the GA with the configured random seed.
  const GAResult& run(const GraspQuality& q) { return run(q, cfg_.random_seed); }
  /// Runs the GA with the given seed; the result refers to internal storage valid until the next run.
  const GAResult& run(const GraspQuality& q, unsigned long long seed);
  const GAConfig& config() const { return cfg_; }

  // Operators on the periodic space, public for tests.
  static void crossover(const GraspParams& a, const GraspParams& b, int point, GraspParams& c1, GraspParams& c2);
  static GraspParams mutate(const GraspParams& a, double sigma, Rng& rng);
  static GraspParams interpolate(const GraspParams& a, const GraspParams& b);
  static GraspParams extrapolate(const GraspParams& x, const GraspParams& y, double beta);

 private:
  // Selection within island [b, e) of the current population.
  int select(Rng& rng, std::size_t b, std::size_t e, bool all_zero) const;
  GraspParams random_individual(const GraspQuality& q, Rng& rng) const;
  bool build_selection(std::size_t b, std::size_t e);  // returns "every fitness is zero"
  struct AliasSlot;
  void pair_alias(AliasSlot* small, std::size_t& ns, AliasSlot* large, std::size_t& nl);
  void polish(const GraspQuality& q, GraspParams& s, double& f, bool& fc, long long& evaluations) const;
  // run's steps
  void start_result(int islands);
  void resize_buffers(std::size_t P);
  void record_generation();
  void evaluate(const GraspQuality& q, const std::vector<GraspParams>& pop, std::vector<double>& f,
                std::vector<unsigned char>& fc, std::size_t from, std::size_t to);
  void breed(Rng& rng, double sigma, const std::vector<std::size_t>& bounds);
  void migrate(const std::vector<std::size_t>& bounds);
  void finish_result(const GraspQuality& q);
  void polish_elites(const GraspQuality& q, bool& best_fc);
  bool sweep(const GraspQuality& q, GraspParams& s, double& f, bool& fc, long long& evaluations);
  bool polish_peaks(const GraspQuality& q, int g, GraspParams& s, double& f, bool& fc, long long& evaluations);

  GAConfig cfg_;
  std::array<std::uint64_t, 4> op_at_{};  // the cumulative operator rates 1..4 as thresholds on a uniform's 53 bits
  std::vector<GraspParams> pop_, next_;
  std::vector<double> fit_, next_fit_;
  std::vector<unsigned char> fc_, next_fc_;  // force closure of each individual (under the requirement)
  // Where each island's new children start in next_ (they run to the island's end).
  std::vector<std::size_t> children_from_;
  // Fitness-proportional selection in O(1) per draw: Walker's alias table, rebuilt per generation
  // (per island; alias_ holds population indices).
  std::vector<double> alias_prob_;
  std::vector<int> alias_;
  struct AliasSlot {  // an entry of the table's construction's work lists
    double p;
    int i;
  };
  std::vector<AliasSlot> small_, large_;
  std::vector<std::size_t> order_;
  // The sweep's candidates and their evaluation (one finger's samples at a time).
  std::vector<GraspParams> sweep_s_;
  std::vector<double> sweep_f_;
  std::vector<unsigned char> sweep_fc_;
  std::vector<std::pair<double, std::size_t>> peaks_;  // a finger's profile's other peaks (fitness, candidate)
  GAResult result_;
  // The best force-closure grasp evaluated in the run (fitness -1: none yet).
  GraspParams best_fc_s_{};
  double best_fc_f_ = -1.0;
};

}  // namespace vgrasp
