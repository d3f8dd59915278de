// state_replay: the filter of the spoofing analysis treats the recorded readings as the
// vehicle's did - its GPS latency compensation is the logged GPS_DELAY_MS, not the default.
#include <gtest/gtest.h>

#include <cmath>

#include "host_tools/forensics/state_replay.hpp"

namespace rvp::forensics {
namespace {

using rvp::replay::ReplayEvent;

replay::ReplayInput rover_log(std::vector<ReplayEvent> events) {
  replay::ReplayInput in;
  in.boot.vehicle = rvp::proto::VEHICLE_ROVER;
  in.events = std::move(events);
  return in;
}

TEST(CalibratedConfig, GpsDelayIsTheLoggedParameterBeforeArming) {
  const replay::ReplayInput in = rover_log({ReplayEvent::param_set(100000, "GPS_DELAY_MS", 60.0f),
                                            ReplayEvent::arm(2000000, true),
                                            ReplayEvent::param_set(5000000, "GPS_DELAY_MS", 220.0f)});
  // The vehicle's filter loaded 60 ms at the arming; the in-flight update is a what-if event.
  EXPECT_NEAR(calibrated_config(in).gps_delay_s, 0.060f, 1e-6f);
}

TEST(CalibratedConfig, GpsDelayDefaultsToTheParameterTables) {
  EXPECT_NEAR(calibrated_config(rover_log({ReplayEvent::arm(2000000, true)})).gps_delay_s, 0.150f, 1e-6f);
}

// A sample without a compass reading says so (NaN), as the consumers test: 0 is a heading.
TEST(StateReplaySample, NoCompassReadingByDefault) {
  const StateReplaySample s;
  EXPECT_TRUE(std::isnan(s.mag_heading_rad));
  for (double m : s.mag_ned_ga) EXPECT_TRUE(std::isnan(m));
}

}  // namespace
}  // namespace rvp::forensics
