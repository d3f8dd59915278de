// MeasuredDerivative: the "measured" ṡ of a profile trace, the target the model's ṡ_m is fitted
// to and scored against (paper Eq. 2-3). Host only.
//
//   linear acceleration (states 3-5): the IMU specific force minus the accelerometer's static
//     bias (static_accel_bias()), rotated to NED with the estimated attitude, plus gravity. Chosen over differentiating the estimated velocity because the
//     estimate is GPS-corrected at 5 Hz (its derivative carries the correction steps and the
//     filter's lag), while the IMU measures the force directly every tick with only white noise
//     and a slow bias. The same estimated attitude rotates the model's thrust, so a small attitude
//     error cancels in the thrust term instead of biasing the fit.
//   angular acceleration (9-11): centred difference of the low-pass filtered gyro.
//   position and Euler-angle rates (0-2, 6-8): centred difference of the filtered estimate
//     (yaw unwrapped).
// Every signal is smoothed by the same zero-phase centred moving average (width: quad 11 ticks =
// 27.5 ms, rover 3 ticks = 60 ms); the model side must be smoothed identically before comparing
// (smooth_like_measured()). Rover: planar entries only (N, E, yaw rate), the rest 0.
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
  std::array<double, 3> accel_bias_body{};  // static_accel_bias(), removed from states 3-5
  size_t bias_samples = 0;                  // ticks it was averaged over (0: not calibrated)
  std::vector<StateArray> d;     // per tick, StateIndex order
  std::vector<uint8_t> valid;    // per tick
  size_t valid_count = 0;
};

int default_filter_width(rvp::proto::VehicleType v);

MeasuredDerivative measure_derivative(const ProfileTrace& t);

// Applies the same centred moving average to each state column of per-tick values.
std::vector<StateArray> smooth_states(const std::vector<StateArray>& x, int width);

// A model's per-tick ṡ_m filtered as the measured ṡ is: smooth_states(), then, for the states
// whose measurement is a centred difference (all but the IMU accelerations 3-5),
// centred_difference_response() (signal_filter.hpp).
std::vector<StateArray> smooth_like_measured(const std::vector<StateArray>& model, int width);
// Whether state i's measured derivative is a centred difference.
bool is_differenced_state(int i);

// The accelerometer bias in body axes from the ticks before the first arming, standing level and
// still on the ground (estimated speed < 0.3 m/s, gyro < 0.05 rad/s; the profile flights of `rvplayer fly` start so
// for one second): the specific force is then (0, 0, −g), so the mean reading minus that is the
// bias — ArduPilot's level calibration. Turn-on biases are ~0.1 m/s² and drift ~0.01 m/s² over a
// flight; an uncorrected one is a constant body-frame "force" that rotates into N/E with the
// heading (the model's thrust uses the same estimated attitude, so attitude errors cancel, but an
// IMU bias does not). Zeros (no correction) when fewer than 0.5 s of such ticks exist; rover:
// x and y only. `samples` receives the tick count.
std::array<double, 3> static_accel_bias(const ProfileTrace& t, size_t* samples = nullptr);

// The raw (unsmoothed) NED linear acceleration from the IMU at tick k, `bias_body` removed first.
std::array<double, 3> imu_accel_ned(const ProfileSample& s, rvp::proto::VehicleType v,
                                    const std::array<double, 3>& bias_body = {});

}  // namespace rvp::sysid
