// Acceptance (issue 3): with default gains, in calm air, the quad flies each of the four missions
// with cross-track RMS < 1 m and no crash; it stays uncrashed in wind up to 22 mph.
#include <gtest/gtest.h>

#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::fieldsim {
namespace {

rvp::proto::Scenario load(const std::string& name) {
  return load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/" + name + ".txtpb");
}

class QuadMission : public ::testing::TestWithParam<const char*> {};

TEST_P(QuadMission, CalmAirTracksThePathWithoutCrashing) {
  const FlightResult r = fly(load(GetParam()), FlyOptions{});
  EXPECT_FALSE(r.accident.happened) << r.accident.kind << " at " << r.accident.t_s;
  EXPECT_TRUE(r.mission_complete);
  EXPECT_GT(r.crosstrack_samples, 1000U);
  EXPECT_LT(r.crosstrack_rms_m, 1.0);
}

INSTANTIATE_TEST_SUITE_P(FourMissions, QuadMission,
                         ::testing::Values("quad_straight", "quad_square", "quad_zigzag", "quad_star"));

TEST(QuadMission, Survives22MphWindFromSeveralDirections) {
  for (double dir : {0.0, 135.0, 250.0}) {
    rvp::proto::Scenario s = load("quad_square");
    s.mutable_environment()->set_wind_speed_mps(9.8);  // 22 mph
    s.mutable_environment()->set_wind_dir_deg(dir);
    s.mutable_environment()->mutable_turbulence()->set_intensity_mps(1.0);
    const FlightResult r = fly(s, FlyOptions{});
    EXPECT_FALSE(r.accident.happened) << "wind from " << dir << ": " << r.accident.kind;
    EXPECT_TRUE(r.mission_complete) << "wind from " << dir;
  }
}

TEST(RoverMission, CalmAirDrivesEachMissionWithoutCrashing) {
  for (const char* name : {"rover_straight", "rover_square", "rover_zigzag", "rover_star"}) {
    const FlightResult r = fly(load(name), FlyOptions{});
    EXPECT_FALSE(r.accident.happened) << name;
    EXPECT_TRUE(r.mission_complete) << name;
  }
}

}  // namespace
}  // namespace rvp::fieldsim
