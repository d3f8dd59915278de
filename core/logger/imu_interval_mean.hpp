// ImuIntervalMean: the mean IMU reading over the ticks since the last logged RawSensors record —
// the delta angle and delta velocity of that interval divided by its tick count (ArduPilot logs
// the same integrals as IMU DelAng/DelVel). The logger writes it in place of the instantaneous
// IMU reading of a RawSensors record (proto/SPEC.md "RawSensors"; the replay applies it to the
// ticks the interval covers, host_tools/replay/recorded_sensors.hpp).
//
// WHY: the IMU is read every tick but logged only with the adaptive Disturbance samples (tens per
// second) or the 2 Hz State records. An instantaneous reading held until the next
// record integrates to the wrong attitude and velocity whenever the rates change in between: a
// 0.3 s gyro spike logged by a few instantaneous readings integrates to whatever those readings
// happened to catch, and the forensics' IMU dead reckoning (spoofing start time, paper Eq. 7-15)
// sees a drift that is an artefact of the sampling. The interval mean carries the exact integral
// of what the vehicle's estimator integrated, whatever the record rate; at one record per tick it
// IS the reading (bit for bit: the first reading is copied, not added to zero).
//
// add() every tick with a finite reading; write_mean() when a record is built; restart() once the
// record was accepted by the ring (a refused record leaves its ticks to the next one, so the log's
// next record covers them). float32 sums (at most a few hundred readings of |x| < 200: relative
// rounding ~1e-7), core/math only: bit-identical on every target. Complexity O(6). Allocates no.
// RAM: 28 B. Callable from: the logger's (control) context.
#pragma once
#include <cstdint>

#include "core/control/sensor_frame.hpp"

namespace rvp::core {

class ImuIntervalMean {
 public:
  void add(const ImuSample& s) noexcept;
  // The mean of the readings since restart() into gyro/accel; unchanged when there was none
  // (the caller leaves the instantaneous reading there).
  void write_mean(float* gyro, float* accel) const noexcept;
  void restart() noexcept { n_ = 0u; }
  uint32_t count() const noexcept { return n_; }

 private:
  float sum_gyro_[3] = {};
  float sum_accel_[3] = {};
  uint32_t n_ = 0u;
};

}  // namespace rvp::core
