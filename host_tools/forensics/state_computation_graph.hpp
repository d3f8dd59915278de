// StateComputationGraph (SCG, paper §IV-B, Fig. 7): which sensors feed which fused states, as
// data. A fusion node (⊗) is a state computed as a weighted combination of several sensors; two
// sensors meeting at one fusion node are redundant, so one can verify the other. Sensors carry
// a validation order: low-order (position) sensors first, because the genuine accident state is
// a position and integrating high-order sensors (IMU) drifts.
//
//   quadrotor: pos_xy = GPS ⊗ IMU;  pos_z = GPS ⊗ baro ⊗ rangefinder ⊗ IMU;  yaw = IMU ⊗ compass
//              (IMU = gyro + accel: tilt is gyro ⊗ accel inside the IMU node)
//   rover:     pos_xy = GPS ⊗ IMU;  yaw = IMU ⊗ compass ⊗ GPS (course over ground)
// The accident states (genuine, measured at the accident site) are pos_xy and, for the quad,
// pos_z. Host only; value types; no allocation beyond the vectors.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace rvp::forensics {

enum class ScgSensor : uint8_t { kGps, kBaro, kRangefinder, kImu, kCompass };

struct ScgFusion {
  std::string state;              // "pos_xy", "pos_z", "yaw"
  std::vector<ScgSensor> inputs;  // sensors fused into it
};

struct StateComputationGraph {
  std::string vehicle;
  std::vector<ScgSensor> sensors;          // in validation order
  std::vector<ScgFusion> fusions;
  std::vector<std::string> accident_states;  // states the genuine accident state verifies
};

StateComputationGraph quad_scg();
StateComputationGraph rover_scg();

const char* sensor_name(ScgSensor s);  // "GPS", "Baro", "Rangefinder", "IMU", "Compass"
char sensor_letter(ScgSensor s);       // G B R I C (paper Table V "SCG path")

// A reference for a verification: a verified sensor, or the genuine accident state of a fusion.
struct ScgReference {
  bool accident = false;  // the genuine accident state of `state`
  ScgSensor sensor = ScgSensor::kGps;
  std::string state;      // the fusion node where the two data paths meet
};

// References that make `s` verifiable given the verified (and excluded, i.e. spoofed) sensors:
// for every fusion containing s, each verified input other than s, plus the accident state when
// the fusion's state is one. Empty = not verifiable.
std::vector<ScgReference> references_for(const StateComputationGraph& g, ScgSensor s,
                                         const std::vector<ScgSensor>& verified);

}  // namespace rvp::forensics
