// import_px4 (see px4_import.hpp): the tick grid, the sensors, the estimate and the commands; the
// events are px4_events.cpp's.
#include "host_tools/importers/px4_import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>

#include "host_tools/importers/import_text.hpp"
#include "host_tools/importers/px4_events.hpp"
#include "host_tools/importers/px4_geo_origin.hpp"
#include "host_tools/importers/px4_series.hpp"
#include "host_tools/importers/tick_grid.hpp"
#include "host_tools/importers/timeline.hpp"

namespace rvp::importers {
namespace {

constexpr int kDownwardFacing = 25;  // distance_sensor.orientation ROTATION_DOWNWARD_FACING
std::string hz(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f Hz", v);
  return buf;
}

float f32(double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; }

struct Streams {
  TopicSeries imu, gps, baro, mag, range, lpos, att, rates, motors, outputs, servos;
};

// The sensor, estimate and output streams, each cut to its timeline (timeline.hpp).
Streams find_streams(const UlogFile& log) {
  Streams s;
  s.imu = TopicSeries(log.topic("sensor_combined"), true);
  const UlogTopic* gps = log.topic("vehicle_gps_position");
  s.gps = TopicSeries(gps != nullptr ? gps : log.topic("sensor_gps"), true);
  s.baro = TopicSeries(log.topic("vehicle_air_data"), true);
  s.mag = TopicSeries(log.topic("vehicle_magnetometer"), true);
  s.range = TopicSeries(log.topic("distance_sensor"), true);
  s.lpos = TopicSeries(log.topic("vehicle_local_position"), true);
  s.att = TopicSeries(log.topic("vehicle_attitude"), true);
  s.rates = TopicSeries(log.topic("vehicle_angular_velocity"), true);
  s.motors = TopicSeries(log.topic("actuator_motors"), true);
  s.outputs = TopicSeries(log.topic("actuator_outputs"), true);
  s.servos = TopicSeries(log.topic("actuator_servos"), true);
  return s;
}

void warn_off_timeline(const Streams& s, ImportedFlight* f) {
  size_t total = 0;
  std::string where;
  for (const TopicSeries* t : {&s.imu, &s.gps, &s.baro, &s.mag, &s.range, &s.lpos, &s.att, &s.rates, &s.motors,
                               &s.outputs, &s.servos}) {
    if (t->off_timeline() == 0) continue;
    total += t->off_timeline();
    where += (where.empty() ? "" : ", ") + t->name() + " " + std::to_string(t->off_timeline()) + " (the first at " +
             seconds_text(t->first_off_timeline_us()) + ")";
  }
  if (total == 0) return;
  f->warnings.push_back(std::to_string(total) +
                        " samples had a timestamp off their topic's timeline (a jump away from the samples around "
                        "them, which go on without them: a damaged time) and were dropped: " + where);
}

// GPS position columns: PX4 <= 1.13 int32 1e-7 deg / mm, >= 1.14 float64 deg / m.
struct GpsColumns {
  int lat, lon, alt, vn, ve, vd, sats, fix, eph;
  double deg_scale, alt_scale;
  explicit GpsColumns(const TopicSeries& s) {
    const bool legacy = s.col("lat") >= 0;
    lat = s.col(legacy ? "lat" : "latitude_deg");
    lon = s.col(legacy ? "lon" : "longitude_deg");
    alt = s.col(legacy ? "alt" : "altitude_msl_m");
    deg_scale = legacy ? 1e-7 : 1.0;
    alt_scale = legacy ? 1e-3 : 1.0;
    vn = s.col("vel_n_m_s");
    ve = s.col("vel_e_m_s");
    vd = s.col("vel_d_m_s");
    sats = s.col("satellites_used");
    fix = s.col("fix_type");
    eph = s.col("eph");
  }
};

GeoOrigin find_origin(const Streams& s) {
  GeoOrigin o;
  const int rlat = s.lpos.col("ref_lat"), rlon = s.lpos.col("ref_lon"), ralt = s.lpos.col("ref_alt"),
            global = s.lpos.col("xy_global");
  for (size_t i = 0; i < s.lpos.size() && rlat >= 0 && global >= 0; ++i) {
    if (s.lpos.at(i, global) > 0.5 && std::isfinite(s.lpos.at(i, rlat))) {
      o = GeoOrigin{true, s.lpos.at(i, rlat), s.lpos.at(i, rlon), ralt >= 0 ? s.lpos.at(i, ralt) : 0.0,
                    "vehicle_local_position reference"};
      return o;
    }
  }
  const GpsColumns c(s.gps);
  for (size_t i = 0; i < s.gps.size(); ++i) {
    if (s.gps.at(i, c.fix) >= 3.0) {
      return GeoOrigin{true, s.gps.at(i, c.lat) * c.deg_scale, s.gps.at(i, c.lon) * c.deg_scale,
                       s.gps.at(i, c.alt) * c.alt_scale, "first 3-D GPS fix"};
    }
  }
  return o;
}

// The estimate's position and velocity at t: linear interpolation between the samples around it.
// Column indices of `names[0..n)` in `s` (resolved once: a long log has millions of lookups).
template <size_t N>
std::array<int, N> columns(const TopicSeries& s, const std::string& array_name) {
  std::array<int, N> c{};
  for (size_t k = 0; k < N; ++k) c[k] = s.col(array_name + "[" + std::to_string(k) + "]");
  return c;
}

std::array<int, 6> lpos_columns(const TopicSeries& s) {
  return {s.col("x"), s.col("y"), s.col("z"), s.col("vx"), s.col("vy"), s.col("vz")};
}

void interpolate_lpos(const TopicSeries& s, const std::array<int, 6>& cols, const HoldCursor& c, uint64_t t_us,
                      rvp::core::VehicleState* out) {
  if (!s.present()) return;
  const size_t i1 = std::min(c.count(), s.size() - 1);
  const size_t i0 = c.any() ? c.latest() : 0;
  const double span = static_cast<double>(s.t_us(i1)) - static_cast<double>(s.t_us(i0));
  const double w = span > 0.0 ? (static_cast<double>(t_us) - static_cast<double>(s.t_us(i0))) / span : 0.0;
  for (int k = 0; k < 6; ++k) {
    const int col = cols[static_cast<size_t>(k)];
    const double v = s.at(i0, col) + std::clamp(w, 0.0, 1.0) * (s.at(i1, col) - s.at(i0, col));
    (k < 3 ? out->pos_ned_m[k] : out->vel_ned_mps[k - 3]) = f32(v);
  }
}

// ZYX Euler angles of the body-to-NED quaternion (w, x, y, z), interpolated by normalised lerp.
void interpolate_attitude(const TopicSeries& s, const std::array<int, 4>& cols, const HoldCursor& c, uint64_t t_us,
                          rvp::core::VehicleState* out) {
  if (!s.present()) return;
  const size_t i1 = std::min(c.count(), s.size() - 1);
  const size_t i0 = c.any() ? c.latest() : 0;
  const double span = static_cast<double>(s.t_us(i1)) - static_cast<double>(s.t_us(i0));
  const double w =
      std::clamp(span > 0.0 ? (static_cast<double>(t_us) - static_cast<double>(s.t_us(i0))) / span : 0.0, 0.0, 1.0);
  double q0[4], q1[4], dot = 0.0;
  for (int k = 0; k < 4; ++k) {
    const int col = cols[static_cast<size_t>(k)];
    q0[k] = s.at(i0, col);
    q1[k] = s.at(i1, col);
    dot += q0[k] * q1[k];
  }
  double q[4], norm = 0.0;
  for (int k = 0; k < 4; ++k) {
    q[k] = (1.0 - w) * q0[k] + w * (dot < 0.0 ? -q1[k] : q1[k]);  // q and -q are one attitude
    norm += q[k] * q[k];
  }
  if (!(norm > 0.0)) return;
  norm = std::sqrt(norm);
  const double qw = q[0] / norm, qx = q[1] / norm, qy = q[2] / norm, qz = q[3] / norm;
  out->euler_rad[0] = f32(std::atan2(2.0 * (qw * qx + qy * qz), 1.0 - 2.0 * (qx * qx + qy * qy)));
  out->euler_rad[1] = f32(std::asin(std::clamp(2.0 * (qw * qy - qz * qx), -1.0, 1.0)));
  out->euler_rad[2] = f32(std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz)));
}

