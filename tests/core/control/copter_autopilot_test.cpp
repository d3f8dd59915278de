// Closed-loop tests of CopterAutopilot on the QuadPlant test double (test_plants.hpp): missions,
// cross-track error, mode changes, events, landing and the crash-check disarm.
#include "core/control/copter_autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_plants.hpp"

namespace rvp::core {
namespace {

using testing::QuadPlant;
using testing::SensorNoise;
using testing::SensorSim;

struct Recorder final : EventSink {
  std::vector<Event> events;
  void on_event(const Event& e) noexcept override { events.push_back(e); }
  int count(EventKind k) const {
    int n = 0;
    for (const Event& e : events) n += e.kind == k ? 1 : 0;
    return n;
  }
};

struct Sim {
  QuadPlant plant;
  SensorSim sensors;
  CopterAutopilot ap;
  Recorder rec;
  uint64_t t_us = 0;
  double xtrack_sq = 0;
  int xtrack_n = 0;
  double max_tilt = 0;
  explicit Sim(unsigned seed = 1, SensorNoise n = SensorNoise{}) : sensors(seed, n) { ap.set_event_sink(&rec); }

  void step() {
    const SensorFrame f = sensors.make(t_us, plant.pos, plant.vel, plant.R, plant.w, plant.acc_ned);
    const ActuatorCommand cmd = ap.update(f);
    plant.step(cmd, 0.0025);
    t_us += 2500;
    max_tilt = std::fmax(max_tilt, std::acos(std::fmin(1.0, plant.R[2][2])));
  }
  void run(double seconds) {
    const int n = static_cast<int>(seconds * 400.0);
    for (int i = 0; i < n; ++i) step();
  }
  // Cross-track error of the truth position against the active horizontal leg.
  void sample_xtrack() {
    const NavTarget& t = ap.target();
    const double ox = t.leg_origin_ned_m[0], oy = t.leg_origin_ned_m[1];
    const double dx = t.leg_dest_ned_m[0] - ox, dy = t.leg_dest_ned_m[1] - oy;
    const double len = std::sqrt(dx * dx + dy * dy);
    if (len < 5.0) return;
    const double rx = plant.pos[0] - ox, ry = plant.pos[1] - oy;
    const double e = (dx * ry - dy * rx) / len;
    xtrack_sq += e * e;
    ++xtrack_n;
  }
  double xtrack_rms() const { return xtrack_n ? std::sqrt(xtrack_sq / xtrack_n) : 0.0; }
  bool run_until_complete(double max_s, bool sample = true) {
    const int n = static_cast<int>(max_s * 400.0);
    for (int i = 0; i < n; ++i) {
      step();
      if (sample && ap.armed() && i % 40 == 0) sample_xtrack();
      if (ap.mission_progress().complete) return true;
    }
    return false;
  }
};

TEST(CopterAutopilot, ArmsOnlyAfterEstimatorInitialisedAndEmitsArmEvent) {
  Sim s;
  EXPECT_EQ(s.ap.arm(0), Status::kUnsupported);
  s.run(0.5);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  EXPECT_TRUE(s.ap.armed());
  ASSERT_EQ(s.rec.count(EventKind::kArm), 1);
  EXPECT_TRUE(s.rec.events.back().arm.armed);
}

TEST(CopterAutopilot, TakesOffHoversAndHoldsPositionInLoiter) {
  Sim s;
  s.run(1.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::takeoff(10.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  ASSERT_TRUE(s.run_until_complete(30.0, false));
  s.run(10.0);
  EXPECT_NEAR(-s.plant.pos[2], 10.0, 1.0);
  EXPECT_LT(std::hypot(s.plant.pos[0], s.plant.pos[1]), 1.0);
  EXPECT_TRUE(s.ap.armed());
  EXPECT_FALSE(s.ap.safety().crash_detected);
  EXPECT_NEAR(s.ap.hover_throttle(), 0.45f, 0.08f);  // learned from the 0.35 default
}

TEST(CopterAutopilot, FliesStraight30mLegWithSmallCrossTrackAndLands) {
  Sim s(7);
  s.run(1.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::takeoff(10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(30.0f, 0.0f, 10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::land_here()), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  EXPECT_EQ(s.rec.count(EventKind::kMissionItem), 3);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  ASSERT_TRUE(s.run_until_complete(120.0));
  EXPECT_FALSE(s.ap.armed());  // land complete -> disarmed
  EXPECT_EQ(s.rec.events.back().kind, EventKind::kArm);
  EXPECT_EQ(s.rec.events.back().arm.reason, EventReason::kLandComplete);
  EXPECT_NEAR(s.plant.pos[0], 30.0, 2.0);
  EXPECT_NEAR(s.plant.pos[1], 0.0, 2.0);
  EXPECT_GT(s.xtrack_n, 20);
  EXPECT_LT(s.xtrack_rms(), 1.0);
  EXPECT_FALSE(s.ap.safety().crash_detected);
}

TEST(CopterAutopilot, FliesSquareMissionInOrder) {
  Sim s(3);
  s.run(1.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::takeoff(10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(30.0f, 0.0f, 10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(30.0f, 30.0f, 10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(0.0f, 30.0f, 10.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(0.0f, 0.0f, 10.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  ASSERT_TRUE(s.run_until_complete(200.0));
  std::vector<uint16_t> seq;
  for (const Event& e : s.rec.events)
    if (e.kind == EventKind::kMissionCurrent) seq.push_back(e.mission.seq);
  EXPECT_EQ(seq, (std::vector<uint16_t>{0, 1, 2, 3, 4}));
  EXPECT_LT(s.xtrack_rms(), 1.0);
  EXPECT_LT(s.max_tilt, 0.55);  // ANGLE_MAX 30 deg (+ transient)
  s.run(5.0);
  EXPECT_TRUE(s.ap.armed());  // mission without LAND: holds the last waypoint
  EXPECT_LT(std::hypot(s.plant.pos[0], s.plant.pos[1]), 1.5);
}

TEST(CopterAutopilot, RtlReturnsHomeAndLands) {
  Sim s(5);
  s.run(1.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::takeoff(8.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(15.0f, 10.0f, 8.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  ASSERT_TRUE(s.run_until_complete(60.0, false));
  ASSERT_EQ(s.ap.set_mode(CopterMode::kRtl, s.t_us), Status::kOk);
  s.run(90.0);
  EXPECT_FALSE(s.ap.armed());
  EXPECT_LT(std::hypot(s.plant.pos[0], s.plant.pos[1]), 1.5);
  EXPECT_GT(s.plant.pos[2], -0.2);
}

TEST(CopterAutopilot, CrashCheckDisarmsWhenAttitudeCannotFollow) {
  Sim s(9);
  s.run(1.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::takeoff(10.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  s.run(15.0);
  // The vehicle tips over onto an obstacle: rolled to 60 deg within 0.5 s (gyro sees it), then
  // it rests there, not accelerating, with the controller unable to level it.
  const double zero[3] = {0, 0, 0};
  int ticks_to_disarm = -1;
  const int ramp = 200;
  for (int i = 0; i < 5 * 400 && ticks_to_disarm < 0; ++i) {
    const double ang = 1.05 * std::fmin(1.0, (i + 1) / static_cast<double>(ramp));
    const double c = std::cos(ang), sn = std::sin(ang);
    const double R[3][3] = {{1, 0, 0}, {0, c, -sn}, {0, sn, c}};
    const double w[3] = {i < ramp ? 1.05 / (ramp * 0.0025) : 0.0, 0, 0};
    const SensorFrame f = s.sensors.make(s.t_us, s.plant.pos, zero, R, w, zero);
    (void)s.ap.update(f);
    s.t_us += 2500;
    if (!s.ap.armed()) ticks_to_disarm = i;
  }
  ASSERT_GE(ticks_to_disarm, 0);
  EXPECT_GE(ticks_to_disarm, 2 * 400);  // FS_CRASH_TIME 2 s (+ estimator settling)
  EXPECT_TRUE(s.ap.safety().crash_detected);
  ASSERT_EQ(s.rec.events.back().kind, EventKind::kArm);
  EXPECT_FALSE(s.rec.events.back().arm.armed);
  EXPECT_EQ(s.rec.events.back().arm.reason, EventReason::kCrashCheck);
}

TEST(CopterAutopilot, SetParamEmitsEventAndTakesEffect) {
  Sim s;
  EXPECT_EQ(s.ap.set_param("PSC_VELXY_P", 5.7f, 123), Status::kOk);
  ASSERT_EQ(s.rec.events.size(), 1u);
  const Event& e = s.rec.events[0];
  EXPECT_EQ(e.kind, EventKind::kParamSet);
  EXPECT_EQ(e.t_us, 123u);
  EXPECT_STREQ(e.param_set.name, "PSC_VELXY_P");
  EXPECT_FLOAT_EQ(e.param_set.old_value, 2.0f);
  EXPECT_FLOAT_EQ(e.param_set.new_value, 5.7f);
  EXPECT_FLOAT_EQ(s.ap.params().get(ParamId::PSC_VELXY_P), 5.7f);
  EXPECT_EQ(s.ap.set_param("PSC_VELXY_P", -1.0f, 124), Status::kInvalidArgument);
  EXPECT_EQ(s.ap.set_param("NO_SUCH_PARAM", 1.0f, 125), Status::kNotFound);
  EXPECT_EQ(s.rec.events.size(), 1u);  // rejected sets are not events
}

TEST(CopterAutopilot, ModeChangesAreEventsAndUnsupportedModesRejected) {
  Sim s;
  s.run(0.5);
  EXPECT_EQ(s.ap.set_mode(CopterMode::kStabilize, s.t_us), Status::kUnsupported);
  EXPECT_EQ(s.ap.set_mode(CopterMode::kGuided, s.t_us), Status::kOk);
  ASSERT_EQ(s.rec.count(EventKind::kModeChange), 1);
  EXPECT_EQ(s.rec.events.back().mode_change.old_mode, static_cast<uint8_t>(CopterMode::kLoiter));
  EXPECT_EQ(s.rec.events.back().mode_change.new_mode, static_cast<uint8_t>(CopterMode::kGuided));
  EXPECT_EQ(s.ap.mode(), CopterMode::kGuided);
}

TEST(CopterAutopilot, GuidedFliesToCommandedPoint) {
  Sim s(11);
  s.run(1.0);
  ASSERT_EQ(s.ap.set_mode(CopterMode::kGuided, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  const float target[3] = {10.0f, -5.0f, -6.0f};
  ASSERT_EQ(s.ap.set_guided_target(target, s.t_us), Status::kOk);
  s.run(30.0);
  EXPECT_NEAR(s.plant.pos[0], 10.0, 1.0);
  EXPECT_NEAR(s.plant.pos[1], -5.0, 1.0);
  EXPECT_NEAR(s.plant.pos[2], -6.0, 1.0);
}

// ArduCopter's altitude-hold lean limit: an overloaded vehicle (hover at 0.75 of full thrust)
// leans at most acos(0.75 / 0.8) ~ 20 deg, so in a wind that needs ~25 deg it holds its altitude
// and is blown downwind; the same wind is held against by a vehicle with thrust to spare.
TEST(CopterAutopilot, OverloadedVehicleGivesUpLeanToHoldAltitude) {
  struct Outcome {
    double drift_n_m, alt_err_m, max_tilt_deg;
  };
  auto hold_in_wind = [](double hover) {
    Sim s(13);
    s.plant.hover = hover;
    s.run(1.0);
    EXPECT_EQ(s.ap.set_mode(CopterMode::kGuided, s.t_us), Status::kOk);
    EXPECT_EQ(s.ap.arm(s.t_us), Status::kOk);
    const float target[3] = {0.0f, 0.0f, -10.0f};
    EXPECT_EQ(s.ap.set_guided_target(target, s.t_us), Status::kOk);
    s.run(20.0);
    s.plant.wind[0] = -28.0;  // from the north: 7 N of drag, 4.7 m/s/s to hold, ~25.5 deg
    s.run(8.0);
    s.max_tilt = 0.0;
    const double n0 = s.plant.pos[0];
    double alt_err = 0.0;
    for (int i = 0; i < 40; ++i) {
      s.run(0.25);
      alt_err = std::fmax(alt_err, std::fabs(-s.plant.pos[2] - 10.0));
    }
    return Outcome{n0 - s.plant.pos[0], alt_err, s.max_tilt * 180.0 / M_PI};
  };
  const Outcome spare = hold_in_wind(0.45);
  const Outcome overloaded = hold_in_wind(0.75);
  EXPECT_LT(std::fabs(spare.drift_n_m), 1.0);
  EXPECT_GT(spare.max_tilt_deg, 24.0);
  EXPECT_LT(overloaded.max_tilt_deg, 23.0);
  EXPECT_GT(overloaded.drift_n_m, 5.0);  // blown south while the limit holds
  EXPECT_LT(overloaded.alt_err_m, 1.0);
}

}  // namespace
}  // namespace rvp::core
