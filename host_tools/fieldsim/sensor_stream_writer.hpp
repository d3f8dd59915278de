// SensorStreamWriter: writes sensors.bin, the exact sensor frames the autopilot read (after
// spoofing) and the commands it produced, one 112-byte record per tick. Format: SPEC.md next to
// this file. Host only.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

inline constexpr uint16_t kSensorStreamVersion = 1;
inline constexpr size_t kSensorStreamHeaderBytes = 32;
inline constexpr size_t kSensorStreamRecordBytes = 112;

class SensorStreamWriter final : public FlightObserver {
 public:
  // Throws std::runtime_error when the file cannot be created.
  SensorStreamWriter(const std::string& path, uint16_t vehicle, uint16_t rate_hz, uint64_t seed);
  ~SensorStreamWriter() override;
  SensorStreamWriter(const SensorStreamWriter&) = delete;
  SensorStreamWriter& operator=(const SensorStreamWriter&) = delete;

  void on_tick(const TickRecord& r) override;
  void close();  // patches record_count; throws on a write error
  uint64_t records() const { return count_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  uint64_t count_ = 0;
};

// Reads one record back (tests, HIL playback): core::hil::decode_sensor_record, the decoder the
// firmware images use. `rec` points at kSensorStreamRecordBytes bytes.
rvp::core::SensorFrame decode_sensor_record(const unsigned char* rec, rvp::core::ActuatorCommand* cmd);

}  // namespace rvp::fieldsim