// PWM normalisation of actuator_outputs channel i (0-based): the vehicle's PWM_MAIN_MIN/MAX.
struct PwmRange {
  double min_us[4], max_us[4];
  bool assumed = false;
};

PwmRange pwm_range(const UlogFile& log) {
  PwmRange r{};
  auto param = [&log](const std::string& n, double* out) {
    const auto it = log.initial_params.find(n);
    if (it == log.initial_params.end()) return false;
    *out = it->second;
    return true;
  };
  for (int i = 0; i < 4; ++i) {
    const std::string ch = std::to_string(i + 1);
    const bool lo = param("PWM_MAIN_MIN" + ch, &r.min_us[i]) || param("PWM_MAIN_MIN", &r.min_us[i]);
    const bool hi = param("PWM_MAIN_MAX" + ch, &r.max_us[i]) || param("PWM_MAIN_MAX", &r.max_us[i]);
    if (!lo) r.min_us[i] = 1000.0;
    if (!hi) r.max_us[i] = 2000.0;
    if (!lo || !hi || !(r.max_us[i] > r.min_us[i])) {
      r.assumed = true;
      r.min_us[i] = 1000.0;
      r.max_us[i] = 2000.0;
    }
  }
  return r;
}

class TickBuilder {
 public:
  TickBuilder(const UlogFile& log, const Streams& s, const GeoOrigin& origin, ImportedVehicle vehicle)
      : s_(s),
        origin_(origin),
        gps_(s.gps),
        pwm_(pwm_range(log)),
        quad_(vehicle == ImportedVehicle::kQuad),
        gyro_(columns<3>(s.imu, "gyro_rad")),
        accel_(columns<3>(s.imu, "accelerometer_m_s2")),
        mag_cols_(columns<3>(s.mag, "magnetometer_ga")),
        rate_cols_(columns<3>(s.rates, "xyz")),
        lpos_cols_(lpos_columns(s.lpos)),
        q_cols_(columns<4>(s.att, "q")),
        motor_cols_(columns<4>(s.motors, "control")),
        output_cols_(columns<4>(s.outputs, "output")),
        servo_col_(s.servos.col("control[0]")),
        baro_col_(s.baro.col("baro_alt_meter")),
        range_cols_{s.range.col("orientation"), s.range.col("current_distance"), s.range.col("min_distance"),
                    s.range.col("max_distance"), s.range.col("signal_quality")} {}

