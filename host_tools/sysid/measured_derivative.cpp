#include "host_tools/sysid/measured_derivative.hpp"

#include <cmath>

#include "core/model/rover_model.hpp"
#include "host_tools/sysid/signal_filter.hpp"

namespace rvp::sysid {
namespace {

constexpr double kGravity = 9.80665;
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinQuadHeight_m = 1.0;
// Below walking pace the plant's tyres (regularised slip at standstill) turn the rover in ways
// no speed-proportional model describes; the model's domain is a moving rover.
constexpr float kMinRoverSpeed_mps = 0.5f;
// Static accelerometer calibration: at least this long standing still before the first arming.
constexpr double kMinStaticDuration_s = 0.5;
// "Still": the GPS-aided estimate's noise on a standing vehicle is a few cm/s, its gyro reads
// bias and noise only.
constexpr double kMaxStaticSpeed_mps = 0.3;
constexpr double kMaxStaticRate_radps = 0.05;

std::vector<double> column(const std::vector<StateArray>& x, int i) {
  std::vector<double> c(x.size());
  for (size_t k = 0; k < x.size(); ++k) c[k] = x[k][static_cast<size_t>(i)];
  return c;
}

std::vector<double> unwrap(const std::vector<double>& a) {
  std::vector<double> out(a);
  for (size_t k = 1; k < a.size(); ++k) {
    double d = a[k] - a[k - 1];
    if (d > kPi) d -= 2.0 * kPi;
    else if (d < -kPi) d += 2.0 * kPi;
    out[k] = out[k - 1] + d;
  }
  return out;
}

}  // namespace

std::array<double, 3> static_accel_bias(const ProfileTrace& t, size_t* samples) {
  // The ticks before the first arming, while the estimate says the vehicle stands still.
  double sum[3] = {0.0, 0.0, 0.0};
  size_t count = 0;
  for (const ProfileSample& s : t.samples) {
    if (s.armed) break;
    const double speed2 = static_cast<double>(s.est.vel_ned_mps[0]) * static_cast<double>(s.est.vel_ned_mps[0]) +
                          static_cast<double>(s.est.vel_ned_mps[1]) * static_cast<double>(s.est.vel_ned_mps[1]) +
                          static_cast<double>(s.est.vel_ned_mps[2]) * static_cast<double>(s.est.vel_ned_mps[2]);
    const double rate2 = static_cast<double>(s.gyro_radps[0]) * static_cast<double>(s.gyro_radps[0]) +
                         static_cast<double>(s.gyro_radps[1]) * static_cast<double>(s.gyro_radps[1]) +
                         static_cast<double>(s.gyro_radps[2]) * static_cast<double>(s.gyro_radps[2]);
    if (speed2 > kMaxStaticSpeed_mps * kMaxStaticSpeed_mps || rate2 > kMaxStaticRate_radps * kMaxStaticRate_radps) continue;
    for (int i = 0; i < 3; ++i) sum[i] += static_cast<double>(s.accel_mps2[i]);
    ++count;
  }
  if (samples != nullptr) *samples = count;
  const double min_ticks = kMinStaticDuration_s / t.dt_s();
  if (static_cast<double>(count) < min_ticks) return {0.0, 0.0, 0.0};
  const double c = static_cast<double>(count);
  // Level and still: the specific force is (0, 0, −g); the rest is bias. A rover's vertical
  // axis is not used by its model.
  const bool quad = t.vehicle == rvp::proto::VEHICLE_QUAD;
  return {sum[0] / c, sum[1] / c, quad ? sum[2] / c + kGravity : 0.0};
}

int default_filter_width(rvp::proto::VehicleType v) { return v == rvp::proto::VEHICLE_QUAD ? 11 : 3; }

std::array<double, 3> imu_accel_ned(const ProfileSample& s, rvp::proto::VehicleType v,
                                    const std::array<double, 3>& bias_body) {
  const double fx = static_cast<double>(s.accel_mps2[0]) - bias_body[0], fy = static_cast<double>(s.accel_mps2[1]) - bias_body[1],
               fz = static_cast<double>(s.accel_mps2[2]) - bias_body[2];
  const double cy = std::cos(s.est.euler_rad[2]), sy = std::sin(s.est.euler_rad[2]);
  if (v == rvp::proto::VEHICLE_ROVER) return {cy * fx - sy * fy, sy * fx + cy * fy, 0.0};
  const double cr = std::cos(s.est.euler_rad[0]), sr = std::sin(s.est.euler_rad[0]);
  const double cp = std::cos(s.est.euler_rad[1]), sp = std::sin(s.est.euler_rad[1]);
  // Body-to-NED rotation, ZYX Euler.
  const double n = cy * cp * fx + (cy * sp * sr - sy * cr) * fy + (cy * sp * cr + sy * sr) * fz;
  const double e = sy * cp * fx + (sy * sp * sr + cy * cr) * fy + (sy * sp * cr - cy * sr) * fz;
  const double d = -sp * fx + cp * sr * fy + cp * cr * fz + kGravity;
  return {n, e, d};
}

std::vector<StateArray> smooth_states(const std::vector<StateArray>& x, int width) {
  std::vector<StateArray> y(x.size());
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> c = centred_moving_average(column(x, i), width);
    for (size_t k = 0; k < x.size(); ++k) y[k][static_cast<size_t>(i)] = c[k];
  }
  return y;
}

