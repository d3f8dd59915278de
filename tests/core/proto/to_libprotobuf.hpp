// Test-only: build the libprotobuf message equal to a core/proto record struct, field by field
// (host only). The reference our encoder is held to.
#pragma once
#include <string>

#include "core/proto/log_records.hpp"
#include "log.pb.h"

namespace rvp::test {

namespace cpb = rvp::core::pb;
namespace lp = rvp::proto;

template <size_t N>
std::string str(const cpb::FixedString<N>& s) {
  return std::string(s.data(), s.size());
}

template <class RepeatedField>
void set3(RepeatedField* out, const float (&v)[3]) {
  out->Clear();
  for (float x : v) {
    out->Add(x);
  }
}

inline lp::Boot to_pb(const cpb::BootRecord& r) {
  lp::Boot m;
  m.set_format_version(r.format_version);
  m.set_vehicle(static_cast<lp::VehicleType>(r.vehicle));
  m.set_model_id(str(r.model_id));
  m.set_model_digest(r.model_digest);
  m.set_loop_rate_hz(r.loop_rate_hz);
  m.set_state_rate_hz(r.state_rate_hz);
  m.set_firmware_build(str(r.firmware_build));
  m.set_boot_id(r.boot_id);
  m.set_t_us(r.t_us);
  return m;
}

inline lp::State to_pb(const cpb::StateRecord& r) {
  lp::State m;
  m.set_t_us(r.t_us);
  set3(m.mutable_pos_ned_m(), r.pos_ned_m);
  set3(m.mutable_vel_ned_mps(), r.vel_ned_mps);
  set3(m.mutable_euler_rad(), r.euler_rad);
  set3(m.mutable_rates_body_radps(), r.rates_body_radps);
  return m;
}

inline lp::Disturbance to_pb(const cpb::DisturbanceRecord& r) {
  lp::Disturbance m;
  m.set_t_us(r.t_us);
  set3(m.mutable_lin_accel_ned_mps2(), r.lin_accel_ned_mps2);
  set3(m.mutable_ang_accel_body_radps2(), r.ang_accel_body_radps2);
  m.set_alpha(r.alpha);
  m.set_rate_hz(r.rate_hz);
  for (size_t i = 0; i < r.pred_err_count; ++i) {
    m.add_pred_err(r.pred_err[i]);
  }
  return m;
}

inline lp::RawSensors to_pb(const cpb::RawSensorsRecord& r) {
  lp::RawSensors m;
  m.set_t_us(r.t_us);
  set3(m.mutable_gyro_body_radps(), r.gyro_body_radps);
  set3(m.mutable_accel_body_mps2(), r.accel_body_mps2);
  if (r.has_gps) {
    lp::GpsReading* g = m.mutable_gps();
    g->set_fresh(r.gps.fresh);
    g->set_fix(static_cast<lp::GpsFixType>(r.gps.fix));
    g->set_num_sats(r.gps.num_sats);
    set3(g->mutable_pos_ned_m(), r.gps.pos_ned_m);
    set3(g->mutable_vel_ned_mps(), r.gps.vel_ned_mps);
    g->set_hacc_m(r.gps.hacc_m);
  }
  if (r.has_baro) {
    lp::BaroReading* b = m.mutable_baro();
    b->set_fresh(r.baro.fresh);
    b->set_alt_m(r.baro.alt_m);
  }
  if (r.has_mag) {
    lp::MagReading* g = m.mutable_mag();
    g->set_fresh(r.mag.fresh);
    set3(g->mutable_field_body_ga(), r.mag.field_body_ga);
  }
  if (r.has_range) {
    lp::RangefinderReading* g = m.mutable_range();
    g->set_fresh(r.range.fresh);
    g->set_healthy(r.range.healthy);
    g->set_dist_m(r.range.dist_m);
  }
  return m;
}

inline lp::LogEvent to_pb(const cpb::EventRecord& r) {
  lp::LogEvent m;
  m.set_t_us(r.t_us);
  switch (r.kind) {
    case cpb::EventKind::kNone: break;
    case cpb::EventKind::kParamSet: {
      lp::ParamSetEvent* p = m.mutable_param_set();
      p->set_name(str(r.param_set.name));
      p->set_old_value(r.param_set.old_value);
      p->set_new_value(r.param_set.new_value);
      p->set_source(static_cast<lp::EventSource>(r.param_set.source));
      break;
    }
    case cpb::EventKind::kModeChange: {
      lp::ModeChangeEvent* p = m.mutable_mode_change();
      p->set_old_mode(r.mode_change.old_mode);
      p->set_new_mode(r.mode_change.new_mode);
      p->set_new_name(str(r.mode_change.new_name));
      p->set_reason(r.mode_change.reason);
      p->set_source(static_cast<lp::EventSource>(r.mode_change.source));
      break;
    }
    case cpb::EventKind::kMissionItem: {
      lp::MissionItemEvent* p = m.mutable_mission_item();
      const cpb::MissionItemEvent& e = r.mission_item;
      p->set_seq(e.seq);
      p->set_command(e.command);
      p->set_frame(e.frame);
      p->set_param1(e.param1);
      p->set_param2(e.param2);
      p->set_param3(e.param3);
      p->set_param4(e.param4);
      p->set_x(e.x);
      p->set_y(e.y);
      p->set_z(e.z);
      p->set_total(e.total);
      p->set_started(e.started);
      break;
    }
    case cpb::EventKind::kArm: {
      lp::ArmEvent* p = m.mutable_arm();
      p->set_armed(r.arm.armed);
      p->set_method(r.arm.method);
      p->set_forced(r.arm.forced);
      p->set_reason(str(r.arm.reason));
      p->set_source(static_cast<lp::EventSource>(r.arm.source));
      break;
    }
  }
  return m;
}

inline lp::Gap to_pb(const cpb::GapRecord& r) {
  lp::Gap m;
  m.set_t_first_us(r.t_first_us);
  m.set_t_last_us(r.t_last_us);
  m.set_reason(static_cast<lp::GapReason>(r.reason));
  m.set_states(r.states);
  m.set_disturbances(r.disturbances);
  m.set_raw_sensors(r.raw_sensors);
  m.set_events(r.events);
  m.set_other(r.other);
  m.set_bytes(r.bytes);
  return m;
}

// LogRecord wrapping: one overload per member of the `record` oneof.
inline void set_record(lp::LogRecord& l, const lp::Boot& m) { *l.mutable_boot() = m; }
inline void set_record(lp::LogRecord& l, const lp::State& m) { *l.mutable_state() = m; }
inline void set_record(lp::LogRecord& l, const lp::Disturbance& m) { *l.mutable_disturbance() = m; }
inline void set_record(lp::LogRecord& l, const lp::RawSensors& m) { *l.mutable_raw_sensors() = m; }
inline void set_record(lp::LogRecord& l, const lp::LogEvent& m) { *l.mutable_event() = m; }
inline void set_record(lp::LogRecord& l, const lp::Gap& m) { *l.mutable_gap() = m; }

template <class Record>
lp::LogRecord to_pb_log_record(const Record& r) {
  lp::LogRecord l;
  set_record(l, to_pb(r));
  return l;
}

}  // namespace rvp::test