  bool pwm_assumed() const { return pwm_.assumed; }

  ImportedTick build(uint64_t t_us) {
    ImportedTick t{};
    t.frame.t_us = t_us;
    imu(t_us, &t.frame);
    gps(t_us, &t.frame);
    baro(t_us, &t.frame);
    mag(t_us, &t.frame);
    range(t_us, &t.frame);
    estimate(t_us, t.frame, &t.estimate);
    command(t_us, &t.command);
    last_ = t;
    return t;
  }

 private:
  void imu(uint64_t t_us, rvp::core::SensorFrame* f) {
    imu_c_.advance(s_.imu, t_us);
    if (!imu_c_.any()) return;
    for (int k = 0; k < 3; ++k) {
      f->imu.gyro_body_radps[k] = f32(s_.imu.at(imu_c_.latest(), gyro_[static_cast<size_t>(k)]));
      f->imu.accel_body_mps2[k] = f32(s_.imu.at(imu_c_.latest(), accel_[static_cast<size_t>(k)]));
    }
  }

  void gps(uint64_t t_us, rvp::core::SensorFrame* f) {
    f->gps = last_.frame.gps;
    f->gps.fresh = gps_c_.advance(s_.gps, t_us);
    if (!f->gps.fresh) return;
    const size_t i = gps_c_.latest();
    f->gps.has_fix = s_.gps.at(i, gps_.fix) >= 3.0 && origin_.valid;
    const double sats = s_.gps.at(i, gps_.sats);
    f->gps.num_sats = static_cast<uint8_t>(std::isfinite(sats) ? std::clamp(sats, 0.0, 255.0) : 0.0);
    f->gps.hacc_m = f32(s_.gps.at(i, gps_.eph));
    if (origin_.valid) {
      double ned[3];
      origin_.ned(s_.gps.at(i, gps_.lat) * gps_.deg_scale, s_.gps.at(i, gps_.lon) * gps_.deg_scale,
                  s_.gps.at(i, gps_.alt) * gps_.alt_scale, ned);
      for (int k = 0; k < 3; ++k) f->gps.pos_ned_m[k] = f32(ned[k]);
    }
    f->gps.vel_ned_mps[0] = f32(s_.gps.at(i, gps_.vn));
    f->gps.vel_ned_mps[1] = f32(s_.gps.at(i, gps_.ve));
    f->gps.vel_ned_mps[2] = f32(s_.gps.at(i, gps_.vd));
  }

