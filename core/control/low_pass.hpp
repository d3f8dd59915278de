// LowPass: first-order IIR low-pass filter, alpha = dt / (dt + 1/(2*pi*fc)); fc <= 0 passes the
// input through. The first sample initialises the output. Complexity O(1) / Allocates no.
#pragma once

#include "core/control/math_shim.hpp"

namespace rvp::core {

inline float low_pass_alpha(float cutoff_hz, float dt_s) noexcept {
  if (cutoff_hz <= 0.0f || dt_s <= 0.0f) return 1.0f;
  const float rc = 1.0f / (cm::kTwoPi * cutoff_hz);
  return dt_s / (dt_s + rc);
}

class LowPass {
 public:
  float apply(float x, float cutoff_hz, float dt_s) noexcept {
    if (!init_) { y_ = x; init_ = true; return y_; }
    y_ += low_pass_alpha(cutoff_hz, dt_s) * (x - y_);
    return y_;
  }
  void reset(float y) noexcept { y_ = y; init_ = true; }
  void clear() noexcept { init_ = false; y_ = 0.0f; }
  float get() const noexcept { return y_; }

 private:
  float y_ = 0.0f;
  bool init_ = false;
};

}  // namespace rvp::core
