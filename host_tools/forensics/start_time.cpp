#include "host_tools/forensics/start_time.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_tools/forensics/percentile.hpp"

namespace rvp::forensics {
namespace {

// Centred moving average of odd width `w` samples (shrinking at the ends).
std::vector<double> box(const std::vector<double>& x, size_t w) {
  const size_t n = x.size();
  const size_t half = w / 2;
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
  std::vector<double> y(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t lo = i >= half ? i - half : 0;
    const size_t hi = std::min(n - 1, i + half);
    y[i] = (prefix[hi + 1] - prefix[lo]) / static_cast<double>(hi - lo + 1);
  }
  return y;
}

double median(std::vector<double> v) { return upper_median(std::move(v)); }

// Centred running median of width w (shrinking at the ends): a baseline the surge cannot drag.
std::vector<double> running_median(const std::vector<double>& x, size_t w) {
  const size_t n = x.size();
  const size_t half = w / 2;
  std::vector<double> y(n);
  std::vector<double> win;
  for (size_t i = 0; i < n; ++i) {
    const size_t lo = i >= half ? i - half : 0;
    const size_t hi = std::min(n - 1, i + half);
    win.assign(x.begin() + static_cast<std::ptrdiff_t>(lo), x.begin() + static_cast<std::ptrdiff_t>(hi + 1));
    y[i] = median(win);
  }
  return y;
}

}  // namespace

StartTimeAnalysis detect_start_time(const std::vector<double>& t_s, const std::vector<double>& error,
                                    double t_accident_s, const StartTimeOptions& o) {
  StartTimeAnalysis a;
  size_t n = std::min(t_s.size(), error.size());
  // The accident itself (impact) is a far larger surge: cut it off before smoothing spreads it.
  if (t_accident_s >= 0.0) {
    while (n > 0 && t_s[n - 1] > t_accident_s - o.guard_s) --n;
  }
  a.t_s.assign(t_s.begin(), t_s.begin() + static_cast<std::ptrdiff_t>(n));
  a.second_deriv.assign(n, 0.0);
  if (n < 8) {
    a.error_smooth.assign(error.begin(), error.begin() + static_cast<std::ptrdiff_t>(n));
    return a;
  }
  const double dt = (t_s[n - 1] - t_s[0]) / static_cast<double>(n - 1);
  const size_t w = std::max<size_t>(1, static_cast<size_t>(std::lround(o.smooth_s / dt))) | 1u;
  const std::vector<double> e(error.begin(), error.begin() + static_cast<std::ptrdiff_t>(n));
  a.error_smooth = box(box(e, w), w);
  const size_t h = std::max<size_t>(1, w / 2);
  const double hh = (static_cast<double>(h) * dt) * (static_cast<double>(h) * dt);
  for (size_t i = h; i + h < n; ++i) {
    a.second_deriv[i] = (a.error_smooth[i + h] - 2.0 * a.error_smooth[i] + a.error_smooth[i - h]) / hh;
  }
  // ë = -b away from t0 (Eq. 13) but b itself wanders (bias random walk): take the surge
  // relative to a slow baseline (six windows) so a drifted b does not hide or fake it.
  const std::vector<double> baseline = running_median(a.second_deriv, 6 * w + 1);
  std::vector<double> surge(n);
  for (size_t i = 0; i < n; ++i) surge[i] = a.second_deriv[i] - baseline[i];
  // Samples considered: past the start transient and the smoothing edge, before the guard.
  std::vector<size_t> idx;
  const size_t edge = 2 * w + h;  // smoothing shrinks at the ends: edge artefacts
  for (size_t i = edge; i + edge < n; ++i) {
    if (t_s[i] - t_s[0] >= o.skip_s) idx.push_back(i);
  }
  if (idx.empty()) return a;
  std::vector<double> mag;
  mag.reserve(idx.size());
  for (size_t i : idx) mag.push_back(std::fabs(surge[i]));
  const double med = median(mag);
  std::vector<double> dev;
  dev.reserve(mag.size());
  for (double m : mag) dev.push_back(std::fabs(m - med));
  const double sigma = 1.4826 * median(dev);
  const double top = *std::max_element(mag.begin(), mag.end());
  a.threshold = std::max(med + o.k_sigma * sigma, o.rel_peak * top);
  if (!(top > 0.0)) return a;
  // First excursion above the threshold: its local maximum.
  size_t j = 0;
  while (j < idx.size() && mag[j] <= a.threshold) ++j;
  if (j == idx.size()) return a;
  size_t best = j;
  while (j + 1 < idx.size() && mag[j + 1] > a.threshold) {
    ++j;
    if (mag[j] > mag[best]) best = j;
  }
  // Still above the threshold at the last usable sample: the excursion is cut by the smoothing
  // edge before the accident, its peak (and a step's second lobe) unseen; this window cannot
  // place the onset (a shorter one may).
  if (j + 1 == idx.size()) return a;
  a.start_s = t_s[idx[best]];
  a.peak = mag[best];
  // A step (short spoofing) gives a doublet: an opposite lobe of similar size within about one
  // window. Its onset is the zero crossing between the lobes, not the first lobe. That lobe must
  // be significant itself: after a ramp's kink, ė can bend back by half the kink (s11, compass
  // ramp on the zig-zag rover, field east at 0.6 s: an opposite lobe 0.50 of the first, below
  // the threshold; the vehicle's turning or noise, not a step).
  const double sign = surge[idx[best]] > 0.0 ? 1.0 : -1.0;
  size_t k = best;
  while (k + 1 < idx.size() && idx[k + 1] <= idx[best] + 2 * w) {
    ++k;
    if (-sign * surge[idx[k]] > std::max(0.5 * a.peak, a.threshold)) {
      size_t z = best;
      while (z < k && sign * surge[idx[z + 1]] > 0.0) ++z;
      a.start_s = t_s[idx[z]];
      a.step = true;
      break;
    }
  }
  return a;
}

}  // namespace rvp::forensics
