// LandDetector: PX4-style ground-contact / landed detector used by LAND and RTL (own code).
// Landed when, continuously for LAND_DET_TIME, the climb rate magnitude is below LAND_DET_VZ,
// the commanded collective thrust is below LAND_DET_THR x hover thrust (or the mixer's lower
// throttle limit is active), and the filtered earth-frame acceleration is below LAND_DET_ACC.
// Complexity O(1) / Allocates no / Callable from the control context.
#pragma once

#include "core/control/param_table.hpp"

namespace rvp::core {

class LandDetector {
 public:
  void load_params(const ParamTable& params) noexcept;
  void reset(bool landed) noexcept { landed_ = landed; timer_s_ = 0.0f; }

  // Returns landed(). `descending_commanded`: the controller is asking to go down (LAND).
  bool update(float vel_down_mps, float throttle, float hover_throttle, bool throttle_lower_limit,
              float accel_ef_filt_mps2, float dt_s) noexcept;

  bool landed() const noexcept { return landed_; }
  float timer_s() const noexcept { return timer_s_; }

 private:
  float vz_max_ = 0.5f;
  float thr_frac_ = 0.6f;
  float acc_max_ = 1.5f;
  float trigger_s_ = 1.0f;
  float timer_s_ = 0.0f;
  bool landed_ = true;
};

}  // namespace rvp::core
