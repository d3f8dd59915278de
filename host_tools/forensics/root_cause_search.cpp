#include "host_tools/forensics/root_cause_search.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace rvp::forensics {

bool WhatIfConfig::operator<(const WhatIfConfig& o) const {
  if (disabled != o.disabled) return disabled < o.disabled;
  if (thresholds != o.thresholds) return thresholds < o.thresholds;
  return disturbances < o.disturbances;
}

const char* verdict_name(RootCauseVerdict v) {
  switch (v) {
    case RootCauseVerdict::kRootCause: return "root_cause";
    case RootCauseVerdict::kExternalDisturbance: return "external_disturbance";
    case RootCauseVerdict::kUnexplained: return "unexplained";
  }
  return "?";
}

namespace {

// Replays configurations at most once each; asks the BatchReplayFn only for the new ones.
class VerdictCache {
 public:
  explicit VerdictCache(const BatchReplayFn& replay) : replay_(replay) {}

  std::vector<ReplayVerdict> get(const std::vector<WhatIfConfig>& configs) {
    std::vector<WhatIfConfig> fresh;
    std::set<WhatIfConfig> queued;
    for (const WhatIfConfig& c : configs) {
      if (cache_.count(c) == 0 && queued.insert(c).second) fresh.push_back(c);
    }
    if (!fresh.empty()) {
      const std::vector<ReplayVerdict> v = replay_(fresh);
      if (v.size() != fresh.size()) throw std::runtime_error("root cause search: replay batch size mismatch");
      for (size_t i = 0; i < fresh.size(); ++i) cache_.emplace(fresh[i], v[i]);
    }
    asked_ += configs.size();
    std::vector<ReplayVerdict> out;
    out.reserve(configs.size());
    for (const WhatIfConfig& c : configs) out.push_back(cache_.at(c));
    return out;
  }
  size_t replays() const { return cache_.size(); }
  size_t asked() const { return asked_; }

 private:
  const BatchReplayFn& replay_;
  std::map<WhatIfConfig, ReplayVerdict> cache_;
  size_t asked_ = 0;
};

class Objectives {
 public:
  Objectives(const std::vector<ThresholdCandidate>& th, double tol) : th_(th), tol_(tol) {}

  // Genome -> configuration; thresholds within tolerance of θ snap back to θ (unchanged).
  WhatIfConfig config(const Genome& g) const {
    WhatIfConfig c;
    c.disabled = g.bits;
    c.thresholds.resize(th_.size());
    for (size_t i = 0; i < th_.size(); ++i) c.thresholds[i] = changed(i, g.reals[i]) ? g.reals[i] : th_[i].value;
    return c;
  }

  RootCauseSolution solution(const WhatIfConfig& c) const {
    RootCauseSolution s;
    double sq = 0.0;
    for (size_t i = 0; i < c.disabled.size(); ++i) {
      if (c.disabled[i] != 0) s.disabled_events.push_back(i);
    }
    for (size_t i = 0; i < th_.size(); ++i) {
      if (!changed(i, c.thresholds[i])) continue;
      s.changed_thresholds.push_back(i);
      const double d = (c.thresholds[i] - th_[i].value) / range(i);
      sq += d * d;
    }
    s.thresholds = c.thresholds;
    s.f1 = static_cast<double>(s.disabled_events.size());
    s.f2 = static_cast<double>(s.changed_thresholds.size());
    s.f3 = std::sqrt(sq);
    return s;
  }

 private:
  double range(size_t i) const { return std::max(1e-12, th_[i].upper - th_[i].lower); }
  bool changed(size_t i, double y) const { return std::fabs(y - th_[i].value) > tol_ * range(i); }
  const std::vector<ThresholdCandidate>& th_;
  double tol_;
};

Genome vanilla_genome(size_t m, const std::vector<ThresholdCandidate>& th) {
  Genome g;
  g.bits.assign(m, 0);
  for (const ThresholdCandidate& t : th) g.reals.push_back(t.value);
  return g;
}

// Vanilla, every single-event flip, every threshold to its default and to both bounds.
std::vector<Genome> seed_genomes(size_t m, const std::vector<ThresholdCandidate>& th) {
  const Genome base = vanilla_genome(m, th);
  std::vector<Genome> seeds{base};
  for (size_t i = 0; i < m; ++i) {
    Genome g = base;
    g.bits[i] = 1;
    seeds.push_back(g);
  }
  for (size_t i = 0; i < th.size(); ++i) {
    std::vector<double> targets;
    if (th[i].default_value) targets.push_back(*th[i].default_value);
    targets.push_back(th[i].lower);
    targets.push_back(th[i].upper);
    for (double v : targets) {
      Genome g = base;
      g.reals[i] = std::clamp(v, th[i].lower, th[i].upper);
      if (std::find(seeds.begin(), seeds.end(), g) == seeds.end()) seeds.push_back(g);
    }
  }
  return seeds;
}

bool weakly_dominates(const RootCauseSolution& a, const RootCauseSolution& b) {
  return a.f1 <= b.f1 && a.f2 <= b.f2 && a.f3 <= b.f3;
}

std::vector<RootCauseSolution> pareto_filter(std::vector<RootCauseSolution> all) {
  std::vector<RootCauseSolution> front;
  for (size_t i = 0; i < all.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < all.size() && !dominated; ++j) {
      if (i == j) continue;
      const bool strictly = all[j].f1 < all[i].f1 || all[j].f2 < all[i].f2 || all[j].f3 < all[i].f3;
      dominated = weakly_dominates(all[j], all[i]) && (strictly || j < i);
    }
    if (!dominated) front.push_back(all[i]);
  }
  return front;
}

