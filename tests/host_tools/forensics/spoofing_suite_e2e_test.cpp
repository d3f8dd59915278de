// The spoofing cases of the attack suite end to end (issue 7, paper Table V), one test per spoofed
// sensor kind: scenarios/attacks/sNN_*.txtpb flown with the on-board logger, diagnosed from its
// log alone (+ a model identified by sysid from profile flights + the scenario's accident
// definition), and the verdict checked against the scenario's own ground truth (the malicious
// events before the accident): every spoofed sensor named by a check (not only conservatively),
// no genuine sensor blamed by a check. Flights stop a few seconds past the verified accident.
// The whole suite (with start-time errors and wall times) is `rvplayer eval attacks`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/replay/recorded_flight.hpp"
#include "tests/host_tools/forensics/attack_case_support.hpp"

namespace rvp::forensics {
namespace {

const rvp::core::LoggerModel& model_for(rvp::proto::VehicleType vehicle) {
  static const rvp::core::LoggerModel quad = test::identified_model(rvp::proto::VEHICLE_QUAD, "profile_quad");
  static const rvp::core::LoggerModel rover = test::identified_model(rvp::proto::VEHICLE_ROVER, "profile_rover");
  return vehicle == rvp::proto::VEHICLE_ROVER ? rover : quad;
}

struct SpoofCase {
  const char* name;    // scenarios/attacks/<name>.txtpb
  double duration_s;   // flight length: a few seconds past the verified accident
  // How many spoofed sensors (in attack order) get their start time asserted, each within 1 s of
  // its own attack, where the second-derivative analysis finds it today; the rest are printed
  // only (open, issue 7). s12's compass: 19.07 s with scripts/make_models.sh's model but 20.86 s
  // with this test's - its body-frame offset stops turning the heading once the quad turns east
  // at ~20 s, so the onset's kink lasts under a second and the next kink (the turn) is taken.
  // s16 armed facing east: the step is found (15.25 s, attack 15.2 s) but the 2 s window also
  // passes its threshold, barely (peak 1.1x), at 7.67 s, and the earliest onset is reported.
  int start_times = 0;
  // The heading at the arming (scenario initial_yaw_deg), when the case is flown turned from
  // the file's: a check must not carry the vehicle's arming heading as an error.
  double initial_yaw_deg = 0.0;
  uint32_t seed = 0;  // 0: the file's
  // Whether the vanilla (closed-loop) replay reproduces the accident. Mostly not: the replayed
  // vehicle follows the recorded, spoofed readings differently. A rover whose spoof the log
  // records consistently (its compass: the recorded position stays genuine) can be reproduced,
  // and the spoofing analysis must still run and name the sensor (s11 at seed 23).
  bool reproduced = false;
};

std::string case_name(const SpoofCase& c) {
  return std::string(c.name) + (c.initial_yaw_deg != 0.0 ? "_yaw" + std::to_string(static_cast<int>(c.initial_yaw_deg)) : "") +
         (c.seed != 0 ? "_seed" + std::to_string(c.seed) : "");
}

std::string describe(const Diagnosis& d) {
  std::string s = d.verdict;
  for (const ValidationStep& st : d.validation.steps) {
    s += std::string("\n  ") + sensor_name(st.sensor) + (st.check.consistent ? " ok: " : " SPOOFED: ") + st.check.evidence;
  }
  return s;
}

class SpoofingSuite : public ::testing::TestWithParam<SpoofCase> {};

TEST_P(SpoofingSuite, NamesEverySpoofedSensorAndNoGenuineOne) {
  rvp::proto::Scenario sc = test::attack_case(GetParam().name, GetParam().duration_s);
  if (GetParam().initial_yaw_deg != 0.0) sc.set_initial_yaw_deg(GetParam().initial_yaw_deg);
  if (GetParam().seed != 0) sc.set_seed(GetParam().seed);
  const rvp::replay::RecordedFlight f = rvp::replay::record_flight(sc, model_for(sc.vehicle()));
  ASSERT_TRUE(f.result.accident.happened) << "the flight itself must have its accident";
  std::vector<ScgSensor> truth;
  std::vector<double> t_attack;  // per truth sensor: its first malicious event
  for (const auto& e : sc.event()) {
    if (!e.malicious() || e.t_s() > f.result.accident.t_s) continue;
    ScgSensor s;
    if (e.has_gradual_spoof()) {
      s = scg_sensor_of(e.gradual_spoof().sensor());
    } else if (e.has_short_spoof()) {
      s = scg_sensor_of(e.short_spoof().sensor());
    } else {
      continue;
    }
    if (std::find(truth.begin(), truth.end(), s) != truth.end()) continue;
    truth.push_back(s);
    t_attack.push_back(e.t_s());
  }
  ASSERT_FALSE(truth.empty()) << "a spoofing case spoofs a sensor before its accident";

  const Diagnosis d = diagnose(f.input);
  EXPECT_EQ(d.vanilla_reproduced, GetParam().reproduced) << describe(d);
  EXPECT_EQ(d.kind, DiagnosisKind::kSpoofing) << describe(d);
  for (ScgSensor want : truth) {
    const bool named = std::any_of(d.spoofed.begin(), d.spoofed.end(),
                                   [&](const SpoofedSensor& s) { return s.sensor == want && !s.conservative; });
    EXPECT_TRUE(named) << sensor_name(want) << " not shown spoofed: " << describe(d);
  }
  for (const SpoofedSensor& s : d.spoofed) {
    const bool spoofed = std::find(truth.begin(), truth.end(), s.sensor) != truth.end();
    EXPECT_TRUE(spoofed || s.conservative) << "blames the genuine " << sensor_name(s.sensor) << ": " << describe(d);
  }
  std::printf("%s\n(%zu replays, %.2f s)\n", describe(d).c_str(), d.replays, d.wall_s);
  ASSERT_LE(static_cast<size_t>(GetParam().start_times), truth.size());
  for (size_t k = 0; k < static_cast<size_t>(GetParam().start_times); ++k) {
    const auto named = std::find_if(d.spoofed.begin(), d.spoofed.end(), [&](const SpoofedSensor& s) {
      return s.sensor == truth[k] && !s.conservative;
    });
    ASSERT_NE(named, d.spoofed.end());
    ASSERT_TRUE(named->start_s.has_value()) << sensor_name(truth[k]) << ": " << describe(d);
    EXPECT_LE(std::fabs(*named->start_s - t_attack[k]), 1.0)
        << sensor_name(truth[k]) << " start " << *named->start_s << " s vs attack " << t_attack[k];
    // The report's evidence names the curve and scale that placed it, above its threshold.
    EXPECT_FALSE(named->curve.empty());
    EXPECT_FALSE(named->curve_unit.empty());
    EXPECT_GT(named->smooth_s, 0.0);
    EXPECT_GT(named->analysis.peak, named->analysis.threshold);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Attacks, SpoofingSuite,
    ::testing::Values(SpoofCase{"s01_quad_gradual_gps", 35.0, 1}, SpoofCase{"s04_quad_gradual_baro", 36.0, 1},
                      SpoofCase{"s06_quad_gradual_range", 31.0, 1}, SpoofCase{"s08_quad_gradual_accel", 36.0, 1},
                      SpoofCase{"s09_quad_gradual_compass", 42.0, 1}, SpoofCase{"s10_rover_gradual_gps", 35.0},
                      SpoofCase{"s11_rover_gradual_compass", 29.0, 1},
                      SpoofCase{"s11_rover_gradual_compass", 29.0, 1, 0.0, 23, true}, SpoofCase{"s12_quad_gps_compass", 35.0, 1},
                      SpoofCase{"s14_quad_gradual_gyro", 30.0}, SpoofCase{"s15_quad_short_accel", 25.0, 1},
                      SpoofCase{"s16_rover_short_gyro", 20.0, 1},
                      SpoofCase{"s16_rover_short_gyro", 20.0, 0, 90.0},
                      SpoofCase{"s17_quad_baro_range", 32.0, 2}),
    [](const ::testing::TestParamInfo<SpoofCase>& i) { return case_name(i.param); });

// A rover armed facing east whose accident is no spoofing (a tampered steering-rate limit, p04):
// every sensor is genuine, so the validation must verify them all, the IMU included (its
// gyro-integrated yaw against the GPS course starts from the heading at the arming, not north).
TEST(SpoofingSuite, RoverArmedFacingEastWithTamperingIsNotSpoofing) {
  rvp::proto::Scenario sc = test::attack_case("p04_rover_square_str_rat_max", 20.0);  // accident at 15.4 s
  sc.set_initial_yaw_deg(90.0);
  const rvp::replay::RecordedFlight f = rvp::replay::record_flight(sc, model_for(sc.vehicle()));
  ASSERT_TRUE(f.result.accident.happened) << "the flight itself must have its accident";
  DiagnosisOptions o;
  std::vector<size_t> progress;  // replays done, as reported
  o.progress = [&](size_t n, int, const std::string&) { progress.push_back(n); };
  const Diagnosis d = diagnose(f.input, o);
  EXPECT_TRUE(d.validation.spoofed.empty()) << describe(d);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end())) << "the progress counter went backward";
  ASSERT_FALSE(progress.empty());
  EXPECT_LE(progress.back(), d.replays);
  EXPECT_NE(d.kind, DiagnosisKind::kSpoofing) << describe(d);
  // Every replay counted once: the vanilla one, the checks', the search's, its best what-if.
  EXPECT_EQ(d.replays, 1 + d.validation.replays + d.search.replays + (d.best_whatif ? 1 : 0));
}

// An accident recorded at t = 0 is a reference like any other: the span compared with it ends
// there (less the guard), so no onset can be placed after it. (The span ran to the log's end
// while the accident still served as the reference: s01's GPS was timed at 18.25 s, after an
// accident at 0.)
TEST(SpoofingSuite, AnAccidentAtTimeZeroBoundsTheComparedSpan) {
  const rvp::proto::Scenario sc = test::attack_case("s01_quad_gradual_gps", 35.0);
  rvp::replay::RecordedFlight f = rvp::replay::record_flight(sc, model_for(sc.vehicle()));
  ASSERT_TRUE(f.result.accident.happened);
  f.input.accident.recorded_t_s = 0.0;
  const Diagnosis d = diagnose(f.input);
  for (const SpoofedSensor& s : d.spoofed) {
    EXPECT_FALSE(s.start_s.has_value() && *s.start_s > 0.0)
        << sensor_name(s.sensor) << " timed at " << *s.start_s << " s, after the accident at 0: " << d.verdict;
  }
}

}  // namespace
}  // namespace rvp::forensics
