// Resampling the ArduPilot streams onto ticks (see ardupilot_ticks.hpp).
#include "host_tools/importers/ardupilot_ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "host_tools/importers/tick_grid.hpp"

namespace rvp::importers {

namespace core = rvp::core;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

float clamp(float v, float lo, float hi) { return std::min(std::max(v, lo), hi); }

// Angle in (-pi, pi], as VehicleState's yaw.
float wrap_pi(double a) {
  double w = std::fmod(a + kPi, 2.0 * kPi);
  if (w < 0.0) w += 2.0 * kPi;
  w -= kPi;
  return static_cast<float>(w <= -kPi ? w + 2.0 * kPi : w);
}

// Walks a time-ordered sample vector along increasing tick times.
template <typename T>
class Cursor {
 public:
  explicit Cursor(const std::vector<T>& v) : v_(v) {}

  // The latest sample at or before t that was not returned before (nullptr if none); `coalesced`
  // counts the newer-than-last samples it skipped over.
  const T* take_new(uint64_t t, uint64_t* coalesced) {
    const T* got = nullptr;
    while (next_ < v_.size() && v_[next_].t_us <= t) {
      if (got != nullptr) ++*coalesced;
      got = &v_[next_++];
    }
    return got;
  }

  // The latest sample at or before t; nullptr before the first.
  const T* hold(uint64_t t) {
    while (next_ < v_.size() && v_[next_].t_us <= t) ++next_;
    return next_ == 0 ? nullptr : &v_[next_ - 1];
  }

  // Brackets t: *a at or before, *b after (the first / last sample alone before / after them,
  // nullptr if there is none); returns the weight of b.
  double bracket(uint64_t t, const T** a, const T** b) {
    const T* h = hold(t);
    *a = *b = h != nullptr ? h : v_.empty() ? nullptr : &v_[0];
    if (h == nullptr || next_ >= v_.size()) return 0.0;
    *b = &v_[next_];
    const double span = static_cast<double>((*b)->t_us - (*a)->t_us);
    return span > 0.0 ? static_cast<double>(t - (*a)->t_us) / span : 0.0;
  }

