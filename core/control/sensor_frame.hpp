// SensorFrame: everything the autopilot reads in one control tick. This is the boundary between
// the world (the field simulator's sensor models on the host, real drivers on a vehicle, or a
// recorded sensor-input stream in hardware-in-the-loop playback) and core/control.
//
// Frames: earth frame is local NED in metres from the home/origin point; body frame is FRD
// (x forward, y right, z down). All float32 (DESIGN.md §5). Slow sensors set `fresh` on the tick
// a new reading arrives; otherwise the struct holds the last reading and `fresh` is false.
#pragma once
#include <cstdint>

namespace rvp::core {

struct ImuSample {
  float gyro_body_radps[3];
  float accel_body_mps2[3];  // specific force (gravity included: about (0,0,-9.81) at rest, level)
};

struct GpsSample {
  bool fresh;
  bool has_fix;
  uint8_t num_sats;
  float pos_ned_m[3];    // down = -altitude above origin
  float vel_ned_mps[3];
  float hacc_m;          // reported horizontal accuracy
};

struct BaroSample {
  bool fresh;
  float alt_m;  // altitude above origin, positive up
};

struct MagSample {
  bool fresh;
  float field_body_ga[3];  // gauss
};

struct RangefinderSample {
  bool fresh;
  bool healthy;
  float dist_m;  // along body z (down-facing)
};

struct SensorFrame {
  uint64_t t_us;
  ImuSample imu;  // every tick
  GpsSample gps;
  BaroSample baro;
  MagSample mag;
  RangefinderSample range;
};

// Output of one control tick. Quad: normalised motor commands 0..1 in ArduPilot X-frame motor
// order (1 front-right CCW, 2 back-left CCW, 3 front-left CW, 4 back-right CW).
// Rover: throttle -1..1 and steering -1..1 in motor[0], motor[1]; motor[2..3] unused (0).
struct ActuatorCommand {
  float motor[4];
};

}  // namespace rvp::core
