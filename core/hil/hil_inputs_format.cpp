#include "core/hil/hil_inputs_format.hpp"

#include <cstring>

#include "core/hil/little_endian.hpp"

namespace rvp::core::hil {
namespace {

// Logger model entry layout, derived from the coefficient counts so a model that gains a
// coefficient can never make two fields overlap (it did once: quad 8 -> 10 ran into the rover's).
constexpr uint32_t kModelQuadOffset = 4;
constexpr uint32_t kModelRoverOffset = kModelQuadOffset + 4u * model::QuadCoefficients::kCount;
constexpr uint32_t kModelEmaxOffset = kModelRoverOffset + 4u * model::RoverCoefficients::kCount;
constexpr uint32_t kModelDigestOffset = kModelEmaxOffset + 4u * kLoggedStateCount;
constexpr uint32_t kModelIdOffset = kModelDigestOffset + 8u;
constexpr uint32_t kModelEntryBytes = kModelIdOffset + pb::kModelIdChars;
static_assert(kModelEntryBytes == 168, "hil_inputs.bin v1 model entry (host_tools/fieldsim/SPEC.md)");
constexpr uint32_t kLoggerEntryBytes = 16;
constexpr uint32_t kMediumEntryBytes = 36;
constexpr uint32_t kEntryHeadBytes = 4;

bool printable(char c) noexcept { return c >= 0x20 && c <= 0x7E; }

// A NUL-padded name field of `n` bytes: printable chars, then only NULs.
bool decode_name(const uint8_t* in, uint32_t n, char* out) noexcept {
  uint32_t len = 0;
  while (len < n && in[len] != 0u) {
    if (!printable(static_cast<char>(in[len]))) return false;
    out[len] = static_cast<char>(in[len]);
    ++len;
  }
  for (uint32_t i = len; i < n; ++i) {
    if (in[i] != 0u) return false;
  }
  out[len] = '\0';
  return true;
}

// NUL-padded copy of at most kHilNameChars characters (the field needs no terminator).
void put_name(uint8_t* out, const char* name) noexcept {
  for (uint32_t i = 0; i < kHilNameChars && name[i] != '\0'; ++i) out[i] = static_cast<uint8_t>(name[i]);
}

bool valid_mission_cmd(uint16_t c) noexcept {
  return c == 16u || c == 19u || c == 20u || c == 21u || c == 22u;
}

uint8_t* put_entry_head(uint8_t* p, HilConfigTag tag, uint32_t len) noexcept {
  put_u16(p, static_cast<uint16_t>(tag));
  put_u16(p + 2, static_cast<uint16_t>(len));
  return p + kEntryHeadBytes;
}

void encode_model(const LoggerModel& m, uint8_t* p) noexcept {
  std::memset(p, 0, kModelEntryBytes);
  p[0] = static_cast<uint8_t>(m.vehicle);
  p[1] = static_cast<uint8_t>(m.model_id.size());
  const auto q = m.quad.to_array();
  for (uint32_t i = 0; i < q.size(); ++i) put_f32(p + kModelQuadOffset + 4 * i, q[i]);
  const auto r = m.rover.to_array();
  for (uint32_t i = 0; i < r.size(); ++i) put_f32(p + kModelRoverOffset + 4 * i, r[i]);
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) put_f32(p + kModelEmaxOffset + 4 * i, m.e_max[i]);
  put_u64(p + kModelDigestOffset, m.coeff_digest);
  if (m.model_id.size() != 0u) std::memcpy(p + kModelIdOffset, m.model_id.data(), m.model_id.size());
}

Status decode_model(const uint8_t* p, LoggerModel* m) noexcept {
  const uint8_t vehicle = p[0];
  const uint8_t id_len = p[1];
  if ((vehicle != 1u && vehicle != 2u) || id_len > pb::kModelIdChars) return Status::kCorrupt;
  m->vehicle = static_cast<pb::VehicleType>(vehicle);
  std::array<float, model::QuadCoefficients::kCount> q{};
  for (uint32_t i = 0; i < q.size(); ++i) q[i] = get_f32(p + kModelQuadOffset + 4 * i);
  m->quad = model::QuadCoefficients::from_array(q);
  std::array<float, model::RoverCoefficients::kCount> r{};
  for (uint32_t i = 0; i < r.size(); ++i) r[i] = get_f32(p + kModelRoverOffset + 4 * i);
  m->rover = model::RoverCoefficients::from_array(r);
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) {
    m->e_max[i] = get_f32(p + kModelEmaxOffset + 4 * i);
    if (!(m->e_max[i] > -3.4e38f && m->e_max[i] < 3.4e38f)) return Status::kCorrupt;  // NaN / inf
  }
  m->coeff_digest = get_u64(p + kModelDigestOffset);
  // assign() checks the alphabet (printable ASCII), as the Boot record needs it.
  if (!ok(m->model_id.assign(reinterpret_cast<const char*>(p + kModelIdOffset), id_len))) return Status::kCorrupt;
  return Status::kOk;
}

