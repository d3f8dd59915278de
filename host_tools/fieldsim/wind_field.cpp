#include "host_tools/fieldsim/wind_field.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kTurbDt = 1.0 / 400.0;
}  // namespace

Eigen::Vector3d wind_from_direction(double speed_mps, double from_dir_deg) {
  const double d = from_dir_deg * kPi / 180.0;
  return Eigen::Vector3d(-speed_mps * std::cos(d), -speed_mps * std::sin(d), 0.0);
}

double gust_envelope(const GustProfile& g, double t_s) {
  const double t = t_s - g.t_start_s;
  if (t <= 0.0) return 0.0;
  if (t < g.rise_s) return 0.5 * (1.0 - std::cos(kPi * t / g.rise_s));
  if (t < g.rise_s + g.hold_s) return 1.0;
  const double tf = t - g.rise_s - g.hold_s;
  if (tf < g.fall_s) return 0.5 * (1.0 + std::cos(kPi * tf / g.fall_s));
  return 0.0;
}

WindField::WindField(const WindConfig& config, uint64_t seed)
    : config_(config), noise_(seed, StreamId::kTurbulence) {
  steady_ned_mps_ = wind_from_direction(config_.speed_mps, config_.from_dir_deg);
  if (config_.turbulence_mps > 0.0) {
    const double v_ref = std::max(3.0, config_.speed_mps);
    const double length = config_.turbulence_length_m > 0.0 ? config_.turbulence_length_m : 50.0;
    // Horizontal axes share sigma and length; the vertical component is weaker and shorter,
    // as at low altitude in the Dryden model.
    const double sigma[3] = {config_.turbulence_mps, config_.turbulence_mps,
                             0.6 * config_.turbulence_mps};
    const double len[3] = {length, length, 0.5 * length};
    for (int i = 0; i < 3; ++i) {
      const double a = std::exp(-v_ref * kTurbDt / len[i]);
      turb_a_[i] = a;
      turb_b_[i] = sigma[i] * std::sqrt(1.0 - a * a);
    }
    // Start in the stationary distribution, not at zero.
    for (int i = 0; i < 3; ++i) {
      turb_state_[i] = sigma[i] * noise_.gaussian(0, static_cast<uint32_t>(i));
    }
  }
}

Eigen::Vector3d WindField::sample(double t_s) {
  Eigen::Vector3d w = steady_ned_mps_;
  if (config_.turbulence_mps > 0.0) {
    const auto target = static_cast<uint64_t>(std::max(0.0, std::floor(t_s / kTurbDt + 1e-9)));
    while (turb_index_ < target) {
      ++turb_index_;
      const NoiseStream::Pair xy = noise_.gaussian_pair(turb_index_, 0);
      const double n[3] = {xy.a, xy.b, noise_.gaussian(turb_index_, 1)};
      for (int i = 0; i < 3; ++i) turb_state_[i] = turb_a_[i] * turb_state_[i] + turb_b_[i] * n[i];
    }
    w += turb_state_;
  }
  for (const GustProfile& g : config_.gusts) {
    const double e = gust_envelope(g, t_s);
    if (e > 0.0) w += wind_from_direction(g.speed_mps * e, g.from_dir_deg);
  }
  return w;
}

}  // namespace rvp::fieldsim
