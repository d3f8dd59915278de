// side_slip: a rover's side slip is told from a wrong yaw source by the direction of its
// acceleration (the IMU track's vs the GPS's). Synthetic planar drives at 50 Hz, GPS at 5 Hz:
// a wrong yaw (a spoofed gyro's) must never be excused as a slip, a push that turns the course
// away from the heading must be, and the slip must end when the rover straightens out.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "host_tools/forensics/side_slip.hpp"

namespace rvp::forensics {
namespace {

// The truth at t: heading, NED velocity and acceleration; err: the track's yaw error at t.
struct Truth {
  double yaw = 0.0;
  double v[2] = {0.0, 0.0};
  double a[2] = {0.0, 0.0};
};
using Drive = std::function<Truth(double t)>;

// The GPS fixes (velocity with a +-1 cm/s alternating error: a noise floor) and the IMU track
// (yaw = truth + err, its acceleration rotated by the same error, as a wrong gyro yaw rotates
// the accelerometer into the earth frame).
void synthesise(const Drive& drive, const std::function<double(double)>& err, double t_end,
                replay::ReplayInput* in, std::vector<StateReplaySample>* track) {
  in->boot.vehicle = rvp::proto::VEHICLE_ROVER;
  for (int k = 0; k * 0.02 <= t_end + 1e-9; ++k) {
    const double t = k * 0.02;
    const Truth x = drive(t);
    StateReplaySample s;
    s.t_s = t;
    const double e = err(t);
    s.euler_rad[2] = x.yaw + e;
    s.accel_ned_mps2[0] = std::cos(e) * x.a[0] - std::sin(e) * x.a[1];
    s.accel_ned_mps2[1] = std::sin(e) * x.a[0] + std::cos(e) * x.a[1];
    track->push_back(s);
    if (k % 10 != 0) continue;
    replay::RawSensorSample r;
    r.t_us = static_cast<uint64_t>(std::llround(t * 1e6));
    r.has_gps = true;
    r.frame.gps.fresh = true;
    r.frame.gps.has_fix = true;
    const double noise = (k / 10) % 2 == 0 ? 0.01 : -0.01;
    r.frame.gps.vel_ned_mps[0] = static_cast<float>(x.v[0] + noise);
    r.frame.gps.vel_ned_mps[1] = static_cast<float>(x.v[1] - noise);
    in->raw_sensors.push_back(r);
  }
}

SideSlipSpans slip_of(const Drive& drive, const std::function<double(double)>& err, double t_end) {
  replay::ReplayInput in;
  std::vector<StateReplaySample> track;
  synthesise(drive, err, t_end, &in, &track);
  SideSlipOptions o;
  o.t_to_s = t_end;
  o.yaw_tol_rad = 20.0 * 3.14159265358979323846 / 180.0;
  return rover_side_slip(in, track, o);
}

// Circling at 4 m/s, 1 rad/s (4 m/s/s centripetal, enough to measure the direction), no slip.
Truth circling(double t) {
  Truth x;
  x.yaw = t;
  x.v[0] = 4.0 * std::cos(t);
  x.v[1] = 4.0 * std::sin(t);
  x.a[0] = -4.0 * std::sin(t);
  x.a[1] = 4.0 * std::cos(t);
  return x;
}

TEST(SideSlip, AWrongYawIsNotASlip) {
  // A gyro bias of 0.1 rad/s: the yaw is 1 rad off after 10 s, far beyond the tolerance; the
  // rover still rolls along its body.
  const SideSlipSpans s = slip_of(circling, [](double t) { return 0.1 * t; }, 10.0);
  EXPECT_GT(s.measured_fixes, 40u) << "the turn's acceleration must be measurable";
  EXPECT_LT(s.max_slip_rad, 0.05);
  EXPECT_TRUE(s.spans.empty());
  EXPECT_EQ(s.slipping_fixes, 0u);
}

// Driving north at 2.5 m/s, heading north; from t = 5 s to 6 s a push accelerates it east at
// 8 m/s/s; it slides on at (2.5, 8) m/s with its nose north until t = 8 s, then turns into the
// slide at 1 rad/s (no force: the velocity stays) until its heading is the course again.
Truth pushed(double t) {
  Truth x;
  x.v[0] = 2.5;
  x.v[1] = t < 5.0 ? 0.0 : 8.0 * (std::fmin(t, 6.0) - 5.0);
  x.a[1] = t >= 5.0 && t < 6.0 ? 8.0 : 0.0;
  const double course_after = std::atan2(8.0, 2.5);
  x.yaw = t < 8.0 ? 0.0 : std::fmin(t - 8.0, course_after);
  return x;
}

TEST(SideSlip, APushThatTurnsTheCourseAwayFromTheHeadingIsASlipUntilTheRoverStraightens) {
  const SideSlipSpans s = slip_of(pushed, [](double) { return 0.0; }, 12.0);
  ASSERT_EQ(s.spans.size(), 1u);
  EXPECT_GT(s.max_slip_rad, 1.0);
  EXPECT_LE(s.spans.front().from_s, 5.0 + 1e-6) << "from the push's first interval";
  const double aligned = 8.0 + std::atan2(8.0, 2.5);  // 9.27 s
  EXPECT_GT(s.spans.front().to_s, 8.5) << "the slide goes on without a force to show";
  EXPECT_LT(s.spans.front().to_s, aligned + 0.2) << "and ends when the heading is the course again";
  EXPECT_FALSE(s.contains(4.8));
  EXPECT_TRUE(s.contains(7.0));
  EXPECT_FALSE(s.contains(11.0));
}

TEST(SideSlip, APushWithAWrongYawIsStillMeasuredFromTheAcceleration) {
  // The same push while the track's yaw is 0.6 rad off (a spoofed gyro): the slip is the
  // velocity's angle to the body, whatever the yaw source says.
  const SideSlipSpans s = slip_of(pushed, [](double) { return 0.6; }, 7.0);
  ASSERT_FALSE(s.spans.empty());
  EXPECT_TRUE(s.contains(5.8));
  EXPECT_FALSE(s.contains(4.8)) << "before the push the wrong yaw must stay visible to the course check";
}

}  // namespace
}  // namespace rvp::forensics