  void baro(uint64_t t_us, rvp::core::SensorFrame* f) {
    f->baro = last_.frame.baro;
    f->baro.fresh = baro_c_.advance(s_.baro, t_us);
    if (!f->baro.fresh) return;
    const double alt = s_.baro.at(baro_c_.latest(), baro_col_);
    if (!baro_zeroed_) {
      // The barometer's altitude is AMSL by the standard atmosphere, off by the day's pressure:
      // zero it where the estimate says the vehicle is (or at its first reading).
      rvp::core::VehicleState e{};
      HoldCursor c;
      c.advance(s_.lpos, t_us);
      interpolate_lpos(s_.lpos, lpos_cols_, c, t_us, &e);
      baro_zero_m_ = alt + static_cast<double>(e.pos_ned_m[2]);
      baro_zeroed_ = true;
    }
    f->baro.alt_m = f32(alt - baro_zero_m_);
  }

  void mag(uint64_t t_us, rvp::core::SensorFrame* f) {
    f->mag = last_.frame.mag;
    f->mag.fresh = mag_c_.advance(s_.mag, t_us);
    if (!f->mag.fresh) return;
    for (int k = 0; k < 3; ++k) {
      f->mag.field_body_ga[k] = f32(s_.mag.at(mag_c_.latest(), mag_cols_[static_cast<size_t>(k)]));
    }
  }

  void range(uint64_t t_us, rvp::core::SensorFrame* f) {
    f->range = last_.frame.range;
    f->range.fresh = false;
    if (!range_c_.advance(s_.range, t_us)) return;
    const size_t i = range_c_.latest();
    const int orient = range_cols_[0];
    if (orient >= 0 && std::lround(s_.range.at(i, orient)) != kDownwardFacing) return;  // not ours: along body z only
    const double d = s_.range.at(i, range_cols_[1]);
    const double lo = s_.range.at(i, range_cols_[2]), hi = s_.range.at(i, range_cols_[3]);
    const double quality = s_.range.at(i, range_cols_[4]);
    f->range.fresh = true;
    f->range.dist_m = f32(d);
    f->range.healthy =
        std::isfinite(d) && !(d < lo) && !(d > hi) && !(std::fabs(quality) < 0.5);  // 0 = invalid, -1 = unknown
  }

  void estimate(uint64_t t_us, const rvp::core::SensorFrame& f, rvp::core::VehicleState* e) {
    lpos_c_.advance(s_.lpos, t_us);
    att_c_.advance(s_.att, t_us);
    rates_c_.advance(s_.rates, t_us);
    interpolate_lpos(s_.lpos, lpos_cols_, lpos_c_, t_us, e);
    interpolate_attitude(s_.att, q_cols_, att_c_, t_us, e);
    for (int k = 0; k < 3; ++k) {
      e->rates_body_radps[k] = rates_c_.any() ? f32(s_.rates.at(rates_c_.latest(), rate_cols_[static_cast<size_t>(k)]))
                                              : f.imu.gyro_body_radps[k];
    }
    if (!quad_) {  // the rover's state vector: x, y, yaw, vx, vy, yaw rate (vehicle_state.hpp)
      e->pos_ned_m[2] = e->vel_ned_mps[2] = 0.0f;
      e->euler_rad[0] = e->euler_rad[1] = 0.0f;
      e->rates_body_radps[0] = e->rates_body_radps[1] = 0.0f;
    }
  }

