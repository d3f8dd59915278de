// Damaged timestamps in another autopilot's log: which samples of one stream are on its timeline,
// which events are within the log's time, and whether what is left spans a plausible flight.
//
// Neither DataFlash nor ULog checksums its messages, so one flipped bit of a TimeUS / timestamp
// puts a sample hours or centuries from its neighbours. Kept, such a sample stretches the log
// over that time (a replay refuses a log spanning more than 6 h), and an importer that drops
// what "goes back in time" after it throws away the rest of the flight. The rule, per stream, on
// its samples in file order (both formats write a stream's samples as they are taken):
//   1. the stream's jump: a step longer than kTimelineJumpIntervals of its median interval
//      (its own rate), and never shorter than kMinTimelineJumpUs (the IMU hole the tick grid
//      already leaves unticked);
//   2. the samples are cut into runs where a step, forward or back, is a jump: within a run the
//      stream keeps its rate;
//   3. the timeline is the chain of runs, in file order, each starting no earlier than one jump
//      before the previous one ends, that holds the most samples. A damaged time is a run of one
//      (or a few) that the stream jumps to and back from: the samples on both sides chain past it
//      and outnumber it. A genuine logging pause, or a stream that begins late, is a jump forward
//      that the stream goes on from: it stays on the chain, whatever its length. (A clock that
//      restarts mid-file would keep its longer part; neither autopilot does that within a log,
//      each boot starts a new file);
//   4. a run of at most kIsolatedRunMax samples on the chain with a jump on both sides (or a jump
//      and the stream's start or end) is damage too: a damaged time past the last sample (or
//      before the first) chains as well as any, but a genuine stream never logs a lone sample
//      between two silences. If every run is that short there is nothing to weigh them against:
//      all are kept.
// What is left may still step back by less than a jump (a few samples written out of order, a
// low bit damaged): the importers order those themselves (ArduPilot drops them, PX4 sorts).
// Samples that jumped are counted in the import's warnings.
// Events (parameter sets, modes, arming, mission) are single messages with no rate to judge them
// by: one timed more than kEventMarginUs outside the ticks is damage (keep_events_near_ticks).
// A log whose timeline is still longer than a replay takes is refused, saying so
// (timeline_span_too_long).
// Host only. O(n log n) in a stream's samples; allocates.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "core/control/event.hpp"
#include "host_tools/importers/import_text.hpp"
#include "host_tools/importers/tick_grid.hpp"

