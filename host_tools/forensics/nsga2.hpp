// Nsga2: a seeded, deterministic NSGA-II (Deb et al. 2002) for mixed binary + real decision
// vectors with constraint domination, used by the non-spoofing root-cause search (paper §IV-A).
//
// Why our own and not pagmo2 (Debian libpagmo-dev 2.18): pagmo's nsga2 accepts integer genes
// but NOT constrained problems (it throws for a problem with constraints), so R(c) = 0 and the
// pre-accident match would have to be folded into penalty objectives, which changes the Pareto
// front we report. Its batch evaluation goes through its own bfe/TBB thread model, while our
// replays must run on the replay executor (fixed thread count, outcome independent of threads).
// And pagmo's random engine and variation order are not part of its API, so a library upgrade
// could change our "seeded, deterministic" results. The algorithm itself is small.
//
// Determinism: all random draws happen on the calling thread, in a fixed order, from one
// xoshiro256** stream seeded by Nsga2Options::seed; the batch evaluator may run its genomes in
// parallel in any order as long as evaluation i depends only on genome i. Same seed + same
// evaluator => same result for any thread count.
//
// Operators: binary tournament on (constraint-domination rank, crowding distance); uniform
// crossover on bits, SBX (eta_c) on reals; bit-flip and polynomial mutation (eta_m).
// Constraint domination: feasible beats infeasible; two infeasible compare by violation; two
// feasible by Pareto dominance of the objectives (all minimised).
//
// Host only. Complexity per generation O(M N^2) for N individuals and M objectives (fast
// non-dominated sort) plus N evaluations. Allocates.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace rvp::forensics {

struct Genome {
  std::vector<uint8_t> bits;   // 0/1
  std::vector<double> reals;   // within Nsga2Problem bounds
  bool operator==(const Genome& o) const { return bits == o.bits && reals == o.reals; }
  bool operator<(const Genome& o) const {
    return bits != o.bits ? bits < o.bits : reals < o.reals;
  }
};

struct Evaluation {
  std::vector<double> objectives;  // minimised
  double violation = 0.0;          // 0 = feasible; > 0 = how badly a constraint is broken
  bool feasible() const { return violation <= 0.0; }
};

struct Nsga2Problem {
  size_t bits = 0;
  std::vector<double> lower, upper;  // bounds of the reals (same size)
  double bit_init_p1 = 0.5;          // probability of a 1 in a random initial genome
};

struct Nsga2Options {
  uint64_t seed = 1;
  size_t population = 20;        // rounded up to even
  size_t max_generations = 30;
  size_t max_evaluations = 0;    // 0 = no cap; counted over genomes passed to the evaluator
  size_t stable_generations = 3; // stop when the feasible first front is unchanged this long (0 = never)
  double crossover_p = 0.9;
  double bit_mutation_p = -1.0;  // per bit; < 0: 1 / bits
  double real_mutation_p = -1.0; // per real; < 0: 1 / reals
  double eta_c = 15.0;           // SBX distribution index
  double eta_m = 20.0;           // polynomial-mutation distribution index
  std::function<bool()> should_stop;  // asked before each generation (e.g. a replay budget)
};

struct Individual {
  Genome genome;
  Evaluation eval;
  size_t rank = 0;           // 0 = first front
  double crowding = 0.0;
};

struct GenerationStats {
  size_t generation = 0;     // 0 = the initial population
  size_t evaluations = 0;    // cumulative
  size_t feasible = 0;       // in the population
  std::vector<std::vector<double>> front;  // distinct objective vectors of the feasible first front
};

struct Nsga2Result {
  std::vector<Individual> population;  // final, sorted by (rank, -crowding, genome)
  std::vector<GenerationStats> history;
  size_t evaluations = 0;
  size_t generations = 0;              // generations of offspring evaluated
  bool stopped_stable = false;
};

// Evaluates a batch; result[i] belongs to genomes[i]. May run in parallel internally.
using BatchEvaluator = std::function<std::vector<Evaluation>(const std::vector<Genome>& genomes)>;
using GenerationCallback = std::function<void(const GenerationStats&)>;

// Runs NSGA-II. `initial` genomes come first in the initial population (truncated to the
// population size), the rest is random. Throws std::invalid_argument on inconsistent sizes.
Nsga2Result run_nsga2(const Nsga2Problem& problem, const BatchEvaluator& evaluate,
                      const std::vector<Genome>& initial, const Nsga2Options& options,
                      const GenerationCallback& on_generation = {});

// a constraint-dominates b (see the header comment).
bool constraint_dominates(const Evaluation& a, const Evaluation& b);

// Fast non-dominated sort under constraint domination: fronts of indices into evals, first front
// first; indices inside a front ascending. Complexity O(M N^2).
std::vector<std::vector<size_t>> non_dominated_fronts(const std::vector<Evaluation>& evals);

// Crowding distance of each member of one front (same order as `front`); boundary points get
// +infinity. Complexity O(M N log N).
std::vector<double> crowding_distances(const std::vector<Evaluation>& evals, const std::vector<size_t>& front);

}  // namespace rvp::forensics
