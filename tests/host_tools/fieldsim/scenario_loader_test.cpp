#include "host_tools/fieldsim/scenario_loader.hpp"

#include <filesystem>

#include <gtest/gtest.h>

namespace rvp::fieldsim {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scenario_text(text, "bad.txtpb");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

constexpr const char* kGood = R"(name: "ok"
vehicle: VEHICLE_QUAD
duration_s: 10
mission { waypoint { north_m: 5 alt_m: 5 } }
)";

TEST(ScenarioLoader, GoodTextParses) {
  const rvp::proto::Scenario s = parse_scenario_text(kGood, "good.txtpb");
  EXPECT_EQ(s.mission().waypoint_size(), 1);
}

TEST(ScenarioLoader, UnknownFieldNamesFileLineAndField) {
  const std::string e = error_of("name: \"x\"\nvehicle: VEHICLE_QUAD\nduraton_s: 10\n");
  EXPECT_NE(e.find("bad.txtpb:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("duraton_s"), std::string::npos) << e;
}

TEST(ScenarioLoader, WrongValueTypeNamesLine) {
  const std::string e = error_of(std::string(kGood) + "seed: \"abc\"\n");
  EXPECT_NE(e.find("bad.txtpb:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("seed"), std::string::npos) << e;
}

TEST(ScenarioLoader, SemanticErrorsNameTheFieldPath) {
  const std::string e = error_of(std::string(kGood) +
                                 "event { t_s: 1 short_spoof { sensor: SENSOR_GPS offset: [1] duration_s: 0.2 } }\n");
  EXPECT_NE(e.find("event[0].short_spoof.offset"), std::string::npos) << e;
  const std::string e2 = error_of("vehicle: VEHICLE_QUAD\nduration_s: 10\n");
  EXPECT_NE(e2.find("mission.waypoint"), std::string::npos) << e2;
  const std::string e3 = error_of(std::string(kGood) + "event { t_s: 1 attack: ATTACK_PARAM_TAMPERING param_set { name: \"X\" value: 1 } }\n");
  EXPECT_NE(e3.find("event[0].malicious"), std::string::npos) << e3;
}

// A value the checks refuse is placed where the user wrote it (file:line:column), not only named
// by its path; one the parser refuses is placed at the value, not at the next token.
TEST(ScenarioLoader, RefusedValuesAreLocatedWhereTheyWereWritten) {
  std::string e = error_of("name: \"x\"\nvehicle: VEHICLE_QUAD\nduration_s: -5\nmission { waypoint { alt_m: 5 } }\n");
  EXPECT_NE(e.find("bad.txtpb:3:1: field 'duration_s': must be in (0, 86400]"), std::string::npos) << e;
  e = error_of("vehicle: VEHICLE_QUAD\nduration_s: 10\nmission {\n  waypoint { alt_m: 5 }\n  waypoint { north_m: 3e7 alt_m: 5 }\n}\n");
  EXPECT_NE(e.find("bad.txtpb:5:14: field 'mission.waypoint[1].north_m': more than 50 km from home"), std::string::npos)
      << e;
  e = error_of("name: \"x\"\nvehicle: VEHICLE_BOAT\n\n\n\nduration_s: 5\n");
  EXPECT_NE(e.find("bad.txtpb:2:10: field 'vehicle'"), std::string::npos) << e;
  // A field left at its default has no place in the text: the path alone.
  e = error_of("name: \"x\"\nduration_s: 5\nmission { waypoint { alt_m: 5 } }\n");
  EXPECT_NE(e.find("bad.txtpb: field 'vehicle'"), std::string::npos) << e;
}

TEST(ScenarioLoader, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RVP_SCENARIO_DIR)) {
    if (entry.path().extension() != ".txtpb") continue;
    EXPECT_NO_THROW(load_scenario_file(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 14);
}

}  // namespace
}  // namespace rvp::fieldsim
