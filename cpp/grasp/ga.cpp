#include "grasp/ga.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/errors.h"

namespace vgrasp {

GeneticAlgorithm::GeneticAlgorithm(const GAConfig& cfg) : cfg_(cfg) {
  if (cfg_.population < 2) throw ConfigError("ga.population: expected at least 2 individuals, got " + std::to_string(cfg_.population));
  if (cfg_.generations < 0) throw ConfigError("ga.generations: expected a non-negative count");
  const double r[5] = {cfg_.rate_replication, cfg_.rate_crossover, cfg_.rate_mutation, cfg_.rate_interpolation,
                       cfg_.rate_extrapolation};
  double total = 0;
  for (double x : r) {
    if (x < 0) throw ConfigError("ga.rate_*: rates must be non-negative");
    total += x;
  }
  if (!(total > 0)) throw ConfigError("ga.rate_*: at least one operator rate must be positive");
  double acc = 0;
  for (int i = 0; i < 5; ++i) op_cum_[static_cast<std::size_t>(i)] = (acc += r[i] / total);
  op_cum_[4] = 1.0;
  const std::size_t P = static_cast<std::size_t>(cfg_.population);
  pop_.reserve(P + 1);
  next_.reserve(P + 1);
  fit_.reserve(P + 1);
  next_fit_.reserve(P + 1);
  alias_prob_.reserve(P + 1);
  alias_.reserve(P + 1);
  small_.reserve(P + 1);
  large_.reserve(P + 1);
  result_.history_best.reserve(static_cast<std::size_t>(cfg_.generations) + 1);
  result_.history_mean.reserve(static_cast<std::size_t>(cfg_.generations) + 1);
}

void GeneticAlgorithm::crossover(const GraspParams& a, const GraspParams& b, int point, GraspParams& c1,
                                 GraspParams& c2) {
  for (int i = 0; i < 4; ++i) {
    const bool first = i <= point;
    c1[static_cast<std::size_t>(i)] = first ? a[static_cast<std::size_t>(i)] : b[static_cast<std::size_t>(i)];
    c2[static_cast<std::size_t>(i)] = first ? b[static_cast<std::size_t>(i)] : a[static_cast<std::size_t>(i)];
  }
}

GraspParams GeneticAlgorithm::mutate(const GraspParams& a, double sigma, Rng& rng) {
  GraspParams c;
  for (std::size_t i = 0; i < 4; ++i) c[i] = wrap01(a[i] + sigma * rng.normal());
  return c;
}

GraspParams GeneticAlgorithm::interpolate(const GraspParams& a, const GraspParams& b) {
  GraspParams c;
  for (std::size_t i = 0; i < 4; ++i) c[i] = wrap01(b[i] + 0.5 * periodic_diff(a[i], b[i]));
  return c;
}

GraspParams GeneticAlgorithm::extrapolate(const GraspParams& x, const GraspParams& y, double beta) {
  GraspParams c;
  for (std::size_t i = 0; i < 4; ++i) c[i] = wrap01(x[i] + beta * periodic_diff(x[i], y[i]));
  return c;
}

void GeneticAlgorithm::build_selection() {
  const std::size_t n = fit_.size();
  double total = 0.0;
  for (double f : fit_) total += f;
  all_zero_ = !(total > 0.0);
  if (all_zero_) return;
  alias_prob_.resize(n);
  alias_.resize(n);
  small_.clear();
  large_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    alias_prob_[i] = fit_[i] * static_cast<double>(n) / total;
    alias_[i] = static_cast<int>(i);
    (alias_prob_[i] < 1.0 ? small_ : large_).push_back(static_cast<int>(i));
  }
  while (!small_.empty() && !large_.empty()) {
    const int s = small_.back(), l = large_.back();
    small_.pop_back();
    alias_[static_cast<std::size_t>(s)] = l;
    alias_prob_[static_cast<std::size_t>(l)] -= 1.0 - alias_prob_[static_cast<std::size_t>(s)];
    if (alias_prob_[static_cast<std::size_t>(l)] < 1.0) {
      large_.pop_back();
      small_.push_back(l);
    }
  }
  for (int i : large_) alias_prob_[static_cast<std::size_t>(i)] = 1.0;  // rounding leftovers
  for (int i : small_) alias_prob_[static_cast<std::size_t>(i)] = 1.0;
}

int GeneticAlgorithm::select(Rng& rng) const {
  const int n = static_cast<int>(fit_.size());
  const double u = rng.uniform() * n;
  int i = static_cast<int>(u);
  if (i >= n) i = n - 1;
  if (all_zero_) return i;
  return (u - i) < alias_prob_[static_cast<std::size_t>(i)] ? i : alias_[static_cast<std::size_t>(i)];
}

GAOperator GeneticAlgorithm::draw_operator(Rng& rng) const {
  const double u = rng.uniform();
  int k = 0;
  while (k < 4 && u >= op_cum_[static_cast<std::size_t>(k)]) ++k;
  return static_cast<GAOperator>(k);
}

