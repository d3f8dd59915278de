// The q-quantile of a sample by nearest rank (the ceil(q n)-th smallest; 0 for an empty sample),
// the "normal band" the threshold baselines scale, and the upper median the start-time and
// side-slip baselines use. Both take their argument by value: they reorder it. O(n).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace rvp::forensics {

inline double kth_smallest(std::vector<double>& v, size_t k) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// q in [0, 1]: the 0.99-quantile of 100 values is the 99th smallest, of 1000 the 990th.
inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size()));
  const size_t k = rank < 1.0 ? 0 : std::min(v.size() - 1, static_cast<size_t>(rank) - 1);
  return kth_smallest(v, k);
}

// The (n/2 + 1)-th smallest: the median of an odd sample, the upper of the two middle values of
// an even one.
inline double upper_median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  return kth_smallest(v, v.size() / 2);
}

}  // namespace rvp::forensics
