#include "host_tools/fieldsim/sensor_stream_writer.hpp"

#include <cstring>
#include <stdexcept>

#include "core/hil/sensor_stream_reader.hpp"

namespace rvp::fieldsim {
static_assert(kSensorStreamVersion == rvp::core::hil::kSensorStreamVersion &&
                  kSensorStreamHeaderBytes == rvp::core::hil::kSensorStreamHeaderBytes &&
                  kSensorStreamRecordBytes == rvp::core::hil::kSensorStreamRecordBytes,
              "writer and the core reader must agree on the sensors.bin layout");
namespace {

void put_u16(unsigned char* p, uint16_t v) {
  p[0] = static_cast<unsigned char>(v & 0xFFU);
  p[1] = static_cast<unsigned char>(v >> 8);
}
void put_u64(unsigned char* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<unsigned char>((v >> (8 * i)) & 0xFFU);
}
void put_f32(unsigned char* p, float v) {
  uint32_t u = 0;
  std::memcpy(&u, &v, 4);
  for (int i = 0; i < 4; ++i) p[i] = static_cast<unsigned char>((u >> (8 * i)) & 0xFFU);
}
}  // namespace

SensorStreamWriter::SensorStreamWriter(const std::string& path, uint16_t vehicle, uint16_t rate_hz,
                                       uint64_t seed)
    : path_(path) {
  f_ = std::fopen(path.c_str(), "wb");
  if (f_ == nullptr) throw std::runtime_error(path + ": cannot create");
  unsigned char h[kSensorStreamHeaderBytes] = {};
  std::memcpy(h, "RVPSENS1", 8);
  put_u16(h + 8, kSensorStreamVersion);
  put_u16(h + 10, static_cast<uint16_t>(kSensorStreamRecordBytes));
  put_u16(h + 12, vehicle);
  put_u16(h + 14, rate_hz);
  put_u64(h + 16, seed);
  put_u64(h + 24, 0);
  std::fwrite(h, 1, sizeof h, f_);
}

SensorStreamWriter::~SensorStreamWriter() {
  if (f_ != nullptr) std::fclose(f_);
}

void SensorStreamWriter::on_tick(const TickRecord& r) {
  const rvp::core::SensorFrame& s = *r.frame;
  unsigned char b[kSensorStreamRecordBytes] = {};
  put_u64(b, s.t_us);
  for (int i = 0; i < 3; ++i) {
    put_f32(b + 8 + 4 * i, s.imu.gyro_body_radps[i]);
    put_f32(b + 20 + 4 * i, s.imu.accel_body_mps2[i]);
    put_f32(b + 40 + 4 * i, s.gps.pos_ned_m[i]);
    put_f32(b + 52 + 4 * i, s.gps.vel_ned_mps[i]);
    put_f32(b + 72 + 4 * i, s.mag.field_body_ga[i]);
  }
  b[32] = static_cast<unsigned char>((s.gps.fresh ? 1U : 0U) | (s.gps.has_fix ? 2U : 0U));
  b[33] = s.gps.num_sats;
  b[34] = s.baro.fresh ? 1U : 0U;
  b[35] = s.mag.fresh ? 1U : 0U;
  b[36] = static_cast<unsigned char>((s.range.fresh ? 1U : 0U) | (s.range.healthy ? 2U : 0U));
  put_f32(b + 64, s.gps.hacc_m);
  put_f32(b + 68, s.baro.alt_m);
  put_f32(b + 84, s.range.dist_m);
  for (int i = 0; i < 4; ++i) put_f32(b + 88 + 4 * i, r.cmd->motor[i]);
  std::fwrite(b, 1, sizeof b, f_);
  ++count_;
}

void SensorStreamWriter::close() {
  if (f_ == nullptr) return;
  unsigned char c[8];
  put_u64(c, count_);
  bool bad = std::fseek(f_, 24, SEEK_SET) != 0;
  bad = bad || std::fwrite(c, 1, 8, f_) != 8;
  bad = bad || std::ferror(f_) != 0;
  bad = (std::fclose(f_) != 0) || bad;
  f_ = nullptr;
  if (bad) throw std::runtime_error(path_ + ": write failed");
}

// One decoder of the format on every target: the core HIL reader's (what the firmware images run).
rvp::core::SensorFrame decode_sensor_record(const unsigned char* b, rvp::core::ActuatorCommand* cmd) {
  return rvp::core::hil::decode_sensor_record(b, cmd);
}

}  // namespace rvp::fieldsim
