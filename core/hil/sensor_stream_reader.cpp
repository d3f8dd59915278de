#include "core/hil/sensor_stream_reader.hpp"

#include <cstring>

#include "core/hil/little_endian.hpp"

namespace rvp::core::hil {

int32_t read_fully(ByteSource& src, uint8_t* dst, uint32_t n) noexcept {
  uint32_t got = 0;
  while (got < n) {
    const int32_t r = src.read(dst + got, n - got);
    if (r < 0) {
      return -1;
    }
    if (r == 0) {
      break;
    }
    got += static_cast<uint32_t>(r);
  }
  return static_cast<int32_t>(got);
}

SensorFrame decode_sensor_record(const uint8_t* b, ActuatorCommand* cmd) noexcept {
  SensorFrame s{};
  s.t_us = get_u64(b);
  for (int i = 0; i < 3; ++i) {
    s.imu.gyro_body_radps[i] = get_f32(b + 8 + 4 * i);
    s.imu.accel_body_mps2[i] = get_f32(b + 20 + 4 * i);
    s.gps.pos_ned_m[i] = get_f32(b + 40 + 4 * i);
    s.gps.vel_ned_mps[i] = get_f32(b + 52 + 4 * i);
    s.mag.field_body_ga[i] = get_f32(b + 72 + 4 * i);
  }
  s.gps.fresh = (b[32] & 1u) != 0u;
  s.gps.has_fix = (b[32] & 2u) != 0u;
  s.gps.num_sats = b[33];
  s.baro.fresh = (b[34] & 1u) != 0u;
  s.mag.fresh = (b[35] & 1u) != 0u;
  s.range.fresh = (b[36] & 1u) != 0u;
  s.range.healthy = (b[36] & 2u) != 0u;
  s.gps.hacc_m = get_f32(b + 64);
  s.baro.alt_m = get_f32(b + 68);
  s.range.dist_m = get_f32(b + 84);
  if (cmd != nullptr) {
    for (int i = 0; i < 4; ++i) {
      cmd->motor[i] = get_f32(b + 88 + 4 * i);
    }
  }
  return s;
}

Status parse_sensor_stream_header(const uint8_t* b, SensorStreamHeader* out) noexcept {
  if (std::memcmp(b, kSensorStreamMagic, sizeof kSensorStreamMagic) != 0) {
    return Status::kCorrupt;
  }
  SensorStreamHeader h{};
  h.format_version = get_u16(b + 8);
  h.record_bytes = get_u16(b + 10);
  h.vehicle = get_u16(b + 12);
  h.rate_hz = get_u16(b + 14);
  h.seed = get_u64(b + 16);
  h.record_count = get_u64(b + 24);
  const bool vehicle_ok = h.vehicle == 1u || h.vehicle == 2u;
  if (h.format_version != kSensorStreamVersion || h.record_bytes != kSensorStreamRecordBytes || !vehicle_ok ||
      h.rate_hz == 0u) {
    return Status::kCorrupt;
  }
  *out = h;
  return Status::kOk;
}

Status SensorStreamReader::open() noexcept {
  uint8_t h[kSensorStreamHeaderBytes];
  const int32_t n = read_fully(src_, h, sizeof h);
  if (n < 0) {
    sticky_ = Status::kIoError;
  } else if (static_cast<uint32_t>(n) < sizeof h) {
    sticky_ = Status::kCorrupt;
  } else {
    sticky_ = parse_sensor_stream_header(h, &header_);
  }
  open_ = ok(sticky_);
  return sticky_;
}

Status SensorStreamReader::next(SensorFrame* frame, ActuatorCommand* cmd) noexcept {
  if (!open_) {
    return ok(sticky_) ? Status::kInvalidArgument : sticky_;
  }
  if (!ok(sticky_)) {
    return sticky_;
  }
  const bool counted = header_.record_count != 0u;
  uint8_t rec[kSensorStreamRecordBytes];
  if (counted && read_ == header_.record_count) {
    // The stream must end exactly here (SPEC: length = header + count x record).
    const int32_t extra = read_fully(src_, rec, 1u);
    sticky_ = extra < 0 ? Status::kIoError : (extra == 0 ? Status::kNotFound : Status::kCorrupt);
    return sticky_;
  }
  const int32_t n = read_fully(src_, rec, sizeof rec);
  if (n < 0) {
    sticky_ = Status::kIoError;
    return sticky_;
  }
  if (static_cast<uint32_t>(n) < sizeof rec) {
    // Unfinished stream: its whole records were valid, the torn tail is dropped. A counted one
    // that ends early is truncated.
    sticky_ = counted ? Status::kCorrupt : Status::kNotFound;
    return sticky_;
  }
  const SensorFrame f = decode_sensor_record(rec, cmd);
  if (read_ != 0u && f.t_us <= last_t_us_) {
    sticky_ = Status::kCorrupt;
    return sticky_;
  }
  last_t_us_ = f.t_us;
  ++read_;
  *frame = f;
  return Status::kOk;
}

}  // namespace rvp::core::hil
