// SCG gradual validation on synthetic per-sensor check outcomes.
#include "host_tools/forensics/gradual_validation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

namespace rvp::forensics {
namespace {

using S = ScgSensor;

// A check that fails exactly for the spoofed sensors, recording the references it was given.
struct FakeChecks {
  std::set<S> spoofed;
  std::set<S> unusable_first;  // no comparable reference on the first call (then usable)
  std::vector<std::pair<S, std::vector<ScgReference>>> calls;
  SensorCheckFn fn() {
    return [this](S s, const std::vector<ScgReference>& refs) {
      calls.emplace_back(s, refs);
      // A spoofed reference would make any comparison fail: it must never be offered.
      for (const ScgReference& r : refs) EXPECT_TRUE(r.accident || spoofed.count(r.sensor) == 0);
      SensorCheck c;
      c.consistent = spoofed.count(s) == 0;
      c.replays = 2;
      if (unusable_first.erase(s) != 0) c.usable = false;
      return c;
    };
  }
};

TEST(GradualValidation, NoSpoofingVerifiesTheWholeQuadPath) {
  FakeChecks f;
  const ValidationResult r = validate_sensors(quad_scg(), f.fn());
  EXPECT_EQ(r.path, "GBRIC");
  EXPECT_FALSE(r.any_spoofing());
  EXPECT_EQ(r.verified.size(), 5u);
  EXPECT_EQ(r.replays, 10u);
  // GPS is checked against the genuine accident state only.
  ASSERT_FALSE(f.calls.empty());
  for (const ScgReference& ref : f.calls[0].second) EXPECT_TRUE(ref.accident);
  // The compass is verified through the IMU at the yaw fusion.
  const auto& compass = f.calls.back();
  EXPECT_EQ(compass.first, S::kCompass);
  ASSERT_EQ(compass.second.size(), 1u);
  EXPECT_EQ(compass.second[0].sensor, S::kImu);
  EXPECT_EQ(compass.second[0].state, "yaw");
}

// A check that cannot compare (e.g. no rangefinder reading near the accident) leaves the sensor
// undecided, neither verified nor spoofed; it is retried once another sensor is verified.
TEST(GradualValidation, UnusableCheckIsRetriedWithMoreReferences) {
  FakeChecks f;
  f.unusable_first = {S::kRangefinder};
  const ValidationResult r = validate_sensors(quad_scg(), f.fn());
  EXPECT_FALSE(r.any_spoofing());
  EXPECT_EQ(r.verified.size(), 5u);
  EXPECT_EQ(r.steps.size(), 5u);
  EXPECT_EQ(r.path, "GBIRC");  // R retried after the IMU was verified
  EXPECT_EQ(r.replays, 12u);   // the unusable attempt's replays are counted too
}

TEST(GradualValidation, SensorNeverComparableIsUnverifiable) {
  FakeChecks f;
  const SensorCheckFn inner = f.fn();
  const ValidationResult r = validate_sensors(quad_scg(), [&](S s, const std::vector<ScgReference>& refs) {
    SensorCheck c = inner(s, refs);
    if (s == S::kCompass) c.usable = false;
    return c;
  });
  EXPECT_EQ(r.unverifiable, (std::vector<S>{S::kCompass}));
  EXPECT_TRUE(r.spoofed.empty());
  EXPECT_EQ(r.path, "GBRI");
}

TEST(GradualValidation, SpoofedGpsIsReportedAndNotUsedAsReference) {
  FakeChecks f;
  f.spoofed = {S::kGps};
  const ValidationResult r = validate_sensors(quad_scg(), f.fn());
  EXPECT_EQ(r.spoofed, (std::vector<S>{S::kGps}));
  EXPECT_TRUE(r.unverifiable.empty());
  EXPECT_EQ(r.path, "GBRIC");
}

TEST(GradualValidation, SpoofedBaroAndRangefinderBothFound) {
  FakeChecks f;
  f.spoofed = {S::kBaro, S::kRangefinder};
  const ValidationResult r = validate_sensors(quad_scg(), f.fn());
  EXPECT_EQ(r.spoofed, (std::vector<S>{S::kBaro, S::kRangefinder}));
  EXPECT_TRUE(r.unverifiable.empty());
}

TEST(GradualValidation, RoverCompassSpoofedAfterImuVerified) {
  FakeChecks f;
  f.spoofed = {S::kCompass};
  const ValidationResult r = validate_sensors(rover_scg(), f.fn());
  EXPECT_EQ(r.path, "GIC");
  EXPECT_EQ(r.spoofed, (std::vector<S>{S::kCompass}));
}

// A rover's spoofed yaw gyro: the compass still has a clean reference at the yaw fusion, the
// GPS course over ground, so it is verified rather than reported conservatively (and the spoofed
// IMU is never offered to it as a reference).
TEST(GradualValidation, RoverCompassVerifiedByGpsCourseWhenImuSpoofed) {
  FakeChecks f;
  f.spoofed = {S::kImu};
  const ValidationResult r = validate_sensors(rover_scg(), f.fn());
  EXPECT_EQ(r.path, "GIC");
  EXPECT_EQ(r.spoofed, (std::vector<S>{S::kImu}));
  EXPECT_EQ(r.verified, (std::vector<S>{S::kGps, S::kCompass}));
  EXPECT_TRUE(r.unverifiable.empty());
}

TEST(GradualValidation, NoCleanPathMeansConservativelySpoofed) {
  // GPS and IMU spoofed: nothing clean meets the compass at the yaw fusion.
  FakeChecks f;
  f.spoofed = {S::kGps, S::kImu};
  const ValidationResult r = validate_sensors(rover_scg(), f.fn());
  EXPECT_EQ(r.spoofed, (std::vector<S>{S::kGps, S::kImu}));
  EXPECT_EQ(r.unverifiable, (std::vector<S>{S::kCompass}));
  EXPECT_TRUE(r.any_spoofing());
}

TEST(GradualValidation, ReferencesFollowTheFusionNodes) {
  const StateComputationGraph g = quad_scg();
  EXPECT_TRUE(references_for(g, S::kCompass, {}).empty());  // yaw is no accident state
  const auto baro = references_for(g, S::kBaro, {S::kGps});
  ASSERT_EQ(baro.size(), 2u);  // accident pos_z and GPS at pos_z
  EXPECT_TRUE(baro[0].accident);
  EXPECT_EQ(baro[1].sensor, S::kGps);
}

}  // namespace
}  // namespace rvp::forensics