GraspParams GeneticAlgorithm::random_individual(const GraspQuality& q, Rng& rng) const {
  GraspParams s;
  const double n = static_cast<double>(q.contour().size());
  for (int i = 0; i < 4; ++i) {
    const std::vector<int>& allowed = q.samples_in_range(i);
    if (cfg_.init == "range" && !allowed.empty()) {
      const int k = allowed[static_cast<std::size_t>(rng.below(static_cast<int>(allowed.size())))];
      s[static_cast<std::size_t>(i)] = wrap01((k + rng.uniform() - 0.5) / n);
    } else {
      s[static_cast<std::size_t>(i)] = rng.uniform();
    }
  }
  return s;
}

const GAResult& GeneticAlgorithm::run(const GraspQuality& q, unsigned long long seed) {
  Rng rng(seed);
  const std::size_t P = static_cast<std::size_t>(cfg_.population);
  GAResult& r = result_;
  r.history_best.clear();
  r.history_mean.clear();
  r.evaluations = 0;
  r.operator_counts = {};

  auto record = [&](const std::vector<double>& f) {
    double best = 0, sum = 0;
    for (double x : f) {
      best = std::max(best, x);
      sum += x;
    }
    r.history_best.push_back(best);
    r.history_mean.push_back(sum / static_cast<double>(f.size()));
  };

  pop_.resize(P);
  fit_.resize(P);
  for (std::size_t i = 0; i < P; ++i) {
    pop_[i] = random_individual(q, rng);
    fit_[i] = q(pop_[i]);
  }
  r.evaluations += static_cast<long long>(P);
  record(fit_);

  const double sigma_ratio = cfg_.mutation_sigma_final / cfg_.mutation_sigma;
  for (int gen = 0; gen < cfg_.generations; ++gen) {
    const double sigma = cfg_.generations > 1
                             ? cfg_.mutation_sigma * std::pow(sigma_ratio, static_cast<double>(gen) / (cfg_.generations - 1))
                             : cfg_.mutation_sigma;
    build_selection();
    next_.clear();
    next_fit_.clear();
    if (cfg_.elitism) {
      const std::size_t b = static_cast<std::size_t>(std::max_element(fit_.begin(), fit_.end()) - fit_.begin());
      next_.push_back(pop_[b]);
      next_fit_.push_back(fit_[b]);
    }
    auto add = [&](const GraspParams& c) {
      next_.push_back(c);
      next_fit_.push_back(q(c));
      ++r.evaluations;
    };
    while (next_.size() < P) {
      const GAOperator op = draw_operator(rng);
      const std::size_t before = next_.size();
      switch (op) {
        case GAOperator::Replication: {
          const std::size_t a = static_cast<std::size_t>(select(rng));
          next_.push_back(pop_[a]);
          next_fit_.push_back(fit_[a]);
          break;
        }
        case GAOperator::Crossover: {
          const std::size_t a = static_cast<std::size_t>(select(rng)), b = static_cast<std::size_t>(select(rng));
          GraspParams c1, c2;
          crossover(pop_[a], pop_[b], rng.below(3), c1, c2);
          add(c1);
          if (next_.size() < P) add(c2);
          break;
        }
        case GAOperator::Mutation: {
          const std::size_t a = static_cast<std::size_t>(select(rng));
          add(mutate(pop_[a], sigma, rng));
          break;
        }
        case GAOperator::Interpolation: {
          const std::size_t a = static_cast<std::size_t>(select(rng)), b = static_cast<std::size_t>(select(rng));
          add(interpolate(pop_[a], pop_[b]));
          break;
        }
        case GAOperator::Extrapolation: {
          std::size_t a = static_cast<std::size_t>(select(rng)), b = static_cast<std::size_t>(select(rng));
          if (fit_[a] == fit_[b]) {
            add(mutate(pop_[a], sigma, rng));
          } else {
            if (fit_[a] < fit_[b]) std::swap(a, b);
            add(extrapolate(pop_[a], pop_[b], cfg_.extrapolation_beta));
          }
          break;
        }
      }
      r.operator_counts[static_cast<std::size_t>(op)] += static_cast<long long>(next_.size() - before);
    }
    pop_.swap(next_);
    fit_.swap(next_fit_);
    record(fit_);
  }
  const std::size_t b = static_cast<std::size_t>(std::max_element(fit_.begin(), fit_.end()) - fit_.begin());
  r.best_s = pop_[b];
  r.best_q = fit_[b];
  r.ga_q = r.best_q;
  r.polish_evaluations = 0;
  if (cfg_.polish && r.best_q > 0.0) {
    // Compass search: each gene in turn, one step either way, keep what improves Q;
    // halve the step when no move helps. Bounded: 5 step sizes, 20 sweeps each at most.
    const double sample = 1.0 / static_cast<double>(q.contour().size());
    for (double step = 4.0 * sample; step >= 0.25 * sample - 1e-15; step *= 0.5) {
      for (int sweep = 0; sweep < 20; ++sweep) {
        bool improved = false;
        for (std::size_t g = 0; g < 4; ++g)
          for (double dir : {1.0, -1.0}) {
            GraspParams c = r.best_s;
            c[g] = wrap01(c[g] + dir * step);
            const double f = q(c);
            ++r.polish_evaluations;
            if (f > r.best_q) {
              r.best_q = f;
              r.best_s = c;
              improved = true;
            }
          }
        if (!improved) break;
      }
    }
    r.evaluations += r.polish_evaluations;
  }
  return r;
}

}  // namespace vgrasp
