#include "host_tools/forensics/nsga2.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

#include "host_tools/forensics/search_rng.hpp"

namespace rvp::forensics {

bool constraint_dominates(const Evaluation& a, const Evaluation& b) {
  const bool fa = a.feasible();
  const bool fb = b.feasible();
  if (fa != fb) return fa;
  if (!fa) return a.violation < b.violation;
  bool strictly_better = false;
  for (size_t k = 0; k < a.objectives.size(); ++k) {
    if (a.objectives[k] > b.objectives[k]) return false;
    if (a.objectives[k] < b.objectives[k]) strictly_better = true;
  }
  return strictly_better;
}

std::vector<std::vector<size_t>> non_dominated_fronts(const std::vector<Evaluation>& evals) {
  const size_t n = evals.size();
  std::vector<std::vector<size_t>> dominated(n);
  std::vector<size_t> dominators(n, 0);
  std::vector<std::vector<size_t>> fronts(1);
  for (size_t p = 0; p < n; ++p) {
    for (size_t q = 0; q < n; ++q) {
      if (p == q) continue;
      if (constraint_dominates(evals[p], evals[q])) dominated[p].push_back(q);
      else if (constraint_dominates(evals[q], evals[p])) ++dominators[p];
    }
    if (dominators[p] == 0) fronts[0].push_back(p);
  }
  while (!fronts.back().empty()) {
    std::vector<size_t> next;
    for (size_t p : fronts.back()) {
      for (size_t q : dominated[p]) {
        if (--dominators[q] == 0) next.push_back(q);
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(next));
  }
  fronts.pop_back();
  return fronts;
}

std::vector<double> crowding_distances(const std::vector<Evaluation>& evals, const std::vector<size_t>& front) {
  const size_t n = front.size();
  std::vector<double> d(n, 0.0);
  if (n == 0) return d;
  const double inf = std::numeric_limits<double>::infinity();
  const size_t m = evals[front[0]].objectives.size();
  std::vector<size_t> order(n);
  for (size_t k = 0; k < m; ++k) {
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return evals[front[a]].objectives[k] < evals[front[b]].objectives[k];
    });
    const double lo = evals[front[order.front()]].objectives[k];
    const double hi = evals[front[order.back()]].objectives[k];
    d[order.front()] = inf;
    d[order.back()] = inf;
    if (!(hi > lo)) continue;
    for (size_t i = 1; i + 1 < n; ++i) {
      const double gap = evals[front[order[i + 1]]].objectives[k] - evals[front[order[i - 1]]].objectives[k];
      d[order[i]] += gap / (hi - lo);
    }
  }
  return d;
}

namespace {

// Ranks and crowding of a whole population (in place).
void assign_rank_and_crowding(std::vector<Individual>& pop) {
  std::vector<Evaluation> evals;
  evals.reserve(pop.size());
  for (const Individual& ind : pop) evals.push_back(ind.eval);
  const auto fronts = non_dominated_fronts(evals);
  for (size_t r = 0; r < fronts.size(); ++r) {
    const auto cd = crowding_distances(evals, fronts[r]);
    for (size_t i = 0; i < fronts[r].size(); ++i) {
      pop[fronts[r][i]].rank = r;
      pop[fronts[r][i]].crowding = cd[i];
    }
  }
}

bool crowded_better(const Individual& a, const Individual& b) {
  if (a.rank != b.rank) return a.rank < b.rank;
  return a.crowding > b.crowding;
}

class Variation {
 public:
  Variation(const Nsga2Problem& problem, const Nsga2Options& o, SearchRng& rng)
      : p_(problem), o_(o), rng_(rng) {
    bit_p_ = o.bit_mutation_p >= 0.0 ? o.bit_mutation_p : (p_.bits > 0 ? 1.0 / static_cast<double>(p_.bits) : 0.0);
    real_p_ = o.real_mutation_p >= 0.0 ? o.real_mutation_p
                                       : (p_.lower.empty() ? 0.0 : 1.0 / static_cast<double>(p_.lower.size()));
  }

