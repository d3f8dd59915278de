// A log is replayed only with a model of its own vehicle type, and the refusal names both, so the
// engineer who passed the quad's model for a rover's card sees which file is which.
#include "host_tools/replay/log_replay_input.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace rvp::replay {
namespace {

rvp::logfile::LogFile boot_only_log(rvp::proto::VehicleType vehicle) {
  rvp::logfile::LogFile log;
  log.path = "card/rover.rvlog";
  log.boot.set_vehicle(vehicle);
  log.boot.set_loop_rate_hz(50);
  log.boot.set_state_rate_hz(2.0f);
  return log;
}

rvp::core::LoggerModel model_of(rvp::core::pb::VehicleType vehicle, const char* id) {
  rvp::core::LoggerModel m{};
  m.vehicle = vehicle;
  EXPECT_EQ(m.model_id.assign(id), rvp::Status::kOk);
  return m;
}

std::string refusal(const rvp::logfile::LogFile& log, const rvp::core::LoggerModel& m) {
  try {
    (void)replay_input_from_log(log, m);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LogReplayInput, AModelOfAnotherVehicleTypeIsRefusedNamingBoth) {
  const std::string why = refusal(boot_only_log(rvp::proto::VEHICLE_ROVER),
                                  model_of(rvp::core::pb::VehicleType::kQuad, "quad-1234"));
  EXPECT_NE(why.find("card/rover.rvlog"), std::string::npos) << why;
  EXPECT_NE(why.find("rover log"), std::string::npos) << why;
  EXPECT_NE(why.find("quad-1234"), std::string::npos) << why;
  EXPECT_NE(why.find("for a quad"), std::string::npos) << why;
}

TEST(LogReplayInput, AModelOfTheLogsVehicleTypeIsTaken) {
  const ReplayInput in = replay_input_from_log(boot_only_log(rvp::proto::VEHICLE_ROVER),
                                               model_of(rvp::core::pb::VehicleType::kRover, "rover-1"));
  EXPECT_FALSE(in.quad());
  EXPECT_EQ(in.model.model_id, "rover-1");
}

}  // namespace
}  // namespace rvp::replay
