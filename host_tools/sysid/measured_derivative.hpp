// MeasuredDerivative: the "measured" ṡ of a profile trace, the target the model's ṡ_m is fitted
// to and scored against (paper Eq. 2-3). Host only.
//
//   linear acceleration (states 3-5): the IMU specific force rotated to NED with the estimated
//     attitude, plus gravity. Chosen over differentiating the estimated velocity because the
//     estimate is GPS-corrected at 5 Hz (its derivative carries the correction steps and the
//     filter's lag), while the IMU measures the force directly every tick with only white noise
//     and a slow bias. The same estimated attitude rotates the model's thrust, so a small attitude
//     error cancels in the thrust term instead of biasing the fit.
//   angular acceleration (9-11): centred difference of the low-pass filtered gyro.
//   position and Euler-angle rates (0-2, 6-8): centred difference of the filtered estimate
//     (yaw unwrapped).
// Every signal is smoothed by the same zero-phase centred moving average (width: quad 11 ticks =
// 27.5 ms, rover 3 ticks = 60 ms); the model side must be smoothed identically before comparing
// (smooth_states()). Rover: planar entries only (N, E, yaw rate), the rest 0.
//
// valid[k]: the whole filter window around k was armed and, for the quad, airborne (estimated
// height above home > 1 m: gear contact and the ground are not in the model; rover: forward
// speed > 0.5 m/s).
// Complexity O(n) / Allocates the arrays / any thread.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "host_tools/sysid/profile_trace.hpp"

namespace rvp::sysid {

using StateArray = std::array<double, 12>;

struct MeasuredDerivative {
  int filter_width = 1;
  std::vector<StateArray> d;     // per tick, StateIndex order
  std::vector<uint8_t> valid;    // per tick
  size_t valid_count = 0;
};

int default_filter_width(rvp::proto::VehicleType v);

MeasuredDerivative measure_derivative(const ProfileTrace& t);

// Applies the same centred moving average to each state column of per-tick values.
std::vector<StateArray> smooth_states(const std::vector<StateArray>& x, int width);

// The raw (unsmoothed) NED linear acceleration from the IMU at tick k.
std::array<double, 3> imu_accel_ned(const ProfileSample& s, rvp::proto::VehicleType v);

}  // namespace rvp::sysid
