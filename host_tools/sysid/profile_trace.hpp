// ProfileTrace: a profile.csv read back (format: host_tools/fieldsim/profile_trace_writer.hpp and
// fieldsim/SPEC.md), the only input of system identification. Host only.
//
// read_profile_trace() accepts a profile.csv path or a flight directory holding one. It checks
// the header line (magic, version, vehicle, rate), the column line, every row's field count and
// numbers, strictly increasing t_us at the header's rate, and finite values; any violation throws
// TraceError naming file, line and what was expected. It also returns the file's SHA-256 (the
// model file records which traces it was fitted on).
//
// Complexity O(file size) / Allocates the rows / any thread (no shared state).
#pragma once
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common.pb.h"
#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"

namespace rvp::sysid {

class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProfileSample {
  uint64_t t_us = 0;
  rvp::core::VehicleState est{};  // the autopilot's estimate after this tick's update
  float gyro_radps[3] = {};
  float accel_mps2[3] = {};
  rvp::core::ActuatorCommand cmd{};  // output of this tick, applied until the next one
  bool armed = false;
};

struct ProfileTrace {
  std::string path;
  std::string name;  // "<scenario>_s<seed>"
  rvp::proto::VehicleType vehicle = rvp::proto::VEHICLE_UNKNOWN;
  uint32_t rate_hz = 0;
  uint64_t seed = 0;
  std::string scenario;
  std::array<uint8_t, 32> sha256{};
  std::vector<ProfileSample> samples;

  double dt_s() const { return 1.0 / static_cast<double>(rate_hz); }
};

// Throws TraceError (format, content) or std::runtime_error (cannot open).
ProfileTrace read_profile_trace(const std::string& path_or_dir);

const char* vehicle_name(rvp::proto::VehicleType v);  // "quad", "rover", "unknown"

}  // namespace rvp::sysid
