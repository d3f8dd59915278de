// Side-slip spans of a rover drive. A rover moves along its heading only while its tyres grip;
// a push (a blow, a contact) side-slips it or rolls it backwards, and its GPS course over ground
// is then not its heading, so the spoofing analysis does not compare yaw sources with the course
// there (diagnosis.cpp, course_curve). Without this a pushed rover was diagnosed as IMU + compass
// spoofing (scenarios/attacks/d05_rover_zigzag_sideslip.txtpb).
//
// The slip is measured, not assumed: at each GPS interval the IMU track's earth-frame
// acceleration (its accelerometer rotated by its own gyro yaw, state_replay.hpp imu_track) is
// compared in direction with the GPS velocity difference. The angle between them is the track's
// yaw error eps, whether or not the velocity lies along the body; the track's yaw minus the
// course is eps minus the slip angle beta. So beta = eps - (yaw - course) needs no assumption
// about the heading source under test: a spoofed gyro or compass moves the yaw and leaves beta
// alone (the rover, steering on a wrong yaw, still rolls along its body), a push moves the
// course and not the acceleration's alignment.
//
// A slip is a fix with |beta| > yaw_tol / 2: the course comparison's tolerance is the sensors'
// own error budget (compass offset, gyro drift), so a slip may take at most half of it. The
// direction of an acceleration is known only when it stands out of the noise: beta is measured
// where both accelerations reach min_accel_mps2 = kSlipNoiseSigmas x noise / sin(yaw_tol / 2)
// (noise = the median difference of the two magnitudes, which no yaw error changes; a noise of
// kSlipNoiseSigmas sigmas then turns the angle by at most the slip threshold). Between
// measurements a slip goes on while the course stays off the heading by more than the slip
// threshold, judged with the last measured eps.
// Host only; allocates.
#pragma once
#include <vector>

#include "host_tools/forensics/state_replay.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::forensics {

inline constexpr double kSlipNoiseSigmas = 3.0;

struct SideSlipOptions {
  double gps_delay_s = 0.0;    // a fix is this old (GPS_DELAY_MS)
  double t_from_s = 0.0;       // intervals within [t_from_s, t_to_s] (fix times less the delay)
  double t_to_s = 0.0;
  double min_speed_mps = 1.5;  // slower, velocity noise turns the course: none is compared
  double yaw_tol_rad = 0.35;   // the course comparison's tolerance
};

struct TimeSpan {
  double from_s = 0.0;
  double to_s = 0.0;
};

struct SideSlipSpans {
  std::vector<TimeSpan> spans;  // sorted, disjoint, (from_s, to_s]; fix times less the delay
  size_t slipping_fixes = 0;
  size_t measured_fixes = 0;    // fixes accelerating enough for beta to be measured
  double noise_mps2 = 0.0;      // acceleration noise (median magnitude difference)
  double min_accel_mps2 = 0.0;  // where an acceleration's direction is measured
  double max_slip_rad = 0.0;    // largest measured |beta|
  bool contains(double t_s) const;
};

SideSlipSpans rover_side_slip(const replay::ReplayInput& in, const std::vector<StateReplaySample>& track,
                              const SideSlipOptions& o);

}  // namespace rvp::forensics
