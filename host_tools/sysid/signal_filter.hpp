// Zero-phase smoothing and differentiation of uniformly sampled signals, for the equation-error
// targets of system identification. A centred moving average has no phase lag, so a filtered
// acceleration and the equally filtered regressors stay aligned in time (a causal filter would
// shift the target against the model's inputs and bias the fit). Host only.
// Complexity O(n) / Allocates the output / any thread.
#pragma once
#include <vector>

namespace rvp::sysid {

// y[k] = mean of x[k − h .. k + h], h = (width − 1) / 2 (width odd, >= 1); the window shrinks
// symmetrically at the ends (samples there are masked out by the callers anyway).
std::vector<double> centred_moving_average(const std::vector<double>& x, int width);

// y[k] = (x[k + 1] − x[k − 1]) / (2 dt); one-sided at the ends.
std::vector<double> centred_difference(const std::vector<double>& x, double dt_s);

// What centred_difference does to a derivative: x[k + 1] − x[k − 1] is the integral of ẋ over
// two ticks, so the difference quotient is ẋ averaged over [k − 1, k + 1], by the trapezoid rule
// y[k] = (ẋ[k − 1] + 2·ẋ[k] + ẋ[k + 1]) / 4 (ends copied). A model derivative compared with a
// differenced measurement must pass through it too, or the measurement is smoothed more than the
// model (at the rover's 50 Hz the sharp yaw-acceleration peaks of a turn entry differ by ~10 %).
std::vector<double> centred_difference_response(const std::vector<double>& xdot);

}  // namespace rvp::sysid
