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

int default_filter_width(rvp::proto::VehicleType v) { return v == rvp::proto::VEHICLE_QUAD ? 11 : 3; }

std::array<double, 3> imu_accel_ned(const ProfileSample& s, rvp::proto::VehicleType v) {
  const double fx = s.accel_mps2[0], fy = s.accel_mps2[1], fz = s.accel_mps2[2];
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
    const std::array<double, 3> a = imu_accel_ned(s, t.vehicle);
    for (int i = 0; i < 3; ++i) r[static_cast<size_t>(3 + i)] = a[static_cast<size_t>(i)];
  }
  const std::vector<double> yaw = unwrap(column(raw, 8));  // before smoothing across ±π
  for (size_t k = 0; k < n; ++k) raw[k][8] = yaw[k];
  const std::vector<StateArray> f = smooth_states(raw, m.filter_width);
  m.d.assign(n, StateArray{});
  for (int i = 0; i < 12; ++i) {
    const std::vector<double> c = column(f, i);
    const bool is_accel = i >= 3 && i <= 5;
    const std::vector<double> d = is_accel ? c : centred_difference(c, dt);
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
