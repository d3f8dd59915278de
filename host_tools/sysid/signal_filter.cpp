#include "host_tools/sysid/signal_filter.hpp"

#include <algorithm>

namespace rvp::sysid {

std::vector<double> centred_moving_average(const std::vector<double>& x, int width) {
  const long n = static_cast<long>(x.size());
  const long h = std::max(0, (width - 1) / 2);
  std::vector<double> y(x.size(), 0.0);
  // Prefix sums in a fixed order: deterministic and O(n).
  std::vector<double> prefix(x.size() + 1, 0.0);
  for (long i = 0; i < n; ++i) prefix[static_cast<size_t>(i + 1)] = prefix[static_cast<size_t>(i)] + x[static_cast<size_t>(i)];
  for (long k = 0; k < n; ++k) {
    const long r = std::min({h, k, n - 1 - k});
    const double sum = prefix[static_cast<size_t>(k + r + 1)] - prefix[static_cast<size_t>(k - r)];
    y[static_cast<size_t>(k)] = sum / static_cast<double>(2 * r + 1);
  }
  return y;
}

std::vector<double> centred_difference(const std::vector<double>& x, double dt_s) {
  const size_t n = x.size();
  std::vector<double> y(n, 0.0);
  if (n < 2) return y;
  y[0] = (x[1] - x[0]) / dt_s;
  y[n - 1] = (x[n - 1] - x[n - 2]) / dt_s;
  for (size_t k = 1; k + 1 < n; ++k) y[k] = (x[k + 1] - x[k - 1]) / (2.0 * dt_s);
  return y;
}

std::vector<double> centred_difference_response(const std::vector<double>& xdot) {
  std::vector<double> y(xdot);
  for (size_t k = 1; k + 1 < xdot.size(); ++k) y[k] = 0.25 * xdot[k - 1] + 0.5 * xdot[k] + 0.25 * xdot[k + 1];
  return y;
}

}  // namespace rvp::sysid
