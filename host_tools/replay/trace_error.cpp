#include "host_tools/replay/trace_error.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace rvp::replay {
namespace {

Eigen::Quaterniond quat(const rvp::core::VehicleState& s) {
  return Eigen::AngleAxisd(s.euler_rad[2], Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(s.euler_rad[1], Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(s.euler_rad[0], Eigen::Vector3d::UnitX());
}

}  // namespace

double position_error_m(const rvp::core::VehicleState& a, const rvp::core::VehicleState& b) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = static_cast<double>(a.pos_ned_m[i]) - static_cast<double>(b.pos_ned_m[i]);
    s += d * d;
  }
  return std::sqrt(s);
}

double attitude_error_deg(const rvp::core::VehicleState& a, const rvp::core::VehicleState& b) {
  return quat(a).angularDistance(quat(b)) * 180.0 / 3.14159265358979323846;
}

void TraceErrorAccumulator::add(const rvp::core::VehicleState& r, const rvp::core::VehicleState& ref) {
  const double p = position_error_m(r, ref);
  const double a = attitude_error_deg(r, ref);
  sum_pos_ += p;
  sum_att_ += a;
  e_.max_pos_m = std::max(e_.max_pos_m, p);
  e_.max_att_deg = std::max(e_.max_att_deg, a);
  ++e_.samples;
}

TraceError TraceErrorAccumulator::finish() const {
  TraceError e = e_;
  if (e.samples > 0) {
    e.mean_pos_m = sum_pos_ / static_cast<double>(e.samples);
    e.mean_att_deg = sum_att_ / static_cast<double>(e.samples);
  }
  return e;
}

}  // namespace rvp::replay