// Minimal mutations: fewest changes (f1 + f2); among equal change sets, the smallest f3.
std::vector<RootCauseSolution> minimal_of(const std::vector<RootCauseSolution>& feasible) {
  double best = 1e300;
  for (const RootCauseSolution& s : feasible) best = std::min(best, s.f1 + s.f2);
  std::map<std::pair<std::vector<size_t>, std::vector<size_t>>, RootCauseSolution> by_set;
  for (const RootCauseSolution& s : feasible) {
    if (s.f1 + s.f2 > best) continue;
    auto key = std::make_pair(s.disabled_events, s.changed_thresholds);
    auto it = by_set.find(key);
    if (it == by_set.end() || s.f3 < it->second.f3) by_set[key] = s;
  }
  std::vector<RootCauseSolution> out;
  for (auto& kv : by_set) out.push_back(kv.second);
  return out;
}

// Normal operation is judged only before a configuration's first disabled event (after it the
// what-if vehicle is meant to differ), but changed thresholds act from the start. Disabling an
// early, irrelevant event therefore hid a threshold that stops the mission at once (a rover's
// blocked check tripping at the start "avoided" every later accident). So a configuration that
// both disables events and changes thresholds is feasible only if its thresholds alone (every
// event on) leave the recorded normal operation intact: the check may act only where the
// recording itself became abnormal. The companion replays go through the cache (one per
// distinct threshold vector, only for otherwise feasible configurations).
void apply_threshold_normality(const std::vector<WhatIfConfig>& configs, const std::vector<double>& theta,
                               VerdictCache* cache, std::vector<Evaluation>* out) {
  std::vector<WhatIfConfig> companions;
  std::vector<size_t> which;
  for (size_t i = 0; i < configs.size(); ++i) {
    const WhatIfConfig& c = configs[i];
    const bool any_disabled = std::find(c.disabled.begin(), c.disabled.end(), 1) != c.disabled.end();
    if (!(*out)[i].feasible() || !any_disabled || c.thresholds == theta) continue;
    WhatIfConfig alone = c;
    std::fill(alone.disabled.begin(), alone.disabled.end(), 0);
    companions.push_back(alone);
    which.push_back(i);
  }
  if (companions.empty()) return;
  const std::vector<ReplayVerdict> v = cache->get(companions);
  for (size_t k = 0; k < which.size(); ++k) {
    if (!v[k].normal_matched) (*out)[which[k]].violation += 1.0;
  }
}

// Recombining event flips also perturbs the real genes, so the first feasible event sets the
// search meets usually carry incidental threshold changes (measured on the rover square with two
// tampered updates: both disabled + four changed thresholds, never the pair alone). For every
// feasible configuration that disables events and changes thresholds, the same events with
// every threshold at θ are replayed (through the cache); the feasible ones join the archive,
// where they dominate. Returns them.
std::vector<WhatIfConfig> events_only_projections(const std::vector<WhatIfConfig>& configs,
                                                  const std::vector<Evaluation>& eval,
                                                  const std::vector<double>& theta, VerdictCache* cache) {
  std::vector<WhatIfConfig> tries;
  for (size_t i = 0; i < configs.size(); ++i) {
    const WhatIfConfig& c = configs[i];
    const bool any_disabled = std::find(c.disabled.begin(), c.disabled.end(), 1) != c.disabled.end();
    if (!eval[i].feasible() || !any_disabled || c.thresholds == theta) continue;
    WhatIfConfig p = c;
    p.thresholds = theta;
    tries.push_back(p);
  }
  std::vector<WhatIfConfig> out;
  if (tries.empty()) return out;
  const std::vector<ReplayVerdict> v = cache->get(tries);
  for (size_t k = 0; k < tries.size(); ++k) {
    if (!v[k].accident && v[k].normal_matched) out.push_back(tries[k]);
  }
  return out;
}

