#include "host_tools/fieldsim/accident_detector.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {

AccidentDetector::AccidentDetector(const rvp::proto::AccidentDefinition& def,
                                   const PlannedPath& path, double tick_rate_hz)
    : def_(def), path_(path) {
  decim_ = std::max(1, static_cast<int>(std::lround(tick_rate_hz / 50.0)));
  const double window_s = def_.oscillation_window_s() > 0.0 ? def_.oscillation_window_s() : 2.0;
  window_.assign(static_cast<size_t>(std::max(2L, std::lround(window_s * 50.0))), Eigen::Vector2d::Zero());
}

void AccidentDetector::latch(const std::string& kind, const AccidentInputs& in, double value) {
  acc_.happened = true;
  acc_.kind = kind;
  acc_.t_s = in.t_s;
  acc_.pos_ned_m = in.truth->pos_ned_m;
  acc_.speed_mps = in.truth->vel_ned_mps.norm();
  acc_.value = value;
}

bool AccidentDetector::update(const AccidentInputs& in) {
  if (acc_.happened) return true;
  if (def_.crash() && in.crash != nullptr && in.crash->crashed()) {
    latch(std::string("crash:") + crash_kind_name(in.crash->kind), in, in.crash->speed_mps);
    acc_.t_s = std::min(acc_.t_s, in.crash->t_s);
    acc_.pos_ned_m = in.crash->pos_ned_m;
    acc_.speed_mps = in.crash->speed_mps;
    acc_.obstacle = in.crash->obstacle;
    return true;
  }
  if (def_.collision_contact_s() > 0.0 && in.contact_obstacle >= 0 &&
      in.contact_s > def_.collision_contact_s()) {
    latch("collision", in, in.contact_s);
    acc_.obstacle = in.contact_obstacle;
    return true;
  }
  if (def_.max_deviation_m() > 0.0 && in.on_mission) {
    const double d = path_.distance_m(in.truth->pos_ned_m.x(), in.truth->pos_ned_m.y());
    if (d > def_.max_deviation_m()) {
      latch("deviation", in, d);
      return true;
    }
  }
  if (def_.oscillation_deg() > 0.0 && ++decim_count_ >= decim_) {
    decim_count_ = 0;
    const Eigen::Vector3d e = euler_zyx(in.truth->att_body_to_ned) * (180.0 / 3.14159265358979323846);
    window_[window_next_] = Eigen::Vector2d(e.x(), e.y());
    window_next_ = (window_next_ + 1) % window_.size();
    window_fill_ = std::min(window_fill_ + 1, window_.size());
    if (window_fill_ == window_.size()) {
      Eigen::Vector2d lo = window_[0];
      Eigen::Vector2d hi = window_[0];
      for (const Eigen::Vector2d& v : window_) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      const double p2p = (hi - lo).maxCoeff();
      if (p2p > def_.oscillation_deg()) {
        latch("oscillation", in, p2p);
        return true;
      }
    }
  }
  return false;
}

}  // namespace rvp::fieldsim
