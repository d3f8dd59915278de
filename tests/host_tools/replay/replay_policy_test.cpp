#include "host_tools/replay/replay_policy.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <unordered_set>

namespace rvp::replay {
namespace {

TEST(ReplayPolicy, VanillaPrintsVanilla) {
  EXPECT_EQ(to_string(ReplayPolicy{}), "vanilla");
}

TEST(ReplayPolicy, PrintsEveryChangedField) {
  ReplayPolicy p;
  p.disabled_events = {3, 1};
  p.disturbances = false;
  p.thresholds["FS_CRASH_ANGLE"] = 45.0f;
  p.sensors.gps = SensorSource::kRecorded;
  p.sensors.imu = SensorSource::kOff;
  p.sync_every = 4;
  p.controller_variant = "no_crash_check";
  p.injected_events.push_back(ReplayEvent::param_set(2500000, "PSC_VELXY_P", 5.0f));
  EXPECT_EQ(to_string(p),
            "disable=[1,3] inject{t=2.500000s param_set PSC_VELXY_P=5} no-disturbance "
            "threshold{FS_CRASH_ANGLE=45} sensors{imu=off,gps=recorded} sync-every=4 "
            "variant=no_crash_check");
  p.state_sync = false;
  EXPECT_NE(to_string(p).find("sync=off"), std::string::npos);
}

TEST(ReplayPolicy, EqualPoliciesHashEqualDifferentOnesDiffer) {
  ReplayPolicy a;
  a.disabled_events = {1};
  ReplayPolicy b;
  b.disabled_events.insert(1);
  EXPECT_EQ(a, b);
  EXPECT_EQ(hash(a), hash(b));
  EXPECT_EQ(std::hash<ReplayPolicy>{}(a), std::hash<ReplayPolicy>{}(b));

  std::vector<ReplayPolicy> all;
  for (int mask = 0; mask < 8; ++mask) {
    ReplayPolicy p;
    for (int i = 0; i < 3; ++i) {
      if ((mask >> i) & 1) p.disabled_events.insert(i);
    }
    all.push_back(p);
    p.disturbances = false;
    all.push_back(p);
  }
  std::unordered_set<ReplayPolicy> set(all.begin(), all.end());
  EXPECT_EQ(set.size(), all.size());
  std::set<uint64_t> hashes;
  for (const ReplayPolicy& p : all) hashes.insert(hash(p));
  EXPECT_EQ(hashes.size(), all.size());
  EXPECT_NE(all[0], all[1]);
}

TEST(ReplayPolicy, ParsesSensorSpecs) {
  SensorSources s;
  parse_sensor_sources("gps=recorded,imu=off,mag=synthesised", &s);
  EXPECT_EQ(s.gps, SensorSource::kRecorded);
  EXPECT_EQ(s.imu, SensorSource::kOff);
  EXPECT_EQ(s.mag, SensorSource::kSynthesised);
  EXPECT_EQ(s.baro, SensorSource::kSynthesised);
  EXPECT_THROW(parse_sensor_sources("lidar=off", &s), std::invalid_argument);
  EXPECT_THROW(parse_sensor_sources("gps=maybe", &s), std::invalid_argument);
  EXPECT_THROW(parse_sensor_sources("gps", &s), std::invalid_argument);
}

TEST(ReplayPolicy, ThresholdsTheAutopilotWouldRefuseAreNamed) {
  ReplayPolicy p;
  p.thresholds["CRASH_ANGLE"] = 40.0f;
  EXPECT_EQ(refused_threshold(p, /*quad=*/false), "");
  p.thresholds["CRASH_ANGLE"] = 400.0f;
  const std::string range = refused_threshold(p, false);
  EXPECT_NE(range.find("CRASH_ANGLE=400"), std::string::npos) << range;
  EXPECT_NE(range.find("[0, 180] deg"), std::string::npos) << range;
  p.thresholds.clear();
  p.thresholds["FS_CRASH_ANGLE"] = 45.0f;  // the copter's crash check: not on the rover
  EXPECT_EQ(refused_threshold(p, /*quad=*/true), "");
  EXPECT_NE(refused_threshold(p, false).find("not a parameter of the rover"), std::string::npos);
  p.thresholds["NOPE"] = 1.0f;
  EXPECT_NE(refused_threshold(p, true).find("NOPE: not a parameter of the quad"), std::string::npos);
}

}  // namespace
}  // namespace rvp::replay