  Genome random_genome() {
    Genome g;
    g.bits.resize(p_.bits);
    for (auto& b : g.bits) b = rng_.uniform() < p_.bit_init_p1 ? 1 : 0;
    g.reals.resize(p_.lower.size());
    for (size_t i = 0; i < g.reals.size(); ++i) {
      const double u = rng_.uniform();
      g.reals[i] = p_.lower[i] + u * (p_.upper[i] - p_.lower[i]);
    }
    return g;
  }

  size_t tournament(const std::vector<Individual>& pop) {
    const size_t a = rng_.below(pop.size());
    const size_t b = rng_.below(pop.size());
    return crowded_better(pop[b], pop[a]) ? b : a;
  }

  void crossover(Genome& c1, Genome& c2) {
    if (rng_.uniform() >= o_.crossover_p) return;
    for (size_t i = 0; i < c1.bits.size(); ++i) {
      if (rng_.uniform() < 0.5) std::swap(c1.bits[i], c2.bits[i]);
    }
    for (size_t i = 0; i < c1.reals.size(); ++i) sbx(c1.reals[i], c2.reals[i], i);
  }

  void mutate(Genome& g) {
    for (auto& b : g.bits) {
      if (rng_.uniform() < bit_p_) b = static_cast<uint8_t>(1 - b);
    }
    for (size_t i = 0; i < g.reals.size(); ++i) {
      if (rng_.uniform() < real_p_) polynomial(g.reals[i], i);
    }
  }

 private:
  // Simulated binary crossover, per variable with probability 0.5 (Deb & Agrawal 1995).
  void sbx(double& x1, double& x2, size_t i) {
    const double u_apply = rng_.uniform();
    const double u = rng_.uniform();
    if (u_apply >= 0.5 || std::fabs(x1 - x2) < 1e-14) return;
    const double beta = u <= 0.5 ? std::pow(2.0 * u, 1.0 / (o_.eta_c + 1.0))
                                 : std::pow(1.0 / (2.0 * (1.0 - u)), 1.0 / (o_.eta_c + 1.0));
    const double mean = 0.5 * (x1 + x2);
    const double half = 0.5 * beta * (x2 - x1);
    x1 = std::clamp(mean - half, p_.lower[i], p_.upper[i]);
    x2 = std::clamp(mean + half, p_.lower[i], p_.upper[i]);
  }

  void polynomial(double& x, size_t i) {
    const double lo = p_.lower[i];
    const double hi = p_.upper[i];
    if (!(hi > lo)) return;
    const double u = rng_.uniform();
    const double delta = u < 0.5 ? std::pow(2.0 * u, 1.0 / (o_.eta_m + 1.0)) - 1.0
                                 : 1.0 - std::pow(2.0 * (1.0 - u), 1.0 / (o_.eta_m + 1.0));
    x = std::clamp(x + delta * (hi - lo), lo, hi);
  }

  const Nsga2Problem& p_;
  const Nsga2Options& o_;
  SearchRng& rng_;
  double bit_p_ = 0.0;
  double real_p_ = 0.0;
};

std::vector<std::vector<double>> feasible_front(const std::vector<Individual>& pop) {
  std::set<std::vector<double>> pts;
  for (const Individual& ind : pop) {
    if (ind.rank == 0 && ind.eval.feasible()) pts.insert(ind.eval.objectives);
  }
  return {pts.begin(), pts.end()};
}

GenerationStats stats_of(const std::vector<Individual>& pop, size_t gen, size_t evaluations) {
  GenerationStats s;
  s.generation = gen;
  s.evaluations = evaluations;
  for (const Individual& ind : pop) s.feasible += ind.eval.feasible() ? 1u : 0u;
  s.front = feasible_front(pop);
  return s;
}

std::vector<Individual> evaluate_all(const BatchEvaluator& evaluate, std::vector<Genome> genomes) {
  const std::vector<Evaluation> evals = evaluate(genomes);
  if (evals.size() != genomes.size()) throw std::runtime_error("nsga2: evaluator returned a wrong-sized batch");
  std::vector<Individual> out(genomes.size());
  for (size_t i = 0; i < genomes.size(); ++i) {
    out[i].genome = std::move(genomes[i]);
    out[i].eval = evals[i];
  }
  return out;
}

// Environmental selection: best `n` of the combined population by front, then crowding.
std::vector<Individual> select_survivors(std::vector<Individual> combined, size_t n) {
  assign_rank_and_crowding(combined);
  std::vector<size_t> order(combined.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return crowded_better(combined[a], combined[b]);
  });
  std::vector<Individual> next;
  next.reserve(n);
  for (size_t i = 0; i < n && i < order.size(); ++i) next.push_back(std::move(combined[order[i]]));
  // Crowding is relative to the population it lives in: recompute for the survivors.
  assign_rank_and_crowding(next);
  return next;
}

}  // namespace

