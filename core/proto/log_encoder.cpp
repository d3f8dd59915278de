// Field numbers below are those of proto/log.proto; each emit_* writes its fields in increasing
// field-number order, as libprotobuf does.
#include "core/proto/log_encoder.hpp"

#include "core/proto/wire_fields.hpp"

namespace rvp::core::pb {
namespace {

template <class S, size_t N>
void field_string(S& s, uint32_t field, const FixedString<N>& str) noexcept {
  field_bytes(s, field, str.data(), str.size());
}

template <class S>
void field_vec3(S& s, uint32_t field, const float (&v)[3]) noexcept {
  field_packed_floats(s, field, v, 3U);
}

// ---- message bodies -------------------------------------------------------------------------

// Declared up front: kBody (below) calls them from inside sub-message fields, and ADL does not
// see into this unnamed namespace.
template <class S> void emit(S& s, const BootRecord& r) noexcept;
template <class S> void emit(S& s, const StateRecord& r) noexcept;
template <class S> void emit(S& s, const DisturbanceRecord& r) noexcept;
template <class S> void emit(S& s, const GpsReading& r) noexcept;
template <class S> void emit(S& s, const BaroReading& r) noexcept;
template <class S> void emit(S& s, const MagReading& r) noexcept;
template <class S> void emit(S& s, const RangefinderReading& r) noexcept;
template <class S> void emit(S& s, const RawSensorsRecord& r) noexcept;
template <class S> void emit(S& s, const ParamSetEvent& r) noexcept;
template <class S> void emit(S& s, const ModeChangeEvent& r) noexcept;
template <class S> void emit(S& s, const MissionItemEvent& r) noexcept;
template <class S> void emit(S& s, const ArmEvent& r) noexcept;
template <class S> void emit(S& s, const EventRecord& r) noexcept;
template <class S> void emit(S& s, const GapRecord& r) noexcept;

// Generic lambda handed to field_message: emits the body of any message type above.
constexpr auto kBody = [](auto& sink, const auto& msg) noexcept { emit(sink, msg); };

template <class S>
void emit(S& s, const BootRecord& r) noexcept {
  field_uint32(s, 1, r.format_version);
  field_enum(s, 2, r.vehicle);
  field_string(s, 3, r.model_id);
  field_fixed64(s, 4, r.model_digest);
  field_uint32(s, 5, r.loop_rate_hz);
  field_float(s, 6, r.state_rate_hz);
  field_string(s, 7, r.firmware_build);
  field_uint64(s, 8, r.boot_id);
  field_uint64(s, 9, r.t_us);
}

template <class S>
void emit(S& s, const StateRecord& r) noexcept {
  field_uint64(s, 1, r.t_us);
  field_vec3(s, 2, r.pos_ned_m);
  field_vec3(s, 3, r.vel_ned_mps);
  field_vec3(s, 4, r.euler_rad);
  field_vec3(s, 5, r.rates_body_radps);
}

template <class S>
void emit(S& s, const DisturbanceRecord& r) noexcept {
  field_uint64(s, 1, r.t_us);
  field_vec3(s, 2, r.lin_accel_ned_mps2);
  field_vec3(s, 3, r.ang_accel_body_radps2);
  field_float(s, 4, r.alpha);
  field_float(s, 5, r.rate_hz);
  field_packed_floats(s, 6, r.pred_err, r.pred_err_count);
}

template <class S>
void emit(S& s, const GpsReading& r) noexcept {
  field_bool(s, 1, r.fresh);
  field_enum(s, 2, r.fix);
  field_uint32(s, 3, r.num_sats);
  field_vec3(s, 4, r.pos_ned_m);
  field_vec3(s, 5, r.vel_ned_mps);
  field_float(s, 6, r.hacc_m);
}

template <class S>
void emit(S& s, const BaroReading& r) noexcept {
  field_bool(s, 1, r.fresh);
  field_float(s, 2, r.alt_m);
}

template <class S>
void emit(S& s, const MagReading& r) noexcept {
  field_bool(s, 1, r.fresh);
  field_vec3(s, 2, r.field_body_ga);
}

template <class S>
void emit(S& s, const RangefinderReading& r) noexcept {
  field_bool(s, 1, r.fresh);
  field_bool(s, 2, r.healthy);
  field_float(s, 3, r.dist_m);
}

template <class S>
void emit(S& s, const RawSensorsRecord& r) noexcept {
  field_uint64(s, 1, r.t_us);
  field_vec3(s, 2, r.gyro_body_radps);
  field_vec3(s, 3, r.accel_body_mps2);
  if (r.has_gps) {
    field_message(s, 4, r.gps, kBody);
  }
  if (r.has_baro) {
    field_message(s, 5, r.baro, kBody);
  }
  if (r.has_mag) {
    field_message(s, 6, r.mag, kBody);
  }
  if (r.has_range) {
    field_message(s, 7, r.range, kBody);
  }
}

template <class S>
void emit(S& s, const ParamSetEvent& r) noexcept {
  field_string(s, 1, r.name);
  field_float(s, 2, r.old_value);
  field_float(s, 3, r.new_value);
  field_enum(s, 4, r.source);
}

template <class S>
void emit(S& s, const ModeChangeEvent& r) noexcept {
  field_uint32(s, 1, r.old_mode);
  field_uint32(s, 2, r.new_mode);
  field_string(s, 3, r.new_name);
  field_uint32(s, 4, r.reason);
  field_enum(s, 5, r.source);
}

template <class S>
void emit(S& s, const MissionItemEvent& r) noexcept {
  field_uint32(s, 1, r.seq);
  field_uint32(s, 2, r.command);
  field_uint32(s, 3, r.frame);
  field_float(s, 4, r.param1);
  field_float(s, 5, r.param2);
  field_float(s, 6, r.param3);
  field_float(s, 7, r.param4);
  field_sint32(s, 8, r.x);
  field_sint32(s, 9, r.y);
  field_float(s, 10, r.z);
  field_uint32(s, 11, r.total);
  field_bool(s, 12, r.started);
}

template <class S>
void emit(S& s, const ArmEvent& r) noexcept {
  field_bool(s, 1, r.armed);
  field_uint32(s, 2, r.method);
  field_bool(s, 3, r.forced);
  field_string(s, 4, r.reason);
  field_enum(s, 5, r.source);
}

template <class S>
void emit(S& s, const EventRecord& r) noexcept {
  field_uint64(s, 1, r.t_us);
  switch (r.kind) {
    case EventKind::kParamSet: field_message(s, 2, r.param_set, kBody); break;
    case EventKind::kModeChange: field_message(s, 3, r.mode_change, kBody); break;
    case EventKind::kMissionItem: field_message(s, 4, r.mission_item, kBody); break;
    case EventKind::kArm: field_message(s, 5, r.arm, kBody); break;
    case EventKind::kNone: break;
  }
}

template <class S>
void emit(S& s, const GapRecord& r) noexcept {
  field_uint64(s, 1, r.t_first_us);
  field_uint64(s, 2, r.t_last_us);
  field_enum(s, 3, r.reason);
  field_uint32(s, 4, r.states);
  field_uint32(s, 5, r.disturbances);
  field_uint32(s, 6, r.raw_sensors);
  field_uint32(s, 7, r.events);
  field_uint32(s, 8, r.other);
  field_uint32(s, 9, r.bytes);
}

// ---- forms ----------------------------------------------------------------------------------

constexpr uint32_t record_field(const BootRecord&) noexcept { return 1; }
constexpr uint32_t record_field(const StateRecord&) noexcept { return 2; }
constexpr uint32_t record_field(const DisturbanceRecord&) noexcept { return 3; }
constexpr uint32_t record_field(const RawSensorsRecord&) noexcept { return 4; }
constexpr uint32_t record_field(const EventRecord&) noexcept { return 5; }
constexpr uint32_t record_field(const GapRecord&) noexcept { return 6; }

// LogRecord { <record_field> = msg }, i.e. tag, length, body.
template <class S, class R>
void emit_log_record(S& s, const R& r) noexcept {
  field_message(s, record_field(r), r, kBody);
}

template <class R>
size_t size_of(const R& r, Form form) noexcept {
  SizeCounter c;
  if (form == Form::kMessage) {
    emit(c, r);
    return c.size();
  }
  emit_log_record(c, r);
  if (form == Form::kLogRecord) {
    return c.size();
  }
  return varint_size(c.size()) + c.size();
}

template <class R>
Status encode_any(const R& r, Writer& w, Form form) noexcept {
  if (!ok(w.status())) {
    return w.status();
  }
  const size_t total = size_of(r, form);
  if (total > w.remaining()) {
    return Status::kNoSpace;
  }
  switch (form) {
    case Form::kMessage: emit(w, r); break;
    case Form::kLogRecord: emit_log_record(w, r); break;
    case Form::kFramed:
      w.put_varint(size_of(r, Form::kLogRecord));
      emit_log_record(w, r);
      break;
  }
  return w.status();
}

bool valid(const DisturbanceRecord& r) noexcept {
  return r.pred_err_count == 0U || r.pred_err_count == kPredErrCount;
}

}  // namespace

size_t encoded_size(const BootRecord& r, Form form) noexcept { return size_of(r, form); }
size_t encoded_size(const StateRecord& r, Form form) noexcept { return size_of(r, form); }
size_t encoded_size(const DisturbanceRecord& r, Form form) noexcept {
  // An invalid count is clamped for measuring only; encode() rejects it.
  if (!valid(r)) {
    DisturbanceRecord c = r;
    c.pred_err_count = 0;
    return size_of(c, form);
  }
  return size_of(r, form);
}
size_t encoded_size(const RawSensorsRecord& r, Form form) noexcept { return size_of(r, form); }
size_t encoded_size(const EventRecord& r, Form form) noexcept { return size_of(r, form); }
size_t encoded_size(const GapRecord& r, Form form) noexcept { return size_of(r, form); }

Status encode(const BootRecord& r, Writer& w, Form form) noexcept {
  return encode_any(r, w, form);
}
Status encode(const StateRecord& r, Writer& w, Form form) noexcept {
  return encode_any(r, w, form);
}
Status encode(const DisturbanceRecord& r, Writer& w, Form form) noexcept {
  if (!valid(r)) {
    return Status::kInvalidArgument;
  }
  return encode_any(r, w, form);
}
Status encode(const RawSensorsRecord& r, Writer& w, Form form) noexcept {
  return encode_any(r, w, form);
}
Status encode(const EventRecord& r, Writer& w, Form form) noexcept {
  return encode_any(r, w, form);
}
Status encode(const GapRecord& r, Writer& w, Form form) noexcept {
  return encode_any(r, w, form);
}

}  // namespace rvp::core::pb
