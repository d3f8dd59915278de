// The q-quantile of a sample (nearest rank; 0 for an empty sample), the "normal band" the
// threshold baselines scale. Takes its argument by value: it reorders it. O(n).
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace rvp::forensics {

inline double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace rvp::forensics
