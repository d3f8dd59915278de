// L1Nav implementation (see l1_nav.hpp).
#include "core/control/l1_nav.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {

void L1Nav::load_params(const ParamTable& t) noexcept {
  period_s_ = t.get(ParamId::NAVL1_PERIOD);
  damping_ = t.get(ParamId::NAVL1_DAMPING);
}

float L1Nav::update(const float origin[2], const float dest[2], const float pos[2],
                    float heading_rad, float speed_mps) noexcept {
  const float ln = dest[0] - origin[0], le = dest[1] - origin[1];
  length_m_ = cm::sqrt(ln * ln + le * le);
  const float un = length_m_ > 1.0e-3f ? ln / length_m_ : 1.0f;
  const float ue = length_m_ > 1.0e-3f ? le / length_m_ : 0.0f;
  const float rn = pos[0] - origin[0], re = pos[1] - origin[1];
  along_m_ = rn * un + re * ue;
  xtrack_m_ = un * re - ue * rn;  // + = vehicle right of the track
  const float dn = dest[0] - pos[0], de = dest[1] - pos[1];
  dist_dest_m_ = cm::sqrt(dn * dn + de * de);
  const float l1 = cm::fmax(damping_ * period_s_ * speed_mps / cm::kPi, 1.0f);
  float ahead;
  if (cm::fabs(xtrack_m_) < l1) {
    ahead = cm::sqrt(l1 * l1 - xtrack_m_ * xtrack_m_);
  } else {
    ahead = 0.1f * l1;  // far off the track: head for it almost perpendicularly
  }
  float aim_n, aim_e;
  if (along_m_ + ahead >= length_m_) {
    aim_n = dest[0];
    aim_e = dest[1];
  } else {
    const float a = cm::fmax(along_m_, 0.0f) + ahead;
    aim_n = origin[0] + un * a;
    aim_e = origin[1] + ue * a;
  }
  const float bearing = cm::atan2(aim_e - pos[1], aim_n - pos[0]);
  const float eta = cm::constrain(cm::wrap_pi(bearing - heading_rad), -cm::kHalfPi, cm::kHalfPi);
  return 2.0f * speed_mps * speed_mps * cm::sin(eta) / l1;
}

}  // namespace rvp::core