// Paper §IV-A: a changed safety-check threshold is a root cause only if the check acts at the
// accident - it stops the vehicle in the accident's own situation (blocked by the person it
// pushes, tilted in the crash), not long before it. Normal operation is compared only up to a
// configuration's first disabled event, so without this rule a threshold that stops the mission
// early "avoided" any later accident once an early event was disabled too (rover zig-zag push:
// WP_SPEED off lowers the cruise speed below CRASH_BLK_SPD 2.38, the blocked check halts the
// rover 14 s before the push). The window before the recorded accident a trip may fall in:
//  - the detection latency: the recorded time is when the accident was confirmed (a collision
//    after its contact time), and a check acting at its onset trips before that;
//  - plus the check's trip time: the check confirms its own condition only after it held that
//    long, so its confirmation and the accident's may be that far apart for one situation. A
//    check that trips earlier than both allow acted on a situation before the accident's.
//    The trip time is this configuration's, at most the shipped default: a defective, long
//    recorded one (c01's CRASH_BLK_TIME 60 s) must not widen the window for every what-if.
bool check_acts_before_accident(const WhatIfConfig& c, const ReplayVerdict& v, const std::vector<double>& theta,
                                const std::vector<ThresholdCandidate>& th, const RootCauseOptions& o) {
  if (o.accident_t_s < 0.0 || v.check_trip_s < 0.0 || c.thresholds == theta) return false;
  double trip_time = 0.0;
  for (size_t i = 0; i < th.size(); ++i) {
    if (th[i].trip_time) trip_time = std::max(trip_time, std::min(c.thresholds[i], th[i].default_value.value_or(c.thresholds[i])));
  }
  return v.check_trip_s < o.accident_t_s - (o.detection_latency_s + trip_time);
}

}  // namespace

RootCauseResult search_root_cause(const std::vector<EventCandidate>& events,
                                  const std::vector<ThresholdCandidate>& thresholds,
                                  const BatchReplayFn& replay, const RootCauseOptions& options) {
  const size_t m = events.size();
  VerdictCache cache(replay);
  const Objectives obj(thresholds, options.threshold_tolerance);
  std::map<WhatIfConfig, RootCauseSolution> feasible;  // archive over every replay

  // Evidence first (one batch): the vanilla replay and the replay without disturbances.
  WhatIfConfig vanilla = obj.config(vanilla_genome(m, thresholds));
  WhatIfConfig no_dist = vanilla;
  no_dist.disturbances = false;
  const auto base = cache.get({vanilla, no_dist});

  RootCauseResult res;
  res.disturbance_off_avoids = !base[1].accident;

  BatchEvaluator evaluate = [&](const std::vector<Genome>& genomes) {
    std::vector<WhatIfConfig> configs;
    configs.reserve(genomes.size());
    for (const Genome& g : genomes) configs.push_back(obj.config(g));
    const std::vector<ReplayVerdict> v = cache.get(configs);
    std::vector<Evaluation> out(genomes.size());
    for (size_t i = 0; i < genomes.size(); ++i) {
      const RootCauseSolution s = obj.solution(configs[i]);
      out[i].objectives = {s.f1, s.f2, s.f3};
      out[i].violation = (v[i].accident ? 1.0 : 0.0) + (v[i].normal_matched ? 0.0 : 1.0);
      if (check_acts_before_accident(configs[i], v[i], vanilla.thresholds, thresholds, options)) out[i].violation += 1.0;
    }
    apply_threshold_normality(configs, vanilla.thresholds, &cache, &out);
    for (size_t i = 0; i < genomes.size(); ++i) {
      if (out[i].feasible()) feasible.emplace(configs[i], obj.solution(configs[i]));
    }
    for (const WhatIfConfig& c : events_only_projections(configs, out, vanilla.thresholds, &cache)) {
      feasible.emplace(c, obj.solution(c));
    }
    return out;
  };

  if (base[0].accident && (m > 0 || !thresholds.empty())) {
    Nsga2Problem p;
    p.bits = m;
    for (const ThresholdCandidate& t : thresholds) {
      p.lower.push_back(t.lower);
      p.upper.push_back(t.upper);
    }
    p.bit_init_p1 = m > 0 ? std::min(0.5, 2.0 / static_cast<double>(m)) : 0.0;
    const std::vector<Genome> seeds = seed_genomes(m, thresholds);
    Nsga2Options o;
    o.seed = options.seed;
    o.population = options.population != 0 ? options.population : std::max<size_t>(12, seeds.size() + 2);
    o.max_generations = options.max_generations;
    o.stable_generations = options.stable_generations;
    auto on_gen = [&](const GenerationStats& s) {
      if (!options.progress) return;
      int best = -1;
      for (const auto& kv : feasible) {
        const int c = static_cast<int>(kv.second.f1 + kv.second.f2);
        if (best < 0 || c < best) best = c;
      }
      options.progress(cache.replays(), best, s.generation);
    };
    o.should_stop = [&]() { return cache.replays() >= options.max_replays; };
    Nsga2Result r = run_nsga2(p, evaluate, seeds, o, on_gen);
    res.history = std::move(r.history);
    res.generations = r.generations;
    res.stopped_stable = r.stopped_stable;
  }

  std::vector<RootCauseSolution> all;
  for (const auto& kv : feasible) all.push_back(kv.second);
  res.front = pareto_filter(all);
  res.minimal = minimal_of(all);
  res.replays = cache.replays();
  res.evaluations = cache.asked();
  if (!base[0].accident) {
    res.verdict = RootCauseVerdict::kUnexplained;  // vanilla does not reproduce: not this analysis
  } else if (!res.minimal.empty()) {
    res.verdict = RootCauseVerdict::kRootCause;
  } else if (res.disturbance_off_avoids) {
    res.verdict = RootCauseVerdict::kExternalDisturbance;
  }
  return res;
}

}  // namespace rvp::forensics