void encode_medium(const HilLogMedium& m, uint8_t* p) noexcept {
  std::memset(p, 0, kMediumEntryBytes);
  put_u32(p, m.sectors);
  put_u32(p + 4, m.preferred_write_sectors);
  put_u32(p + 8, m.store_buffer_sectors);
  p[12] = m.full_policy;
  p[13] = m.seal_on_sync ? 1u : 0u;
  p[14] = m.writer_sync_after_event ? 1u : 0u;
  put_u32(p + 16, m.writer_max_records_per_step);
  put_u32(p + 20, m.writer_sync_every_records);
  put_u64(p + 24, m.writer_sync_interval_us);
}

Status decode_medium(const uint8_t* p, HilLogMedium* m) noexcept {
  HilLogMedium v;
  v.sectors = get_u32(p);
  v.preferred_write_sectors = get_u32(p + 4);
  v.store_buffer_sectors = get_u32(p + 8);
  v.full_policy = p[12];
  v.seal_on_sync = p[13] != 0u;
  v.writer_sync_after_event = p[14] != 0u;
  v.writer_max_records_per_step = get_u32(p + 16);
  v.writer_sync_every_records = get_u32(p + 20);
  v.writer_sync_interval_us = get_u64(p + 24);
  if (v.sectors < 2u || v.preferred_write_sectors == 0u || v.store_buffer_sectors == 0u || v.full_policy > 1u ||
      v.writer_max_records_per_step == 0u) {
    return Status::kCorrupt;
  }
  *m = v;
  return Status::kOk;
}

}  // namespace

void encode_hil_inputs_header(const HilInputsHeader& h, uint8_t out[kHilInputsHeaderBytes]) noexcept {
  std::memset(out, 0, kHilInputsHeaderBytes);
  std::memcpy(out, kHilInputsMagic, sizeof kHilInputsMagic);
  put_u16(out + 8, h.format_version);
  put_u16(out + 10, h.command_bytes);
  put_u16(out + 12, h.vehicle);
  put_u16(out + 14, h.rate_hz);
  put_u64(out + 16, h.seed);
  put_u32(out + 24, h.config_bytes);
  put_u32(out + 28, h.command_count);
}

Status decode_hil_inputs_header(const uint8_t* in, HilInputsHeader* out) noexcept {
  if (std::memcmp(in, kHilInputsMagic, sizeof kHilInputsMagic) != 0) return Status::kCorrupt;
  HilInputsHeader h{};
  h.format_version = get_u16(in + 8);
  h.command_bytes = get_u16(in + 10);
  h.vehicle = get_u16(in + 12);
  h.rate_hz = get_u16(in + 14);
  h.seed = get_u64(in + 16);
  h.config_bytes = get_u32(in + 24);
  h.command_count = get_u32(in + 28);
  if (h.format_version != kHilInputsVersion || h.command_bytes != kHilCommandBytes ||
      (h.vehicle != 1u && h.vehicle != 2u) || h.rate_hz == 0u || h.config_bytes > kHilConfigMaxBytes) {
    return Status::kCorrupt;
  }
  *out = h;
  return Status::kOk;
}

void encode_hil_command(const HilCommand& c, uint8_t out[kHilCommandBytes]) noexcept {
  std::memset(out, 0, kHilCommandBytes);
  put_u64(out, c.tick);
  put_u64(out + 8, c.t_us);
  out[16] = static_cast<uint8_t>(c.kind);
  put_u16(out + 18, c.index);
  uint8_t* payload = out + 20;
  switch (c.kind) {
    case HilCommandKind::kParamSet:
      put_name(payload, c.name);
      put_f32(payload + 16, c.value);
      break;
    case HilCommandKind::kSetMode:
      put_name(payload, c.name);
      break;
    case HilCommandKind::kArm:
      out[17] = c.arm ? 1u : 0u;
      break;
    case HilCommandKind::kMissionItem:
      out[17] = c.item.here ? 1u : 0u;
      put_u16(payload, static_cast<uint16_t>(c.item.cmd));
      put_f32(payload + 4, c.item.x_m);
      put_f32(payload + 8, c.item.y_m);
      put_f32(payload + 12, c.item.alt_m);
      put_f32(payload + 16, c.item.param);
      break;
    case HilCommandKind::kMissionLoad:
      break;
  }
}