  double pwm_normalised(size_t i, int ch, bool centred) const {
    const double pwm = s_.outputs.at(i, output_cols_[static_cast<size_t>(ch)]);
    const double u = (pwm - pwm_.min_us[ch]) / (pwm_.max_us[ch] - pwm_.min_us[ch]);
    return centred ? std::clamp(2.0 * u - 1.0, -1.0, 1.0) : std::clamp(u, 0.0, 1.0);
  }

  void command(uint64_t t_us, rvp::core::ActuatorCommand* c) {
    motors_c_.advance(s_.motors, t_us);
    outputs_c_.advance(s_.outputs, t_us);
    servos_c_.advance(s_.servos, t_us);
    if (quad_) {
      for (int k = 0; k < 4; ++k) {  // PX4's and ArduPilot's quad-X motor order are the same
        if (motors_c_.any()) {
          c->motor[k] =
              std::clamp(f32(s_.motors.at(motors_c_.latest(), motor_cols_[static_cast<size_t>(k)])), 0.0f, 1.0f);
        } else if (outputs_c_.any()) {
          c->motor[k] = f32(pwm_normalised(outputs_c_.latest(), k, false));
        }
      }
      return;
    }
    if (motors_c_.any()) c->motor[0] = std::clamp(f32(s_.motors.at(motors_c_.latest(), motor_cols_[0])), -1.0f, 1.0f);
    if (servos_c_.any()) c->motor[1] = std::clamp(f32(s_.servos.at(servos_c_.latest(), servo_col_)), -1.0f, 1.0f);
    if (!s_.motors.present() && outputs_c_.any()) c->motor[0] = f32(pwm_normalised(outputs_c_.latest(), 2, true));
    if (!s_.servos.present() && outputs_c_.any()) c->motor[1] = f32(pwm_normalised(outputs_c_.latest(), 0, true));
  }

  const Streams& s_;
  const GeoOrigin& origin_;
  const GpsColumns gps_;
  const PwmRange pwm_;
  const bool quad_;
  const std::array<int, 3> gyro_, accel_, mag_cols_, rate_cols_;
  const std::array<int, 6> lpos_cols_;
  const std::array<int, 4> q_cols_, motor_cols_, output_cols_;
  const int servo_col_, baro_col_;
  const std::array<int, 5> range_cols_;  // orientation, current, min, max distance, signal quality
  HoldCursor imu_c_, gps_c_, baro_c_, mag_c_, range_c_, lpos_c_, att_c_, rates_c_, motors_c_, outputs_c_, servos_c_;
  ImportedTick last_{};
  bool baro_zeroed_ = false;
  double baro_zero_m_ = 0.0;
};

// The grid over the IMU's samples (tick_grid.hpp), each gap a warning.
std::vector<uint64_t> tick_times(const TopicSeries& imu, uint64_t dt_us, ImportedFlight* f) {
  std::vector<TickGridGap> gaps;
  std::vector<uint64_t> ticks = tick_grid(imu.size(), [&](size_t i) { return imu.t_us(i); }, dt_us, kMaxImuGapUs, &gaps);
  for (const TickGridGap& g : gaps) {
    char what[96];
    std::snprintf(what, sizeof what, "sensor_combined gap of %.3f s after t = %.3f s: no ticks in it",
                  static_cast<double>(g.length_us) * 1e-6, static_cast<double>(g.after_us) * 1e-6);
    f->warnings.push_back(what);
  }
  return ticks;
}