bool is_differenced_state(int i) { return i < 3 || i > 5; }

std::vector<StateArray> smooth_like_measured(const std::vector<StateArray>& model, int width) {
  std::vector<StateArray> y = smooth_states(model, width);
  for (int i = 0; i < 12; ++i) {
    if (!is_differenced_state(i)) continue;
    const std::vector<double> c = centred_difference_response(column(y, i));
    for (size_t k = 0; k < y.size(); ++k) y[k][static_cast<size_t>(i)] = c[k];
  }
  return y;
}

MeasuredDerivative measure_derivative(const ProfileTrace& t) {
  MeasuredDerivative m;
  const bool quad = t.vehicle == rvp::proto::VEHICLE_QUAD;
  m.filter_width = default_filter_width(t.vehicle);
  const size_t n = t.samples.size();
  const double dt = t.dt_s();
  std::vector<StateArray> raw(n);
  for (size_t k = 0; k < n; ++k) {
    const ProfileSample& s = t.samples[k];
    StateArray& r = raw[k];
    for (int i = 0; i < 3; ++i) {
      r[static_cast<size_t>(i)] = s.est.pos_ned_m[i];
      r[static_cast<size_t>(6 + i)] = s.est.euler_rad[i];
      r[static_cast<size_t>(9 + i)] = s.gyro_radps[i];
    }
  }
  m.accel_bias_body = static_accel_bias(t, &m.bias_samples);
  for (size_t k = 0; k < n; ++k) {
    const std::array<double, 3> a = imu_accel_ned(t.samples[k], t.vehicle, m.accel_bias_body);
    for (int i = 0; i < 3; ++i) raw[k][static_cast<size_t>(3 + i)] = a[static_cast<size_t>(i)];
  }
  const std::vector<double> yaw = unwrap(column(raw, 8));  // before smoothing across ±π
  for (size_t k = 0; k < n; ++k) raw[k][8] = yaw[k];
  const std::vector<StateArray> f = smooth_states(raw, m.filter_width);
  m.d.assign(n, StateArray{});
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> c = column(f, i);
    const std::vector<double> d = is_differenced_state(i) ? centred_difference(c, dt) : c;
    for (size_t k = 0; k < n; ++k) m.d[k][static_cast<size_t>(i)] = d[k];
  }
  if (!quad) {
    for (size_t k = 0; k < n; ++k) {
      for (int i : {2, 5, 6, 7, 9, 10}) m.d[k][static_cast<size_t>(i)] = 0.0;
    }
  }
  // Validity over the filter window (plus the difference's neighbours).
  const long h = (m.filter_width - 1) / 2 + 1;
  std::vector<uint8_t> ok(n, 0);
  for (size_t k = 0; k < n; ++k) {
    const ProfileSample& s = t.samples[k];
    const bool in_domain = quad ? -static_cast<double>(s.est.pos_ned_m[2]) > kMinQuadHeight_m
                                : std::fabs(rvp::core::model::rover_body_velocity(s.est).forward_mps) > kMinRoverSpeed_mps;
    ok[k] = s.armed && in_domain ? 1 : 0;
  }
  m.valid.assign(n, 0);
  long run = 0;  // consecutive ok samples ending at k
  std::vector<long> run_end(n, 0);
  for (size_t k = 0; k < n; ++k) {
    run = ok[k] ? run + 1 : 0;
    run_end[k] = run;
  }
  for (long k = h; k + h < static_cast<long>(n); ++k) {
    if (run_end[static_cast<size_t>(k + h)] >= 2 * h + 1) {
      m.valid[static_cast<size_t>(k)] = 1;
      ++m.valid_count;
    }
  }
  return m;
}

}  // namespace rvp::sysid