namespace rvp::importers {

inline constexpr uint64_t kMinTimelineJumpUs = kMaxImuGapUs;
// 20 intervals: a sensor's logged interval jitters by a few times its median (a busy logger,
// a GPS at 5 Hz skipping fixes), never by 20 without being silent, and a silence that the stream
// then goes on from is no damage anyway (rule 3).
inline constexpr uint64_t kTimelineJumpIntervals = 20;
inline constexpr size_t kIsolatedRunMax = 2;
// Autopilots log events between sensor samples; a minute off every sensor is not a log running.
inline constexpr uint64_t kEventMarginUs = 60ull * 1000000ull;

struct TimelineCut {
  std::vector<char> keep;  // per sample, in the order given
  size_t dropped = 0;
  uint64_t jump_us = 0;       // the stream's jump (rule 1)
  size_t first_dropped = 0;   // index of the first sample dropped (when dropped > 0)
};

namespace timeline_detail {

inline uint64_t sat_add(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

struct Run {
  size_t begin, end;  // samples [begin, end)
  uint64_t lo, hi;    // their earliest and latest time
};

// Prefix maximum over ranks 0..r of (chain length, run index), longer first, then earlier.
class MaxTree {
 public:
  explicit MaxTree(size_t n) : t_(n + 1, {0, SIZE_MAX}) {}
  void put(size_t rank, size_t len, size_t run) {
    for (size_t i = rank + 1; i < t_.size(); i += i & (~i + 1)) {
      if (better(len, run, t_[i].first, t_[i].second)) t_[i] = {len, run};
    }
  }
  std::pair<size_t, size_t> best_upto(size_t count) const {  // over the first `count` ranks
    std::pair<size_t, size_t> b{0, SIZE_MAX};
    for (size_t i = count; i > 0; i -= i & (~i + 1)) {
      if (better(t_[i].first, t_[i].second, b.first, b.second)) b = t_[i];
    }
    return b;
  }

 private:
  static bool better(size_t len, size_t run, size_t blen, size_t brun) {
    return len > blen || (len == blen && len > 0 && run < brun);
  }
  std::vector<std::pair<size_t, size_t>> t_;
};

}  // namespace timeline_detail

// t_at(i): the time of sample i of n, in file order.
template <typename TimeAt>
TimelineCut cut_to_timeline(size_t n, TimeAt t_at) {
  using timeline_detail::Run;
  using timeline_detail::sat_add;
  TimelineCut cut;
  cut.keep.assign(n, 1);
  if (n < 2) return cut;
  std::vector<uint64_t> steps;
  steps.reserve(n - 1);
  for (size_t i = 1; i < n; ++i) {
    if (t_at(i) >= t_at(i - 1)) steps.push_back(t_at(i) - t_at(i - 1));
  }
  uint64_t median = 0;
  if (!steps.empty()) {
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
    median = steps[steps.size() / 2];
  }
  const uint64_t jump = std::max(kMinTimelineJumpUs, median > UINT64_MAX / kTimelineJumpIntervals
                                                         ? UINT64_MAX
                                                         : median * kTimelineJumpIntervals);
  cut.jump_us = jump;

  std::vector<Run> runs;
  runs.push_back({0, 1, t_at(0), t_at(0)});
  for (size_t i = 1; i < n; ++i) {
    const uint64_t a = t_at(i - 1), b = t_at(i);
    if (b > sat_add(a, jump) || a > sat_add(b, jump)) {
      runs.push_back({i, i + 1, b, b});
    } else {
      Run& r = runs.back();
      r.end = i + 1;
      r.lo = std::min(r.lo, b);
      r.hi = std::max(r.hi, b);
    }
  }

  // Rule 3: the longest chain (in samples) by dynamic programming over the runs in file order;
  // the tree is indexed by the rank of each run's latest time, so "the best chain ending no
  // later than lo + jump" is a prefix maximum.
  std::vector<uint64_t> his(runs.size());
  for (size_t k = 0; k < runs.size(); ++k) his[k] = runs[k].hi;
  std::sort(his.begin(), his.end());
  timeline_detail::MaxTree tree(his.size());
  std::vector<size_t> parent(runs.size(), SIZE_MAX), length(runs.size(), 0);
  size_t best = 0;
  for (size_t k = 0; k < runs.size(); ++k) {
    const size_t reachable = static_cast<size_t>(
        std::upper_bound(his.begin(), his.end(), sat_add(runs[k].lo, jump)) - his.begin());
    const auto before = tree.best_upto(reachable);
    parent[k] = before.second;
    length[k] = before.first + (runs[k].end - runs[k].begin);
    const size_t rank = static_cast<size_t>(std::lower_bound(his.begin(), his.end(), runs[k].hi) - his.begin());
    tree.put(rank, length[k], k);
    if (length[k] > length[best]) best = k;
  }
  std::vector<size_t> chain;
  for (size_t k = best; k != SIZE_MAX; k = parent[k]) chain.push_back(k);
  std::reverse(chain.begin(), chain.end());

  // Rule 4.
  bool any_long = false;
  for (size_t k : chain) any_long = any_long || runs[k].end - runs[k].begin > kIsolatedRunMax;
  std::vector<char> on_chain(runs.size(), 0);
  for (size_t c = 0; c < chain.size(); ++c) {
    const Run& r = runs[chain[c]];
    const bool apart_before = c == 0 || r.lo > sat_add(runs[chain[c - 1]].hi, jump);
    const bool apart_after = c + 1 == chain.size() || runs[chain[c + 1]].lo > sat_add(r.hi, jump);
    on_chain[chain[c]] = !(any_long && apart_before && apart_after && r.end - r.begin <= kIsolatedRunMax);
  }
  for (size_t k = 0; k < runs.size(); ++k) {
    if (on_chain[k]) continue;
    for (size_t i = runs[k].begin; i < runs[k].end; ++i) cut.keep[i] = 0;
    if (cut.dropped == 0) cut.first_dropped = runs[k].begin;  // runs are in file order
    cut.dropped += runs[k].end - runs[k].begin;
  }
  return cut;
}

inline const char* event_kind_text(rvp::core::EventKind k) {
  switch (k) {
    case rvp::core::EventKind::kParamSet: return "parameter set";
    case rvp::core::EventKind::kModeChange: return "mode change";
    case rvp::core::EventKind::kMissionItem: return "mission item";
    case rvp::core::EventKind::kMissionCurrent: return "mission current item";
    case rvp::core::EventKind::kArm: return "arming";
  }
  return "event";
}

// Drops the events timed more than kEventMarginUs before first_us or after last_us (the ticks);
// returns how many; `example` names the first dropped ("mode change at 1234567.000 s").
inline size_t keep_events_near_ticks(std::vector<rvp::core::Event>* events, uint64_t first_us, uint64_t last_us,
                                     std::string* example) {
  const uint64_t lo = first_us > kEventMarginUs ? first_us - kEventMarginUs : 0;
  const uint64_t hi = timeline_detail::sat_add(last_us, kEventMarginUs);
  size_t out = 0, dropped = 0;
  for (size_t i = 0; i < events->size(); ++i) {
    const rvp::core::Event& e = (*events)[i];
    if (e.t_us >= lo && e.t_us <= hi) {
      (*events)[out++] = e;
      continue;
    }
    if (dropped++ == 0 && example != nullptr) {
      *example = std::string(event_kind_text(e.kind)) + " at " + seconds_text(e.t_us);
    }
  }
  events->resize(out);
  return dropped;
}

// Why samples whose timeline runs from first_us to last_us are no flight to import, "" if they
// are one: longer than max_s with their gaps (a replay takes at most 6 h, replay_input.hpp).
// `samples` names them ("IMU samples"), `field` their time ("TimeUS").
inline std::string timeline_span_too_long(uint64_t first_us, uint64_t last_us, double max_s, const std::string& samples,
                                          const std::string& field) {
  const double span_s = static_cast<double>(last_us - first_us) * 1e-6;
  if (span_s <= max_s) return "";
  char text[512];
  std::snprintf(text, sizeof text,
                "the %s span %.1f s (%.1f h) from %s %.3f s to %.3f s, gaps included: more than the %.0f s "
                "(%.1f h) a replay covers. Every timestamp off its stream's timeline was already left out, so the "
                "log does span that long (two recordings in one file, or damage that cannot be told from a pause); "
                "nothing imported",
                samples.c_str(), span_s, span_s / 3600.0, field.c_str(), static_cast<double>(first_us) * 1e-6,
                static_cast<double>(last_us) * 1e-6, max_s, max_s / 3600.0);
  return text;
}

}  // namespace rvp::importers