void warn_streams(const Streams& s, bool quad, bool pwm_assumed, double rate_hz, ImportedFlight* f) {
  const double imu_hz = s.imu.median_rate_hz();
  if (std::fabs(imu_hz - rate_hz) > 0.05 * rate_hz) {
    f->warnings.push_back("sensor_combined logged at " + hz(imu_hz) + ", held (zero-order) onto the " + hz(rate_hz) +
                          " control-loop grid");
  }
  auto missing = [f](const TopicSeries& t, const std::string& name, const std::string& what) {
    if (!t.present()) f->warnings.push_back("no " + name + ": " + what);
  };
  missing(s.gps, "vehicle_gps_position / sensor_gps", "no GPS readings");
  missing(s.baro, "vehicle_air_data", "no barometer readings");
  missing(s.mag, "vehicle_magnetometer", "no compass readings");
  missing(s.lpos, "vehicle_local_position", "the estimate has no position or velocity");
  missing(s.att, "vehicle_attitude", "the estimate has no attitude");
  if (!s.motors.present() && !s.outputs.present())
    f->warnings.push_back("no actuator_motors or actuator_outputs: commands are 0");
  if (!s.motors.present() && s.outputs.present()) {
    f->warnings.push_back(
        std::string("commands from actuator_outputs PWM") +
        (quad ? " (outputs 1-4 = motors 1-4)" : " (rover: output 1 steering, output 3 throttle, about their middle)") +
        (pwm_assumed ? ", normalised with an assumed 1000..2000 us (no PWM_MAIN_MIN/MAX in the log)"
                     : ", normalised with PWM_MAIN_MIN/MAX"));
  }
  if (!quad && s.motors.present() && !s.servos.present())
    f->warnings.push_back("no actuator_servos: rover steering is 0");
}

void warn_unused_topics(const UlogFile& log, const Streams& s, ImportedFlight* f) {
  const std::set<std::string>& used = px4_imported_topics();
  const std::string gps_used = s.gps.present() ? s.gps.name() : "";
  for (const UlogTopic& t : log.topics) {
    const bool mapped =
        used.count(t.name) != 0 && t.multi_id == 0 && !(t.name == "sensor_gps" && gps_used == "vehicle_gps_position");
    if (mapped) continue;
    f->warnings.push_back("topic " + t.name + (t.multi_id != 0 ? " instance " + std::to_string(t.multi_id) : "") +
                          ": " + std::to_string(t.messages) + " messages not imported");
  }
}

void warn_reader_findings(const UlogFile& log, ImportedFlight* f) {
  const UlogStats& st = log.stats;
  if (st.truncated_at >= 0)
    f->warnings.push_back("the log ends in a torn message at byte " + std::to_string(st.truncated_at));
  for (uint64_t off : st.resync_offsets)
    f->warnings.push_back("corrupt message at byte " + std::to_string(off) +
                          ": read on at the next sync message or plausible data");
  if (st.skipped_bytes > 0)
    f->warnings.push_back(std::to_string(st.skipped_bytes) + " bytes skipped in all to resynchronise");
  if (st.unread_from >= 0)
    f->warnings.push_back("corrupt from byte " + std::to_string(st.unread_from) +
                          " with no sync message after: the rest is unread");
  for (const auto& [type, n] : st.unknown_types) {
    f->warnings.push_back(std::to_string(n) + " messages of unknown type '" + std::string(1, static_cast<char>(type)) +
                          "' skipped");
  }
  if (st.data_unknown_msg_id > 0)
    f->warnings.push_back(std::to_string(st.data_unknown_msg_id) + " data messages of a topic never added skipped");
  if (st.adds_without_format > 0)
    f->warnings.push_back(std::to_string(st.adds_without_format) +
                          " add-logged messages name a topic without a format: not decoded");
  if (st.data_truncated > 0)
    f->warnings.push_back(std::to_string(st.data_truncated) +
                          " data messages shorter than their format (damaged) skipped");
  if (st.bad_formats > 0)
    f->warnings.push_back(std::to_string(st.bad_formats) +
                          " format definitions unreadable (their topics are not decoded)");
  uint64_t lost_ms = 0;
  for (const UlogDropout& d : log.dropouts) lost_ms += d.duration_ms;
  if (!log.dropouts.empty()) {
    f->warnings.push_back(std::to_string(log.dropouts.size()) + " logging dropouts, " + std::to_string(lost_ms) +
                          " ms in all: readings held across them");
  }
}