 private:
  const std::vector<T>& v_;
  size_t next_ = 0;
};

float lerp(float a, float b, double w) {
  return static_cast<float>(static_cast<double>(a) + (static_cast<double>(b) - static_cast<double>(a)) * w);
}

float lerp_angle_rad(float a_deg, float b_deg, double w) {
  const double a = a_deg;
  double d = std::fmod(static_cast<double>(b_deg) - a, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return wrap_pi((a + d * w) * kRadPerDeg);
}

// GPS ground speed + course over ground + vertical speed (down) -> NED velocity.
void gps_velocity(const ApGps& g, float out_ned_mps[3]) {
  const double crs = static_cast<double>(g.course_deg) * kRadPerDeg;
  const double speed = g.speed_mps;
  out_ned_mps[0] = static_cast<float>(speed * std::cos(crs));
  out_ned_mps[1] = static_cast<float>(speed * std::sin(crs));
  out_ned_mps[2] = g.vz_down_mps;
}

uint64_t median_interval_us(const std::vector<ApImu>& imu) {
  std::vector<uint64_t> d;
  for (size_t i = 1; i < imu.size(); ++i) d.push_back(imu[i].t_us - imu[i - 1].t_us);
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

class TickBuilder {
 public:
  TickBuilder(const ArdupilotStreams& s, ImportedVehicle v, const LocalFrame& o, const PwmScaling& pwm,
              TickBuildStats* st)
      : s_(s), rover_(v == ImportedVehicle::kRover), origin_(o), pwm_(pwm), st_(st), imu_(s.imu), gps_(s.gps),
        gpa_(s.gpa_hacc), baro_(s.baro_alt_m), mag_(s.mag_ga), range_(s.range_m), kf_(s.kf), att_(s.att_deg),
        pos_(s.pos), vel_src_(s.gps), rcou_(s.rcou) {}

  void tick(uint64_t t, ImportedTick& out) {
    out.frame = last_;
    out.frame.t_us = t;
    const ApImu* imu = imu_.hold(t);  // never null: the ticks begin at the first IMU sample
    for (int k = 0; k < 3; ++k) {
      out.frame.imu.gyro_body_radps[k] = imu->gyro_radps[k];
      out.frame.imu.accel_body_mps2[k] = imu->accel_mps2[k];
    }
    slow_sensors(t, out.frame);
    last_ = out.frame;
    out.estimate = estimate(t, out.frame.imu);
    out.command = command(t);
  }

 private:
  void slow_sensors(uint64_t t, core::SensorFrame& f) {
    f.gps.fresh = f.baro.fresh = f.mag.fresh = f.range.fresh = false;
    if (const ApGps* g = gps_.take_new(t, &st_->coalesced_samples)) fill_gps(*g, f.gps);
    if (const ApScalar* b = baro_.take_new(t, &st_->coalesced_samples)) f.baro = {true, b->value};
    if (const ApVec3* m = mag_.take_new(t, &st_->coalesced_samples)) f.mag = {true, {m->v[0], m->v[1], m->v[2]}};
    if (const ApScalar* r = range_.take_new(t, &st_->coalesced_samples)) f.range = {true, r->healthy, r->value};
  }

  void fill_gps(const ApGps& g, core::GpsSample& out) {
    out.fresh = true;
    out.has_fix = g.status >= 3;
    out.num_sats = static_cast<uint8_t>(clamp(static_cast<float>(g.num_sats), 0.0f, 255.0f));
    origin_.to_ned(g.lat_deg, g.lng_deg, g.alt_m, out.pos_ned_m);
    gps_velocity(g, out.vel_ned_mps);
    const ApVec3* hacc = gpa_.hold(g.t_us);
    out.hacc_m = hacc != nullptr ? hacc->v[0] : std::max(g.hdop, 0.0f);
  }

  core::VehicleState estimate(uint64_t t, const core::ImuSample& imu) {
    core::VehicleState e{};
    position_velocity(t, e);
    const ApVec3 *a = nullptr, *b = nullptr;
    const double w = att_.bracket(t, &a, &b);
    if (a != nullptr) {
      for (int k = 0; k < 2; ++k) e.euler_rad[k] = static_cast<float>(static_cast<double>(lerp(a->v[k], b->v[k], w)) * kRadPerDeg);
      e.euler_rad[2] = lerp_angle_rad(a->v[2], b->v[2], w);
    }
    for (int k = 0; k < 3; ++k) e.rates_body_radps[k] = imu.gyro_body_radps[k];
    if (rover_) {  // the rover's state is planar (vehicle_state.hpp)
      e.pos_ned_m[2] = e.vel_ned_mps[2] = e.euler_rad[0] = e.euler_rad[1] = 0.0f;
      e.rates_body_radps[0] = e.rates_body_radps[1] = 0.0f;
    }
    return e;
  }

  void position_velocity(uint64_t t, core::VehicleState& e) {
    if (!s_.kf.empty()) {
      const ApKf *a = nullptr, *b = nullptr;
      const double w = kf_.bracket(t, &a, &b);
      for (int k = 0; k < 3; ++k) {
        e.pos_ned_m[k] = lerp(a->pos_ned_m[k], b->pos_ned_m[k], w);
        e.vel_ned_mps[k] = lerp(a->vel_ned_mps[k], b->vel_ned_mps[k], w);
      }
      return;
    }
    if (const ApPos* p = pos_.hold(t)) origin_.to_ned(p->lat_deg, p->lng_deg, p->alt_m, e.pos_ned_m);
    if (const ApGps* g = vel_src_.hold(t)) gps_velocity(*g, e.vel_ned_mps);
  }

  core::ActuatorCommand command(uint64_t t) {
    core::ActuatorCommand c{};
    const ApPwm* p = rcou_.hold(t);
    if (p == nullptr) return c;
    if (rover_) {
      c.motor[0] = pwm_.throttle.bidirectional(p->pwm[2]);
      c.motor[1] = pwm_.steering.bidirectional(p->pwm[0]);
    } else {
      for (int k = 0; k < 4; ++k) c.motor[k] = pwm_.motor(p->pwm[k]);
    }
    return c;
  }

  const ArdupilotStreams& s_;
  bool rover_;
  LocalFrame origin_;
  PwmScaling pwm_;
  TickBuildStats* st_;
  Cursor<ApImu> imu_;
  Cursor<ApGps> gps_;
  Cursor<ApVec3> gpa_;
  Cursor<ApScalar> baro_;
  Cursor<ApVec3> mag_;
  Cursor<ApScalar> range_;
  Cursor<ApKf> kf_;
  Cursor<ApVec3> att_;
  Cursor<ApPos> pos_;
  Cursor<ApGps> vel_src_;
  Cursor<ApPwm> rcou_;
  core::SensorFrame last_{};
};

}  // namespace

float PwmChannel::bidirectional(float pwm_us) const {
  if (pwm_us <= 0.0f) return 0.0f;  // output not driven (disarmed, channel unused)
  const float span = pwm_us >= trim_us ? max_us - trim_us : trim_us - min_us;
  const float v = span > 0.0f ? clamp((pwm_us - trim_us) / span, -1.0f, 1.0f) : 0.0f;
  return reversed ? -v : v;
}

float PwmScaling::motor(float pwm_us) const {
  const float span = mot_max_us - mot_min_us;
  return span > 0.0f ? clamp((pwm_us - mot_min_us) / span, 0.0f, 1.0f) : 0.0f;
}

std::vector<ImportedTick> build_ardupilot_ticks(const ArdupilotStreams& s, ImportedVehicle vehicle,
                                                const LocalFrame& origin, const PwmScaling& pwm,
                                                TickBuildStats* stats, std::vector<std::string>* warnings) {
  std::vector<ImportedTick> ticks;
  if (s.imu.empty()) return ticks;
  TickBuildStats local;
  TickBuildStats* st = stats != nullptr ? stats : &local;
  const uint64_t period_us = vehicle == ImportedVehicle::kRover ? 20000 : 2500;
  st->imu_interval_median_us = median_interval_us(s.imu);
  const uint64_t imu_us = st->imu_interval_median_us;
  if (imu_us > 0 && (imu_us * 20 < period_us * 19 || imu_us * 20 > period_us * 21)) {
    warnings->push_back("IMU logged every " + std::to_string(imu_us) + " us (" +
                        std::to_string(static_cast<int>(1e6 / static_cast<double>(imu_us) + 0.5)) +
                        " Hz), ticks every " + std::to_string(period_us) +
                        " us: each tick holds the latest IMU sample at or before it");
  }
  TickBuilder b(s, vehicle, origin, pwm, st);
  std::vector<TickGridGap> gaps;
  const std::vector<uint64_t> times =
      tick_grid(s.imu.size(), [&](size_t i) { return s.imu[i].t_us; }, period_us, kMaxImuGapUs, &gaps);
  for (const TickGridGap& g : gaps) {
    char what[96];
    std::snprintf(what, sizeof what, "IMU gap of %.3f s after TimeUS %.3f s: no ticks in it",
                  static_cast<double>(g.length_us) * 1e-6, static_cast<double>(g.after_us) * 1e-6);
    warnings->push_back(what);
  }
  ticks.resize(times.size());
  for (size_t k = 0; k < ticks.size(); ++k) b.tick(times[k], ticks[k]);
  return ticks;
}

}  // namespace rvp::importers
