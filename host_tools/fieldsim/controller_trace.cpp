#include "host_tools/fieldsim/controller_trace.hpp"

#include <algorithm>
#include <cmath>

#include "core/math/basic.hpp"

namespace rvp::fieldsim {
namespace {

double d(float x) { return static_cast<double>(x); }

double norm3(const float a[3], const float b[3]) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += (d(a[i]) - d(b[i])) * (d(a[i]) - d(b[i]));
  return std::sqrt(s);
}

// Horizontal distance of p from the line through the leg (origin == dest: from the point).
double crosstrack_m(const rvp::core::NavTarget& t, const float p[3]) {
  const double ax = d(t.leg_origin_ned_m[0]), ay = d(t.leg_origin_ned_m[1]);
  const double dx = d(t.leg_dest_ned_m[0]) - ax, dy = d(t.leg_dest_ned_m[1]) - ay;
  const double px = d(p[0]) - ax, py = d(p[1]) - ay;
  const double len = std::hypot(dx, dy);
  if (len < 1e-6) return std::hypot(px, py);
  return std::fabs(px * dy - py * dx) / len;
}

}  // namespace

const char* controller_name(Controller c) {
  switch (c) {
    case Controller::kPosition: return "position controller";
    case Controller::kVelocity: return "velocity controller";
    case Controller::kAttitude: return "attitude (angle) controller";
    case Controller::kRate: return "rate controller";
    case Controller::kNavigation: return "navigation (L1) controller";
    case Controller::kSpeed: return "speed controller";
    case Controller::kSteering: return "steering-rate controller";
  }
  return "?";
}

ControllerSample controller_sample_of(const TickRecord& r, bool rover) {
  ControllerSample s;
  s.t_s = r.t_s;
  const rvp::core::NavTarget& nav = *r.nav_target;
  const rvp::core::AttitudeTarget& att = *r.attitude_target;
  const rvp::core::VehicleState& e = *r.estimate;
  s.active = r.armed && nav.valid;
  if (!s.active) return s;
  auto at = [&s](Controller c) -> float& { return s.error[static_cast<size_t>(c)]; };
  if (rover) {
    at(Controller::kNavigation) = static_cast<float>(crosstrack_m(nav, e.pos_ned_m));
    const double speed = std::hypot(d(e.vel_ned_mps[0]), d(e.vel_ned_mps[1]));
    at(Controller::kSpeed) = static_cast<float>(std::fabs(std::fabs(d(att.speed_mps)) - speed));
    at(Controller::kSteering) = static_cast<float>(std::fabs(d(att.rates_body_radps[2]) - d(e.rates_body_radps[2])));
    return s;
  }
  at(Controller::kPosition) = static_cast<float>(norm3(nav.pos_ned_m, e.pos_ned_m));
  at(Controller::kVelocity) = static_cast<float>(norm3(nav.vel_ned_mps, e.vel_ned_mps));
  double ang = 0.0;
  for (int i = 0; i < 3; ++i) ang = std::max(ang, std::fabs(d(rvp::math::wrap_pi(att.euler_rad[i] - e.euler_rad[i]))));
  at(Controller::kAttitude) = static_cast<float>(ang);
  at(Controller::kRate) = static_cast<float>(norm3(att.rates_body_radps, e.rates_body_radps));
  return s;
}

}  // namespace rvp::fieldsim