// The value most of a column's samples hold (integers only; 0, PX4's "unknown", never), -1 if none:
// one damaged sample must not outvote a flight's worth of them.
long most_common(const TopicSeries& s, int col) {
  if (col < 0) return -1;
  std::map<long, size_t> n;
  for (size_t i = 0; i < s.size(); ++i) {
    const double v = s.at(i, col);
    if (!(std::isfinite(v) && v >= 1.0 && v < 1e6)) continue;
    const long k = std::lround(v);
    if (std::fabs(v - static_cast<double>(k)) < 1e-6) ++n[k];
  }
  long best = -1;
  size_t count = 0;
  for (const auto& [v, c] : n) {
    if (c > count) {
      best = v;
      count = c;
    }
  }
  return best;
}

// MAVLink's MAV_TYPE (PX4's MAV_TYPE parameter, vehicle_status.system_type).
LoggedVehicle from_mav_type(long t, const std::string& source) {
  const std::string src = source + " " + std::to_string(t);
  switch (t) {
    case 2: return {LoggedKind::kMulticopter, "a quadrotor", src};
    case 3: return {LoggedKind::kMulticopter, "a coaxial multicopter", src};
    case 13: return {LoggedKind::kMulticopter, "a hexarotor", src};
    case 14: return {LoggedKind::kMulticopter, "an octorotor", src};
    case 15: return {LoggedKind::kMulticopter, "a tricopter", src};
    case 29: return {LoggedKind::kMulticopter, "a dodecarotor", src};
    case 10: return {LoggedKind::kRover, "a ground rover", src};
    case 11: return {LoggedKind::kRover, "a surface boat (driven as a rover)", src};
    case 1: return {LoggedKind::kOther, "a fixed-wing", src};
    case 4: return {LoggedKind::kOther, "a helicopter", src};
    case 7: return {LoggedKind::kOther, "an airship", src};
    case 8: return {LoggedKind::kOther, "a balloon", src};
    case 12: return {LoggedKind::kOther, "a submarine", src};
    case 19: case 20: case 21: case 22: case 23: case 24: case 25: return {LoggedKind::kOther, "a VTOL", src};
    default: return {};  // not a vehicle type we can tell (generic, a component, a newer number)
  }
}

// PX4's airframe numbers are grouped by kind in its airframe reference; only the groups that are
// all multicopters or all rovers are used (other groups mix kinds, e.g. airships among the planes).
// PX4 SITL numbers its simulated airframes on its own (its 4xxx include rovers and planes), so a
// simulator log is not judged by them.
LoggedVehicle from_autostart(long id) {
  const std::string src = "SYS_AUTOSTART " + std::to_string(id);
  if ((id >= 4000 && id <= 12999) || (id >= 14000 && id <= 14999) || (id >= 24000 && id <= 24999)) {
    return {LoggedKind::kMulticopter, "a multicopter", src + ", a multicopter airframe"};
  }
  if (id >= 50000 && id <= 59999) return {LoggedKind::kRover, "a rover", src + ", a rover airframe"};
  return {};
}

}  // namespace

const std::set<std::string>& px4_imported_topics() {
  static const std::set<std::string> topics = {
      "sensor_combined",        "vehicle_gps_position",   "sensor_gps",
      "vehicle_air_data",       "vehicle_magnetometer",   "distance_sensor",
      "vehicle_local_position", "vehicle_attitude",       "vehicle_angular_velocity",
      "actuator_motors",        "actuator_outputs",       "actuator_servos",
      "vehicle_status",         "navigator_mission_item", "mission_result",
      "home_position"};
  return topics;
}

