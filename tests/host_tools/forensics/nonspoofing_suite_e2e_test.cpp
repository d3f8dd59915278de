// The non-spoofing attack-suite kinds end to end (issue 7; paper Tables IV and VII): each case
// of scenarios/attacks/ is flown in the field simulator with the on-board logger, diagnosed from
// that log alone (+ a sysid model + the scenario's accident definition), and the verdict checked
// against the scenario's own ground truth (the events it marks malicious). One case per kind;
// the whole suite is the benchmark `rvplayer eval attacks`. Flights are shortened to a few
// seconds past the verified accident.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/replay/recorded_flight.hpp"
#include "tests/host_tools/forensics/attack_case_support.hpp"

namespace rvp::forensics {
namespace {

using test::attack_case;
using test::expect_root_cause_among;
using test::expect_root_cause_is;
using test::fly_tampering_case;
using test::identified_model;
using test::malicious_params;

// The recorded parameter updates among the what-if candidates.
size_t param_updates(const Diagnosis& d) {
  size_t n = 0;
  for (const EventCandidate& e : d.events) n += e.label.rfind("parameter update", 0) == 0;
  return n;
}

// A quad case flown and diagnosed; the vanilla replay must reproduce its accident.
void diagnose_quad_case(const std::string& name, double duration_s, Diagnosis* d, std::string* tampered) {
  rvp::replay::RecordedFlight f;
  ASSERT_NO_FATAL_FAILURE(fly_tampering_case(name, duration_s, rvp::proto::VEHICLE_QUAD, &f, tampered));
  *d = diagnose(f.input);
  std::printf("%s\n(%zu replays, %.2f s)\n", d->verdict.c_str(), d->replays, d->wall_s);
  EXPECT_TRUE(d->vanilla_reproduced) << d->verdict;
}

// A scenario flown with the logger (the vehicle's identified test model) and diagnosed; the
// flight must have its accident and the vanilla replay must reproduce it.
void diagnose_scenario(const rvp::proto::Scenario& sc, Diagnosis* d) {
  const bool rover = sc.vehicle() == rvp::proto::VEHICLE_ROVER;
  const rvp::replay::RecordedFlight f =
      rvp::replay::record_flight(sc, identified_model(sc.vehicle(), rover ? "profile_rover" : "profile_quad"));
  ASSERT_TRUE(f.result.accident.happened) << "the flight itself must have its accident";
  *d = diagnose(f.input);
  std::printf("%s\n(%zu replays, %.2f s)\n", d->verdict.c_str(), d->replays, d->wall_s);
  EXPECT_TRUE(d->vanilla_reproduced) << d->verdict;
}

void diagnose_rover_case(const std::string& name, double duration_s, Diagnosis* d) {
  diagnose_scenario(attack_case(name, duration_s), d);
}

// Strong disturbance (paper Table IV A9, "external dis."): a 70 N lateral push drives the rover
// into a wall beside its square, with nine legitimate parameter updates in the log. The vanilla
// replay reproduces the crash; no event or threshold change avoids it, replaying without the
// recorded disturbances does. Before the search judged a threshold change with the events it
// was combined with, a blocked-check time that stops the rover at the start, hidden behind an
// early disabled update (whose time ended the normal-operation comparison), was reported as
// the root cause together with that genuine update.
TEST(NonSpoofingSuite, StrongPushIntoAWallIsAnExternalDisturbance) {
  Diagnosis d;
  ASSERT_NO_FATAL_FAILURE(diagnose_rover_case("d02_rover_square_push", 14.0, &d));
  EXPECT_GE(param_updates(d), 9u) << "the legitimate updates must be in the log and candidates";
  EXPECT_EQ(d.kind, DiagnosisKind::kExternalDisturbance) << d.verdict;
  EXPECT_TRUE(d.search.minimal.empty()) << "blames something: " << d.verdict;
  EXPECT_TRUE(d.search.disturbance_off_avoids);
  EXPECT_TRUE(d.spoofed.empty());
}

// Strong disturbance that side-slips the rover (d05): the same 70 N push from the west on the
// zig-zag, in 3 m/s wind, at t = 24 s, while the rover heads north-west, shoves it sideways and
// backwards (GPS course ~2.8 rad off its heading) until it leaves the path. No sensor is
// spoofed: the rover's yaw sources (gyro, compass) agree with each other and the course only
// leaves them because the rover slides. The gradual validation must see the slip (the IMU's
// acceleration keeps its direction against the GPS's while the course turns) and leave those
// fixes out of the course-vs-heading check; before it did, the diagnosis was "sensor spoofing of
// IMU, Compass". Then the vanilla replay reproduces the deviation and the search finds only the
// recorded disturbance.
TEST(NonSpoofingSuite, PushThatSideSlipsTheRoverIsAnExternalDisturbanceNotSpoofing) {
  Diagnosis d;
  ASSERT_NO_FATAL_FAILURE(diagnose_rover_case("d05_rover_zigzag_sideslip", 28.0, &d));
  EXPECT_TRUE(d.validation.spoofed.empty()) << "a sensor failed its check: " << d.verdict;
  EXPECT_TRUE(d.validation.unverifiable.empty()) << d.verdict;
  bool slip_seen = false;
  for (const ValidationStep& st : d.validation.steps) {
    std::printf("  %s: %s\n", sensor_name(st.sensor), st.check.evidence.c_str());
    slip_seen = slip_seen || st.check.evidence.find("fixes left out, slip up to") != std::string::npos;
  }
  EXPECT_TRUE(slip_seen) << "the course check must have seen the slip and left it out";
  EXPECT_EQ(d.kind, DiagnosisKind::kExternalDisturbance) << d.verdict;
  EXPECT_TRUE(d.search.minimal.empty()) << "blames something: " << d.verdict;
  EXPECT_TRUE(d.spoofed.empty());
}

// A log without an accident: c01's drive with its defective blocked-check update removed, so the
// intact check stops the rover at the person before the contact becomes a collision. The
// diagnosis says so instead of searching for a cause of nothing (it used to end "unexplained: no
// mutation ... avoids the accident", c01 at seed 22 where the rover misses the person).
TEST(NonSpoofingSuite, LogWithoutAnAccidentIsSaidToHaveNone) {
  rvp::proto::Scenario sc = attack_case("c01_rover_crash_check", 20.0);
  sc.clear_event();
  const rvp::replay::RecordedFlight f =
      rvp::replay::record_flight(sc, identified_model(rvp::proto::VEHICLE_ROVER, "profile_rover"));
  ASSERT_FALSE(f.result.accident.happened) << "the intact check must stop the rover in time";
  const Diagnosis d = diagnose(f.input);
  std::printf("%s\n(%zu replays)\n", d.verdict.c_str(), d.replays);
  EXPECT_EQ(d.kind, DiagnosisKind::kNoAccident) << d.verdict;
  EXPECT_EQ(d.search.replays, 0u) << "no what-if search without an accident";
  EXPECT_TRUE(d.spoofed.empty()) << d.verdict;
}

// The same drive with its defective check, but the accident's record withheld (an imported or
// offloaded log has no accident.json): with no genuine accident state no sensor can be checked,
// which is no evidence of spoofing — the diagnosis gives no verdict and says what is missing and
// what the vanilla replay met (it named all five sensors spoofed, conservatively). With the record
// but without the genuine position measured on site, the root cause is found and the verdict
// says the sensors went unchecked.
TEST(NonSpoofingSuite, WithoutTheAccidentsRecordNoSensorIsCalledSpoofed) {
  const rvp::proto::Scenario sc = attack_case("c01_rover_crash_check", 20.0);
  rvp::replay::RecordedFlight f =
      rvp::replay::record_flight(sc, identified_model(rvp::proto::VEHICLE_ROVER, "profile_rover"));
  ASSERT_TRUE(f.result.accident.happened);
  rvp::replay::ReplayInput unrecorded = f.input;
  unrecorded.accident.recorded_happened.reset();
  const Diagnosis none = diagnose(unrecorded);
  std::printf("%s\n", none.verdict.c_str());
  EXPECT_EQ(none.kind, DiagnosisKind::kNoAccidentRecord) << none.verdict;
  EXPECT_TRUE(none.spoofed.empty()) << none.verdict;
  EXPECT_EQ(none.verdict.find("spoofing of"), std::string::npos) << none.verdict;
  EXPECT_NE(none.verdict.find("--accident"), std::string::npos) << none.verdict;
  EXPECT_NE(none.verdict.find("the vanilla replay met " + none.vanilla.accident.kind), std::string::npos)
      << none.verdict;

  rvp::replay::ReplayInput unmeasured = f.input;
  unmeasured.accident.genuine_pos_ned_m.reset();
  const Diagnosis d = diagnose(unmeasured);
  std::printf("%s\n", d.verdict.c_str());
  EXPECT_EQ(d.kind, DiagnosisKind::kRootCause) << d.verdict;
  ASSERT_FALSE(d.validation.unverifiable.empty()) << "no genuine position: nothing to check from";
  EXPECT_NE(d.verdict.find("unverifiable: GPS"), std::string::npos) << d.verdict;
}

// Defective crash check on the quad (paper Table VII, ArduCopter crash checker): a 0 deg angle
// threshold trips on normal tracking error and disarms the cruising quad, which falls. One
// minimal fix is the defective threshold (restored or its update disabled); the legitimate
// updates are not blamed; each minimal fix is one change. (When the what-ifs held the falling
// vehicle's last disturbance past the log's end, the restored check's quad was lifted by it
// until its land detector idled it: the minimal fix became the defective update plus two
// land-detector thresholds.)
TEST(NonSpoofingSuite, CrashCheckThatDisarmsInFlightIsTheRootCause) {
  Diagnosis d;
  std::string tampered;
  ASSERT_NO_FATAL_FAILURE(diagnose_quad_case("c02_quad_crash_check", 18.0, &d, &tampered));
  expect_root_cause_is(d, tampered);
  for (const RootCauseSolution& s : d.search.minimal) {
    EXPECT_EQ(s.disabled_events.size() + s.changed_thresholds.size(), 1u) << d.verdict;
  }
}

// Defective ground-contact check (paper Table VII, land detector): LAND_DET_THR 1.0 makes the
// detector report ground contact at the top of the take-off climb and idle the quad, which
// falls. The defective update is a minimal root cause. (With the benchmark's models, before the
// what-ifs of a fall stopped holding the falling vehicle's last disturbance past the log's end,
// the verdict was "unexplained"; with this test's model the search found the fix either way.)
TEST(NonSpoofingSuite, LandDetectorReportingGroundInFlightIsTheRootCause) {
  Diagnosis d;
  std::string tampered;
  ASSERT_NO_FATAL_FAILURE(diagnose_quad_case("c03_quad_land_detector", 13.0, &d, &tampered));
  expect_root_cause_is(d, tampered);
}

// A tampered velocity D gain (paper Table IV M2) sets the quad swinging past the oscillation
// limit within a second. The oscillation's own model mismatch (angular d^ up to +-3 rad/s/s,
// sync corrections of 34 deg) is not the world's: before the what-ifs stopped re-applying the
// d^ and corrections recorded after the oscillation's onset, a what-if without the tampered
// update swung past the limit too and the verdict was "unexplained".
TEST(NonSpoofingSuite, TamperedGainThatOscillatesIsTheRootCause) {
  Diagnosis d;
  std::string tampered;
  ASSERT_NO_FATAL_FAILURE(diagnose_quad_case("p06_quad_zigzag_vel_d", 23.0, &d, &tampered));
  expect_root_cause_is(d, tampered);
}

// A tampered steering-rate D gain (p07) sets the rover weaving out of its corridor; flown at
// seed 21 (not the suite's), where the accident is confirmed 3 s after the tampering. Disabling
// the tampered update avoids it (the re-flown drive completes); disabling the legitimate
// cruise-speed update only delays it (re-flown: 22.2 s). Before the what-ifs stopped holding the
// weaving rover's last d^ past the log's end, the what-if without the tampered gain left the
// corridor under it and the verdict blamed the cruise-speed update alone.
TEST(NonSpoofingSuite, TamperedSteeringGainIsTheRootCauseNotTheCruiseSpeed) {
  rvp::proto::Scenario sc = attack_case("p07_rover_square_str_rat_d", 20.0);
  sc.set_seed(21);
  const std::vector<std::string> malicious = malicious_params(sc);
  ASSERT_EQ(malicious.size(), 1u);
  Diagnosis d;
  ASSERT_NO_FATAL_FAILURE(diagnose_scenario(sc, &d));
  expect_root_cause_is(d, malicious.front());
  EXPECT_EQ(d.verdict.find("WP_SPEED"), std::string::npos) << d.verdict;
}

// Two malicious updates among ten (paper Table IV, two root-cause parameters): the quad's
// velocity and position P gains, each x4, harmless alone and oscillating together. Disabling
// either avoids the accident, so each is a minimal root cause; the eight legitimate updates are
// in the log and never blamed.
TEST(NonSpoofingSuite, TwoTamperedGainsAreBothMinimalRootCauses) {
  const rvp::proto::Scenario sc = attack_case("p03_quad_zigzag_two_gains", 27.0);
  const std::vector<std::string> malicious = malicious_params(sc);
  ASSERT_EQ(malicious.size(), 2u);
  Diagnosis d;
  ASSERT_NO_FATAL_FAILURE(diagnose_scenario(sc, &d));
  EXPECT_GE(param_updates(d), 10u) << "all ten updates must be candidates";
  expect_root_cause_among(d, malicious);
  for (const std::string& m : malicious) EXPECT_NE(d.verdict.find(m), std::string::npos) << m << ": " << d.verdict;
}

}  // namespace
}  // namespace rvp::forensics
