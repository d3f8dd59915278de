#include "host_tools/forensics/nsga2.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "host_tools/forensics/parallel_for.hpp"

namespace rvp::forensics {
namespace {

// Schaffer's problem: f1 = x^2, f2 = (x - 2)^2; Pareto set x in [0, 2]. With the constraint
// x >= min_x the set shrinks to [max(0, min_x), 2].
BatchEvaluator schaffer(double min_x, unsigned threads = 1) {
  return [min_x, threads](const std::vector<Genome>& g) {
    std::vector<Evaluation> out(g.size());
    parallel_for(g.size(), threads, [&](size_t i) {
      const double x = g[i].reals[0];
      out[i].objectives = {x * x, (x - 2.0) * (x - 2.0)};
      out[i].violation = x < min_x ? min_x - x : 0.0;
    });
    return out;
  };
}

Nsga2Problem one_real(double lo, double hi) {
  Nsga2Problem p;
  p.lower = {lo};
  p.upper = {hi};
  return p;
}

TEST(Nsga2, ConstraintDominationOrder) {
  Evaluation feasible_bad{{5.0, 5.0}, 0.0};
  Evaluation feasible_good{{1.0, 1.0}, 0.0};
  Evaluation infeasible_small{{0.0, 0.0}, 0.5};
  Evaluation infeasible_big{{0.0, 0.0}, 2.0};
  EXPECT_TRUE(constraint_dominates(feasible_bad, infeasible_small));
  EXPECT_TRUE(constraint_dominates(infeasible_small, infeasible_big));
  EXPECT_TRUE(constraint_dominates(feasible_good, feasible_bad));
  EXPECT_FALSE(constraint_dominates(feasible_good, feasible_good));
  Evaluation trade_a{{1.0, 3.0}, 0.0};
  Evaluation trade_b{{3.0, 1.0}, 0.0};
  EXPECT_FALSE(constraint_dominates(trade_a, trade_b));
  EXPECT_FALSE(constraint_dominates(trade_b, trade_a));
}

TEST(Nsga2, FastNonDominatedSortFronts) {
  std::vector<Evaluation> e = {
      {{1.0, 4.0}, 0.0}, {{2.0, 2.0}, 0.0}, {{4.0, 1.0}, 0.0},  // front 0
      {{3.0, 3.0}, 0.0}, {{5.0, 2.0}, 0.0},                     // front 1
      {{6.0, 6.0}, 0.0},                                        // front 2
      {{0.0, 0.0}, 1.0},                                        // infeasible: last
  };
  const auto fronts = non_dominated_fronts(e);
  ASSERT_EQ(fronts.size(), 4u);
  EXPECT_EQ(fronts[0], (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(fronts[1], (std::vector<size_t>{3, 4}));
  EXPECT_EQ(fronts[2], (std::vector<size_t>{5}));
  EXPECT_EQ(fronts[3], (std::vector<size_t>{6}));
}

TEST(Nsga2, CrowdingGivesBoundariesInfinity) {
  std::vector<Evaluation> e = {{{1.0, 4.0}, 0.0}, {{2.0, 2.0}, 0.0}, {{4.0, 1.0}, 0.0}};
  const auto d = crowding_distances(e, {0, 1, 2});
  EXPECT_TRUE(std::isinf(d[0]));
  EXPECT_TRUE(std::isinf(d[2]));
  EXPECT_GT(d[1], 0.0);
  EXPECT_FALSE(std::isinf(d[1]));
}

TEST(Nsga2, SchafferFrontIsParetoSetAndSpread) {
  Nsga2Options o;
  o.seed = 7;
  o.population = 24;
  o.max_generations = 40;
  o.stable_generations = 0;
  const Nsga2Result r = run_nsga2(one_real(-5.0, 5.0), schaffer(-1e9), {}, o);
  double lo = 1e9, hi = -1e9;
  size_t first = 0;
  for (const Individual& ind : r.population) {
    if (ind.rank != 0) continue;
    ++first;
    const double x = ind.genome.reals[0];
    EXPECT_GE(x, -0.05);
    EXPECT_LE(x, 2.05);
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  EXPECT_GE(first, 12u);
  EXPECT_LT(lo, 0.2);
  EXPECT_GT(hi, 1.8);
  // Members of the first front do not dominate each other.
  for (const Individual& a : r.population) {
    for (const Individual& b : r.population) {
      if (a.rank == 0 && b.rank == 0) EXPECT_FALSE(constraint_dominates(a.eval, b.eval));
    }
  }
}

TEST(Nsga2, ConstraintShrinksTheFront) {
  Nsga2Options o;
  o.seed = 3;
  o.population = 20;
  o.max_generations = 40;
  o.stable_generations = 0;
  const Nsga2Result r = run_nsga2(one_real(-5.0, 5.0), schaffer(1.0), {}, o);
  for (const Individual& ind : r.population) {
    if (ind.rank != 0) continue;
    EXPECT_TRUE(ind.eval.feasible());
    EXPECT_GE(ind.genome.reals[0], 1.0);
    EXPECT_LE(ind.genome.reals[0], 2.05);
  }
}

TEST(Nsga2, SameSeedSameResultForAnyThreadCount) {
  Nsga2Options o;
  o.seed = 11;
  o.population = 16;
  o.max_generations = 15;
  o.stable_generations = 0;
  const Nsga2Result a = run_nsga2(one_real(-5.0, 5.0), schaffer(0.5, 1), {}, o);
  const Nsga2Result b = run_nsga2(one_real(-5.0, 5.0), schaffer(0.5, 4), {}, o);
  ASSERT_EQ(a.population.size(), b.population.size());
  for (size_t i = 0; i < a.population.size(); ++i) EXPECT_EQ(a.population[i].genome, b.population[i].genome);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (size_t i = 0; i < a.history.size(); ++i) EXPECT_EQ(a.history[i].front, b.history[i].front);
  o.seed = 12;
  const Nsga2Result c = run_nsga2(one_real(-5.0, 5.0), schaffer(0.5, 1), {}, o);
  bool differs = false;
  for (size_t i = 0; i < a.population.size(); ++i) differs = differs || !(a.population[i].genome == c.population[i].genome);
  EXPECT_TRUE(differs);
}

TEST(Nsga2, InitialGenomesAreEvaluatedFirst) {
  Nsga2Problem p;
  p.bits = 3;
  std::vector<Genome> seen;
  BatchEvaluator ev = [&](const std::vector<Genome>& g) {
    if (seen.empty()) seen = g;
    std::vector<Evaluation> out(g.size());
    for (size_t i = 0; i < g.size(); ++i) {
      out[i].objectives = {static_cast<double>(g[i].bits[0] + g[i].bits[1] + g[i].bits[2])};
    }
    return out;
  };
  Nsga2Options o;
  o.population = 6;
  o.max_generations = 1;
  const Genome seed{{1, 0, 1}, {}};
  run_nsga2(p, ev, {seed}, o);
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_EQ(seen[0], seed);
}

}  // namespace
}  // namespace rvp::forensics