Nsga2Result run_nsga2(const Nsga2Problem& problem, const BatchEvaluator& evaluate,
                      const std::vector<Genome>& initial, const Nsga2Options& options,
                      const GenerationCallback& on_generation) {
  if (problem.lower.size() != problem.upper.size()) throw std::invalid_argument("nsga2: bounds differ in size");
  for (const Genome& g : initial) {
    if (g.bits.size() != problem.bits || g.reals.size() != problem.lower.size()) {
      throw std::invalid_argument("nsga2: an initial genome has the wrong size");
    }
  }
  const size_t n = std::max<size_t>(2, options.population + (options.population % 2));
  SearchRng rng(options.seed);
  Variation var(problem, options, rng);

  std::vector<Genome> first(initial.begin(), initial.begin() + static_cast<std::ptrdiff_t>(std::min(n, initial.size())));
  while (first.size() < n) first.push_back(var.random_genome());

  Nsga2Result res;
  std::vector<Individual> pop = evaluate_all(evaluate, std::move(first));
  res.evaluations = pop.size();
  assign_rank_and_crowding(pop);
  res.history.push_back(stats_of(pop, 0, res.evaluations));
  if (on_generation) on_generation(res.history.back());

  size_t stable = 0;
  for (size_t gen = 1; gen <= options.max_generations; ++gen) {
    if (options.max_evaluations != 0 && res.evaluations + n > options.max_evaluations) break;
    if (options.should_stop && options.should_stop()) break;
    std::vector<Genome> kids;
    kids.reserve(n);
    while (kids.size() < n) {
      const size_t a = var.tournament(pop);
      const size_t b = var.tournament(pop);
      Genome c1 = pop[a].genome;
      Genome c2 = pop[b].genome;
      var.crossover(c1, c2);
      var.mutate(c1);
      var.mutate(c2);
      kids.push_back(std::move(c1));
      kids.push_back(std::move(c2));
    }
    std::vector<Individual> offspring = evaluate_all(evaluate, std::move(kids));
    res.evaluations += offspring.size();
    std::vector<Individual> combined = std::move(pop);
    for (Individual& o : offspring) combined.push_back(std::move(o));
    pop = select_survivors(std::move(combined), n);
    res.generations = gen;
    GenerationStats s = stats_of(pop, gen, res.evaluations);
    const bool same = !s.front.empty() && s.front == res.history.back().front;
    stable = same ? stable + 1 : 0;
    res.history.push_back(std::move(s));
    if (on_generation) on_generation(res.history.back());
    if (options.stable_generations != 0 && stable >= options.stable_generations) {
      res.stopped_stable = true;
      break;
    }
  }
  std::stable_sort(pop.begin(), pop.end(), [](const Individual& a, const Individual& b) {
    if (a.rank != b.rank) return a.rank < b.rank;
    if (a.crowding > b.crowding) return true;
    if (a.crowding < b.crowding) return false;
    return a.genome < b.genome;
  });
  res.population = std::move(pop);
  return res;
}

}  // namespace rvp::forensics
