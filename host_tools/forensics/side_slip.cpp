#include "host_tools/forensics/side_slip.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "host_tools/forensics/percentile.hpp"

namespace rvp::forensics {

bool SideSlipSpans::contains(double t_s) const {
  for (const TimeSpan& s : spans) {
    if (t_s > s.from_s && t_s <= s.to_s) return true;
  }
  return false;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
double wrap(double a) { return std::remainder(a, 2.0 * kPi); }  // into [-pi, pi]

// One GPS interval: the fixes' velocity difference and the track's mean earth-frame acceleration
// over the same (delayed) span, and the track's yaw at its end against the course there.
struct Interval {
  double t0 = 0.0, t1 = 0.0;
  double ag[2] = {0.0, 0.0};  // GPS
  double at[2] = {0.0, 0.0};  // IMU track
  double e_course = 0.0;      // track yaw - course at t1
  bool moving = false;        // the course is defined (speed >= min_speed_mps)
};

std::vector<Interval> intervals(const replay::ReplayInput& in, const std::vector<StateReplaySample>& track,
                                double gps_delay_s, double t_from_s, double t_to_s, double min_speed_mps) {
  std::vector<Interval> out;
  double t_prev = -1.0, v_prev[2] = {0.0, 0.0};
  size_t j = 0;
  for (const replay::RawSensorSample& r : in.raw_sensors) {
    if (!r.has_gps || !r.frame.gps.fresh || !r.frame.gps.has_fix) continue;
    Interval x;
    x.t0 = t_prev;
    x.t1 = static_cast<double>(r.t_us) * 1e-6 - gps_delay_s;
    const double v[2] = {r.frame.gps.vel_ned_mps[0], r.frame.gps.vel_ned_mps[1]};
    const double dt = x.t1 - x.t0;
    for (int i = 0; i < 2; ++i) x.ag[i] = (v[i] - v_prev[i]) / dt;
    t_prev = x.t1;
    v_prev[0] = v[0];
    v_prev[1] = v[1];
    if (x.t0 < t_from_s || dt <= 0.0 || x.t1 > t_to_s) continue;
    while (j < track.size() && track[j].t_s < x.t0) ++j;
    size_t k = j, n = 0;
    for (; k < track.size() && track[k].t_s < x.t1; ++k, ++n) {
      for (int i = 0; i < 2; ++i) x.at[i] += track[k].accel_ned_mps2[i];
    }
    if (n == 0) continue;
    for (int i = 0; i < 2; ++i) x.at[i] /= static_cast<double>(n);
    x.e_course = wrap(track[k - 1].euler_rad[2] - std::atan2(v[1], v[0]));  // as course_curve: the last sample
    x.moving = std::hypot(v[0], v[1]) >= min_speed_mps;
    out.push_back(x);
  }
  return out;
}

// The acceleration noise: the median difference of the two accelerations' magnitudes (a
// rotation does not change a magnitude, so a wrong track yaw leaves this alone).
double noise_mps2(const std::vector<Interval>& xs) {
  std::vector<double> d;
  d.reserve(xs.size());
  for (const Interval& x : xs) d.push_back(std::fabs(std::hypot(x.ag[0], x.ag[1]) - std::hypot(x.at[0], x.at[1])));
  return upper_median(std::move(d));
}

}  // namespace

SideSlipSpans rover_side_slip(const replay::ReplayInput& in, const std::vector<StateReplaySample>& track,
                              const SideSlipOptions& o) {
  const std::vector<Interval> xs = intervals(in, track, o.gps_delay_s, o.t_from_s, o.t_to_s, o.min_speed_mps);
  SideSlipSpans out;
  out.noise_mps2 = noise_mps2(xs);
  const double slip_tol = 0.5 * o.yaw_tol_rad;
  out.min_accel_mps2 = kSlipNoiseSigmas * out.noise_mps2 / std::sin(slip_tol);
  bool slipping = false;
  double eps_ref = 0.0;  // the track's yaw error at the last fix that measured it
  for (const Interval& x : xs) {
    if (!x.moving) {
      slipping = false;  // stopped or crawling: no course is compared, the tyres hold again
      continue;
    }
    const double a = std::min(std::hypot(x.ag[0], x.ag[1]), std::hypot(x.at[0], x.at[1]));
    if (a >= out.min_accel_mps2) {
      // The track's yaw error as the direction of its acceleration shows it (the IMU's specific
      // force vs the GPS's, whatever the velocity does), less its error against the course:
      // what is left is the velocity's angle to the body axis.
      eps_ref = wrap(std::atan2(x.at[1], x.at[0]) - std::atan2(x.ag[1], x.ag[0]));
      const double beta = wrap(eps_ref - x.e_course);
      slipping = std::fabs(beta) > slip_tol;
      out.max_slip_rad = std::max(out.max_slip_rad, std::fabs(beta));
      ++out.measured_fixes;
    } else if (slipping) {
      // Too little acceleration to measure: the slip goes on until the course comes back to the
      // heading, judged with the track's yaw error as last measured (a rover straightens out of
      // a slide by turning into it, with no force to show).
      slipping = std::fabs(wrap(eps_ref - x.e_course)) > slip_tol;
    }
    if (!slipping) continue;
    ++out.slipping_fixes;
    if (!out.spans.empty() && out.spans.back().to_s >= x.t0) {
      out.spans.back().to_s = x.t1;
    } else {
      out.spans.push_back({x.t0, x.t1});
    }
  }
  return out;
}

}  // namespace rvp::forensics
