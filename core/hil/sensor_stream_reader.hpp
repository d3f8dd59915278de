// SensorStreamReader — parses sensors.bin (format v1, host_tools/fieldsim/SPEC.md), the sensor
// frames the autopilot read during `rvplayer fly`, from any ByteSource. The one decoder of the
// format on every target: the M4 firmware (semihosting file), the A7/x86-64 firmware build
// (POSIX file) and host tools share it, so HIL playback reads the same bits everywhere.
//
// Input is outside bytes: every field is checked (magic, version, record size, vehicle, rate,
// record count vs. stream length, strictly increasing t_us) and a bad stream is reported as
// kCorrupt, never trusted. An unfinished stream (record_count 0) yields its whole records and
// then ends; a trailing partial record is dropped.
// Calling context: thread mode / a normal thread (the source may block). RAM: ~64 B + the
// source. Complexity of next(): O(record bytes). Allocates no.
#pragma once
#include <cstdint>

#include "core/control/sensor_frame.hpp"
#include "core/hil/byte_source.hpp"
#include "hal/status.hpp"

namespace rvp::core::hil {

inline constexpr uint16_t kSensorStreamVersion = 1;
inline constexpr uint32_t kSensorStreamHeaderBytes = 32;
inline constexpr uint32_t kSensorStreamRecordBytes = 112;
inline constexpr char kSensorStreamMagic[8] = {'R', 'V', 'P', 'S', 'E', 'N', 'S', '1'};

struct SensorStreamHeader {
  uint16_t format_version;
  uint16_t record_bytes;
  uint16_t vehicle;  // rvp.proto.VehicleType: 1 quad, 2 rover
  uint16_t rate_hz;
  uint64_t seed;
  uint64_t record_count;  // 0 = the writer did not finish
};

// Decodes one 112-byte record. `cmd` may be null. Complexity O(1). Allocates no.
SensorFrame decode_sensor_record(const uint8_t* rec, ActuatorCommand* cmd) noexcept;

// Validates a 32-byte header; kCorrupt on any bad field. Complexity O(1). Allocates no.
[[nodiscard]] Status parse_sensor_stream_header(const uint8_t* bytes, SensorStreamHeader* out) noexcept;

class SensorStreamReader {
 public:
  explicit SensorStreamReader(ByteSource& src) noexcept : src_(src) {}

  // Reads and validates the header. kIoError (source failed), kCorrupt (short or invalid).
  [[nodiscard]] Status open() noexcept;
  const SensorStreamHeader& header() const noexcept { return header_; }

  // Next frame (and the recorded command, if cmd != null). kOk; kNotFound at the regular end of
  // the stream; kCorrupt when it is truncated before record_count, longer than record_count,
  // or times do not increase; kIoError from the source. After an error every call repeats it.
  [[nodiscard]] Status next(SensorFrame* frame, ActuatorCommand* cmd) noexcept;
  uint64_t records_read() const noexcept { return read_; }

 private:
  ByteSource& src_;
  SensorStreamHeader header_{};
  uint64_t read_{0};
  uint64_t last_t_us_{0};
  Status sticky_{Status::kOk};
  bool open_{false};
};

}  // namespace rvp::core::hil
