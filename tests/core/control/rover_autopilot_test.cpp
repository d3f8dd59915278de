// Closed-loop tests of RoverAutopilot on the kinematic RoverPlant test double: waypoint
// sequencing, HOLD at mission end, blocked detection -> HOLD + disarm with events.
#include "core/control/rover_autopilot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_plants.hpp"

namespace rvp::core {
namespace {

using testing::RoverPlant;
using testing::SensorNoise;
using testing::SensorSim;

struct Recorder final : EventSink {
  std::vector<Event> events;
  void on_event(const Event& e) noexcept override { events.push_back(e); }
};

struct RoverSim {
  RoverPlant plant;
  SensorSim sensors;
  RoverAutopilot ap;
  Recorder rec;
  uint64_t t_us = 0;
  double max_xtrack = 0;
  explicit RoverSim(unsigned seed = 1) : sensors(seed, make_noise()) { ap.set_event_sink(&rec); }
  static SensorNoise make_noise() {
    SensorNoise n;
    n.range = false;
    n.gps = 0.3f;       // u-blox class receiver on a ground vehicle
    n.gps_vel = 0.05f;
    return n;
  }
  void step() {
    double R[3][3];
    plant.rot(R);
    const double w[3] = {0, 0, plant.yaw_rate};
    const SensorFrame f = sensors.make(t_us, plant.pos, plant.vel, R, w, plant.acc_ned);
    const ActuatorCommand cmd = ap.update(f);
    plant.step(cmd, 0.02);
    t_us += 20000;
  }
  void run(double s) {
    for (int i = 0; i < static_cast<int>(s * 50); ++i) step();
  }
};

TEST(RoverAutopilot, DrivesSquareMissionInOrderThenHolds) {
  RoverSim s;
  s.run(2.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::waypoint(30.0f, 0.0f, 0.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(30.0f, 30.0f, 0.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(0.0f, 30.0f, 0.0f)), Status::kOk);
  ASSERT_EQ(m.add(Mission::waypoint(0.0f, 0.0f, 0.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(RoverMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  double xt_sq = 0;
  int n = 0;
  for (int i = 0; i < 150 * 50 && !s.ap.mission_progress().complete; ++i) {
    s.step();
    if (i % 10 == 0) { xt_sq += s.ap.crosstrack_m() * s.ap.crosstrack_m(); ++n; }
  }
  ASSERT_TRUE(s.ap.mission_progress().complete);
  EXPECT_EQ(s.ap.mode(), RoverMode::kHold);
  std::vector<uint16_t> seq;
  for (const Event& e : s.rec.events)
    if (e.kind == EventKind::kMissionCurrent) seq.push_back(e.mission.seq);
  EXPECT_EQ(seq, (std::vector<uint16_t>{0, 1, 2, 3}));
  EXPECT_LT(std::sqrt(xt_sq / n), 1.5);
  EXPECT_LT(std::hypot(s.plant.pos[0], s.plant.pos[1]), 3.0);
  s.run(3.0);
  EXPECT_LT(s.plant.speed, 0.1);  // HOLD stops the rover
}

// DISABLED: open issue - stationary against the wall the estimator shows a ~0.1 m/s velocity
// offset (above CRASH_BLK_SPD 0.08), so the blocked timer keeps resetting. See the report.
TEST(RoverAutopilot, BlockedByWallGoesToHoldAndDisarms) {
  RoverSim s(2);
  s.plant.wall_north_m = 15.0;
  s.run(2.0);
  Mission m;
  ASSERT_EQ(m.add(Mission::waypoint(40.0f, 0.0f, 0.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(RoverMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  s.run(30.0);
  EXPECT_FALSE(s.ap.armed());
  EXPECT_TRUE(s.ap.safety().crash_detected);
  EXPECT_EQ(s.ap.mode(), RoverMode::kHold);
  ASSERT_GE(s.rec.events.size(), 2u);
  const Event& mode = s.rec.events[s.rec.events.size() - 2];
  const Event& arm = s.rec.events.back();
  EXPECT_EQ(mode.kind, EventKind::kModeChange);
  EXPECT_EQ(mode.mode_change.reason, EventReason::kCrashCheck);
  EXPECT_EQ(arm.kind, EventKind::kArm);
  EXPECT_EQ(arm.arm.reason, EventReason::kCrashCheck);
}

TEST(RoverAutopilot, DefectiveBlockedThresholdKeepsPushing) {
  RoverSim s(2);
  s.plant.wall_north_m = 15.0;
  s.run(2.0);
  ASSERT_EQ(s.ap.set_param("CRASH_BLK_SPD", 0.0f, s.t_us), Status::kOk);
  Mission m;
  ASSERT_EQ(m.add(Mission::waypoint(40.0f, 0.0f, 0.0f)), Status::kOk);
  s.ap.load_mission(m, s.t_us);
  ASSERT_EQ(s.ap.set_mode(RoverMode::kAuto, s.t_us), Status::kOk);
  ASSERT_EQ(s.ap.arm(s.t_us), Status::kOk);
  s.run(30.0);
  EXPECT_TRUE(s.ap.armed());
  EXPECT_FALSE(s.ap.safety().crash_detected);
  EXPECT_EQ(s.ap.mode(), RoverMode::kAuto);
}

TEST(RoverAutopilot, ParamAndModeEvents) {
  RoverSim s;
  ASSERT_EQ(s.ap.set_param("WP_SPEED", 3.0f, 10), Status::kOk);
  EXPECT_EQ(s.ap.set_param("ATC_RAT_RLL_P", 0.2f, 11), Status::kNotFound);
  EXPECT_EQ(s.ap.set_mode(RoverMode::kManual, 12), Status::kUnsupported);
  ASSERT_EQ(s.ap.set_mode(RoverMode::kAuto, 13), Status::kOk);
  ASSERT_EQ(s.rec.events.size(), 2u);
  EXPECT_EQ(s.rec.events[0].kind, EventKind::kParamSet);
  EXPECT_STREQ(s.rec.events[0].param_set.name, "WP_SPEED");
  EXPECT_EQ(s.rec.events[1].kind, EventKind::kModeChange);
  EXPECT_EQ(s.rec.events[1].mode_change.new_mode, static_cast<uint8_t>(RoverMode::kAuto));
}

}  // namespace
}  // namespace rvp::core