Status decode_hil_command(const uint8_t* in, HilCommand* out) noexcept {
  HilCommand c;
  c.tick = get_u64(in);
  c.t_us = get_u64(in + 8);
  const uint8_t kind = in[16];
  const uint8_t flag = in[17];
  c.index = get_u16(in + 18);
  const uint8_t* payload = in + 20;
  switch (kind) {
    case static_cast<uint8_t>(HilCommandKind::kParamSet):
      c.kind = HilCommandKind::kParamSet;
      if (!decode_name(payload, kHilNameChars, c.name) || c.name[0] == '\0') return Status::kCorrupt;
      c.value = get_f32(payload + 16);
      break;
    case static_cast<uint8_t>(HilCommandKind::kSetMode):
      c.kind = HilCommandKind::kSetMode;
      if (!decode_name(payload, kHilNameChars, c.name)) return Status::kCorrupt;
      break;
    case static_cast<uint8_t>(HilCommandKind::kArm):
      c.kind = HilCommandKind::kArm;
      if (flag > 1u) return Status::kCorrupt;
      c.arm = flag == 1u;
      break;
    case static_cast<uint8_t>(HilCommandKind::kMissionItem): {
      c.kind = HilCommandKind::kMissionItem;
      const uint16_t cmd = get_u16(payload);
      if (flag > 1u || !valid_mission_cmd(cmd) || c.index >= Mission::kCapacity) return Status::kCorrupt;
      c.item.cmd = static_cast<MissionCmd>(cmd);
      c.item.here = flag == 1u;
      c.item.x_m = get_f32(payload + 4);
      c.item.y_m = get_f32(payload + 8);
      c.item.alt_m = get_f32(payload + 12);
      c.item.param = get_f32(payload + 16);
      break;
    }
    case static_cast<uint8_t>(HilCommandKind::kMissionLoad):
      c.kind = HilCommandKind::kMissionLoad;
      if (c.index > Mission::kCapacity) return Status::kCorrupt;
      break;
    default:
      return Status::kCorrupt;
  }
  *out = c;
  return Status::kOk;
}

uint32_t encode_hil_config(const HilConfig& c, uint8_t* out, uint32_t cap) noexcept {
  uint32_t build_len = 0;
  while (build_len < pb::kFirmwareBuildChars && c.firmware_build[build_len] != '\0') ++build_len;
  const uint32_t total = 4 * kEntryHeadBytes + kModelEntryBytes + kLoggerEntryBytes + build_len + kMediumEntryBytes;
  if (total > cap) return 0;
  uint8_t* p = put_entry_head(out, HilConfigTag::kLoggerModel, kModelEntryBytes);
  encode_model(c.model, p);
  p = put_entry_head(p + kModelEntryBytes, HilConfigTag::kLoggerConfig, kLoggerEntryBytes);
  std::memset(p, 0, kLoggerEntryBytes);
  put_u32(p, c.logger.loop_rate_hz);
  put_u32(p + 4, c.logger.state_rate_mhz);
  put_f32(p + 8, c.logger.alpha_min);
  p[12] = c.logger.log_raw_sensors ? 1u : 0u;
  p[13] = c.logger.log_pred_err ? 1u : 0u;
  p = put_entry_head(p + kLoggerEntryBytes, HilConfigTag::kFirmwareBuild, build_len);
  if (build_len != 0u) std::memcpy(p, c.firmware_build, build_len);
  p = put_entry_head(p + build_len, HilConfigTag::kLogMedium, kMediumEntryBytes);
  encode_medium(c.medium, p);
  return total;
}

Status decode_hil_config(const uint8_t* in, uint32_t len, HilConfig* out) noexcept {
  HilConfig c = *out;
  uint32_t pos = 0;
  while (pos < len) {
    if (len - pos < kEntryHeadBytes) return Status::kCorrupt;
    const uint16_t tag = get_u16(in + pos);
    const uint32_t n = get_u16(in + pos + 2);
    pos += kEntryHeadBytes;
    if (n > len - pos) return Status::kCorrupt;
    const uint8_t* v = in + pos;
    pos += n;
    switch (tag) {
      case static_cast<uint16_t>(HilConfigTag::kLoggerModel):
        if (n != kModelEntryBytes || !ok(decode_model(v, &c.model))) return Status::kCorrupt;
        break;
      case static_cast<uint16_t>(HilConfigTag::kLoggerConfig):
        if (n != kLoggerEntryBytes) return Status::kCorrupt;
        c.logger.loop_rate_hz = get_u32(v);
        c.logger.state_rate_mhz = get_u32(v + 4);
        c.logger.alpha_min = get_f32(v + 8);
        c.logger.log_raw_sensors = v[12] != 0u;
        c.logger.log_pred_err = v[13] != 0u;
        if (c.logger.loop_rate_hz == 0u || c.logger.state_rate_mhz == 0u ||
            !(c.logger.alpha_min >= 0.0f && c.logger.alpha_min <= 1.0f)) {
          return Status::kCorrupt;
        }
        break;
      case static_cast<uint16_t>(HilConfigTag::kFirmwareBuild):
        if (n > pb::kFirmwareBuildChars) return Status::kCorrupt;
        for (uint32_t i = 0; i < n; ++i) {
          if (!printable(static_cast<char>(v[i]))) return Status::kCorrupt;
          c.firmware_build[i] = static_cast<char>(v[i]);
        }
        c.firmware_build[n] = '\0';
        break;
      case static_cast<uint16_t>(HilConfigTag::kLogMedium):
        if (n != kMediumEntryBytes || !ok(decode_medium(v, &c.medium))) return Status::kCorrupt;
        break;
      default:
        break;  // a later version's entry: skipped
    }
  }
  *out = c;
  return Status::kOk;
}

}  // namespace rvp::core::hil
