// The control-loop tick grid an importer lays over a log's IMU samples: every period_us from the
// first sample, restarted at the next sample after a gap longer than max_gap_us (a logging
// dropout, a jump of the timestamps). A gap costs no ticks: an imported tick is ~200 bytes, so a
// 6 h hole between two samples would otherwise be 8.6 million quad ticks of held readings.
// Without gaps the grid is t0, t0 + period, ... up to the last sample.
// Host only. Complexity O(samples + ticks); allocates the result.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace rvp::importers {

inline constexpr uint64_t kMaxImuGapUs = 500000;

struct TickGridGap {
  uint64_t after_us = 0;   // the last tick before the gap
  uint64_t length_us = 0;  // to the sample the grid restarts at
};

// t_at(i): the time of sample i of n >= 1, non-decreasing.
template <typename TimeAt>
std::vector<uint64_t> tick_grid(size_t n, TimeAt t_at, uint64_t period_us, uint64_t max_gap_us,
                                std::vector<TickGridGap>* gaps) {
  std::vector<uint64_t> ticks;
  size_t next = 0;  // first sample after the current tick
  uint64_t t = t_at(0);
  const uint64_t last = t_at(n - 1);
  while (true) {
    ticks.push_back(t);
    if (last - t < period_us) break;  // (not t + period_us > last: a corrupt time near 2^64 would wrap)
    while (next < n && t_at(next) <= t) ++next;
    t += period_us;
    if (next < n && t_at(next) > t && t_at(next) - ticks.back() > max_gap_us) {
      gaps->push_back({ticks.back(), t_at(next) - ticks.back()});
      t = t_at(next);
    }
  }
  return ticks;
}

// The time the grid covers: the sample intervals no longer than max_gap_us, summed.
template <typename TimeAt>
uint64_t covered_us(size_t n, TimeAt t_at, uint64_t max_gap_us) {
  uint64_t sum = 0;
  for (size_t i = 1; i < n; ++i) {
    const uint64_t d = t_at(i) - t_at(i - 1);
    if (d <= max_gap_us) sum += d;
  }
  return sum;
}

}  // namespace rvp::importers