// What the vehicle ran as (vehicle_status, written by PX4's commander), then what it was set up as
// (MAV_TYPE, then the airframe number).
LoggedVehicle px4_logged_vehicle(const UlogFile& log) {
  const TopicSeries st(log.topic("vehicle_status"));
  const int vtol = st.col("is_vtol");
  if (vtol >= 0 && st.size() > 0) {
    size_t n = 0;
    for (size_t i = 0; i < st.size(); ++i) n += st.at(i, vtol) > 0.5 ? 1u : 0u;
    if (2 * n > st.size()) return {LoggedKind::kOther, "a VTOL", "vehicle_status.is_vtol"};
  }
  switch (most_common(st, st.col("vehicle_type"))) {
    case -1: break;
    case 1: return {LoggedKind::kMulticopter, "a rotary-wing vehicle", "vehicle_status.vehicle_type 1"};
    case 2: return {LoggedKind::kOther, "a fixed-wing", "vehicle_status.vehicle_type 2"};
    case 3: return {LoggedKind::kRover, "a rover", "vehicle_status.vehicle_type 3"};
    default: break;  // airship, spacecraft, ...: the numbers above 3 differ between PX4 versions
  }
  const long system_type = most_common(st, st.col("system_type"));
  if (system_type > 0) {
    const LoggedVehicle v = from_mav_type(system_type, "vehicle_status.system_type (MAV_TYPE)");
    if (v.kind != LoggedKind::kUnknown) return v;
  }
  const auto param = [&log](const char* name) {
    const auto it = log.initial_params.find(name);
    const double v = it == log.initial_params.end() ? -1.0 : it->second;
    return std::isfinite(v) && v >= 0.0 && v < 1e9 ? static_cast<long>(v) : -1L;
  };
  if (const long mav_type = param("MAV_TYPE"); mav_type > 0) {
    const LoggedVehicle v = from_mav_type(mav_type, "parameter MAV_TYPE");
    if (v.kind != LoggedKind::kUnknown) return v;
  }
  const auto hw = log.info.find("ver_hw");
  const bool sitl = hw != log.info.end() && hw->second.find("SITL") != std::string::npos;
  if (const long id = param("SYS_AUTOSTART"); id > 0 && !sitl) return from_autostart(id);
  return {};
}

ImportedFlight import_px4(const UlogFile& log, const Px4ImportOptions& opt) {
  ImportedFlight f;
  f.source = log.path;
  f.vehicle = opt.vehicle;
  f.loop_rate_hz = opt.vehicle == ImportedVehicle::kQuad ? 400.0 : 50.0;
  const Streams s = find_streams(log);
  if (!s.imu.present()) {
    throw UlogError(log.path + ": no sensor_combined samples (expected the IMU topic every PX4 flight log has)");
  }
  // Covered time (what the ticks cost), then the whole span (what a replay covers), both after the
  // damaged timestamps are left out.
  std::string too_long =
      span_too_long(s.imu.size(), [&](size_t i) { return s.imu.t_us(i); }, opt.max_duration_s, "sensor_combined",
                    "timestamp");
  if (too_long.empty()) {
    too_long = timeline_span_too_long(s.imu.t_us(0), s.imu.t_us(s.imu.size() - 1), opt.max_span_s,
                                      "sensor_combined samples", "timestamp");
  }
  if (!too_long.empty()) throw UlogError(log.path + ": " + too_long);
  const GeoOrigin origin = find_origin(s);
  const uint64_t dt_us = static_cast<uint64_t>(1e6 / f.loop_rate_hz + 0.5);
  TickBuilder builder(log, s, origin, opt.vehicle);
  for (uint64_t t : tick_times(s.imu, dt_us, &f)) f.ticks.push_back(builder.build(t));
  f.warnings.push_back(std::string("local NED origin: ") + origin.source);
  warn_streams(s, opt.vehicle == ImportedVehicle::kQuad, builder.pwm_assumed(), f.loop_rate_hz, &f);
  warn_reader_findings(log, &f);
  warn_off_timeline(s, &f);
  const Px4EventContext ctx{f.ticks.front().frame.t_us, origin};
  import_px4_params(log, ctx, &f);
  import_px4_status(log, &f);
  import_px4_mission(log, ctx, &f);
  std::stable_sort(f.events.begin(), f.events.end(),
                   [](const rvp::core::Event& a, const rvp::core::Event& b) { return a.t_us < b.t_us; });
  std::string off_event;
  if (const size_t n =
          keep_events_near_ticks(&f.events, f.ticks.front().frame.t_us, f.ticks.back().frame.t_us, &off_event)) {
    f.warnings.push_back(std::to_string(n) + " events timed more than " + std::to_string(kEventMarginUs / 1000000) +
                         " s outside the sensor_combined samples (the first: " + off_event + ") were dropped as damaged");
  }
  warn_unused_topics(log, s, &f);
  return f;
}

}  // namespace rvp::importers
