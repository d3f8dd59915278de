// The control-loop tick grid an importer lays over a log's IMU samples: every period_us from the
// first sample, restarted at the next sample after a gap longer than max_gap_us (a logging
// dropout, a jump of the timestamps). A gap costs no ticks: an imported tick is ~200 bytes, so a
// 6 h hole between two samples would otherwise be 8.6 million quad ticks of held readings.
// Without gaps the grid is t0, t0 + period, ... up to the last sample.
// Host only. Complexity O(samples + ticks); allocates the result.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace rvp::importers {

inline constexpr uint64_t kMaxImuGapUs = 500000;
// The longest IMU time an import lays ticks over (a tick is ~200 bytes: 6 h of a quad is 8.6
// million ticks, ~1.7 GB). No flight lasts that long; a longer span is damaged timestamps.
inline constexpr double kMaxImportedFlightS = 6 * 3600.0;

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

// Why n IMU samples are too long a flight to import, "" if they are not: the time the grid covers
// (covered_us, what the ticks cost) above max_s. `imu` and `time` name the samples and their time
// field in the text, e.g. "the IMU samples cover 21600.5 s (TimeUS 1000 to ...".
template <typename TimeAt>
std::string span_too_long(size_t n, TimeAt t_at, double max_s, const std::string& imu, const std::string& time) {
  const double covered_s = static_cast<double>(covered_us(n, t_at, kMaxImuGapUs)) * 1e-6;
  if (n == 0 || covered_s <= max_s) return "";
  return "the " + imu + " samples cover " + std::to_string(covered_s) + " s (" + time + " " + std::to_string(t_at(0)) +
         " to " + std::to_string(t_at(n - 1)) + ", gaps over " + std::to_string(kMaxImuGapUs / 1000) +
         " ms left out), more than the " + std::to_string(max_s) + " s a flight is expected to last";
}

}  // namespace rvp::importers
