// accident.json (host_tools/replay/log_replay_input): the investigator's record of the genuine
// accident. What `rvplayer fly` writes is read back; a malformed value is an error naming the
// file, the line and the key, never a silent default.
#include <gtest/gtest.h>

#include <string>

#include "host_tools/replay/log_replay_input.hpp"

namespace rvp::replay {
namespace {

const char* kFlown = R"({
  "scenario": "p01_quad_square_vel_p",
  "accident": true,
  "kind": "oscillation",
  "t_s": 23.4000,
  "pos_ned_m": [30.145, 22.019, -9.984],
  "final_pos_ned_m": [1, 2, 3]
})";

std::string error_of(const std::string& text) {
  AccidentSpec s;
  try {
    parse_accident_json(text, "site/accident.json", &s);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(AccidentJson, ReadsWhatFlyWrites) {
  AccidentSpec s;
  parse_accident_json(kFlown, "a.json", &s);
  ASSERT_TRUE(s.recorded_happened.has_value());
  EXPECT_TRUE(*s.recorded_happened);
  EXPECT_EQ(s.recorded_kind, "oscillation");
  EXPECT_DOUBLE_EQ(s.recorded_t_s, 23.4);
  ASSERT_TRUE(s.genuine_pos_ned_m.has_value());
  EXPECT_DOUBLE_EQ((*s.genuine_pos_ned_m)[0], 30.145);
  EXPECT_DOUBLE_EQ((*s.genuine_pos_ned_m)[2], -9.984);
}

TEST(AccidentJson, NoAccidentLeavesTheRestUnset) {
  AccidentSpec s;
  parse_accident_json(R"({"accident": false, "kind": "none", "flown_s": 50.0})", "a.json", &s);
  ASSERT_TRUE(s.recorded_happened.has_value());
  EXPECT_FALSE(*s.recorded_happened);
  EXPECT_EQ(s.recorded_kind, "");
  EXPECT_FALSE(s.genuine_pos_ned_m.has_value());
}

TEST(AccidentJson, MalformedValuesNameFileLineAndKey) {
  std::string e = error_of("{\n  \"accident\": true,\n  \"t_s\": 1e999\n}");
  EXPECT_NE(e.find("site/accident.json:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("\"t_s\""), std::string::npos) << e;
  e = error_of("{\"t_s\": -}");
  EXPECT_NE(e.find("finite number"), std::string::npos) << e;
  e = error_of("{\"t_s\": 1.5.2}");
  EXPECT_NE(e.find("'1.5.2'"), std::string::npos) << e;
  e = error_of("{\n\n\"accident\": yes}");
  EXPECT_NE(e.find(":3: \"accident\": expected true or false"), std::string::npos) << e;
  // A time the replay could not turn into microseconds since boot (undefined for a negative or
  // huge double) is refused, not replayed.
  e = error_of("{\n\"accident\": true, \"kind\": \"oscillation\",\n\"t_s\": 1e30}");
  EXPECT_NE(e.find(":3: \"t_s\": expected seconds since boot, 0 to 10000000, found '1e30'"), std::string::npos) << e;
  e = error_of("{\"t_s\": -0.5}");
  EXPECT_NE(e.find("expected seconds since boot"), std::string::npos) << e;
  e = error_of("{\"pos_ned_m\": [1, 2]}");
  EXPECT_NE(e.find("\"pos_ned_m\": expected [north, east, down]"), std::string::npos) << e;
}

// A damaged or hostile file's long runs are read in one pass: std::regex, which read the file
// before, recursed per character and a 50 KB token overflowed the stack (8 KB under ASan; the
// fuzz target reads at most 4 KiB, so it never saw this). The error quotes a token's start only.
TEST(AccidentJson, LongTokensAndRunsOfSpaceAreReadWithoutRecursion) {
  const std::string run(200000, '1');
  std::string e = error_of("{\"t_s\": " + run + "}");
  EXPECT_NE(e.find("\"t_s\": expected a finite number, found '1111"), std::string::npos) << e.substr(0, 200);
  EXPECT_NE(e.find("(200000 characters)"), std::string::npos) << e.substr(0, 200);
  EXPECT_LT(e.size(), 200u);
  e = error_of("{\"accident\": " + std::string(200000, 'x') + "}");
  EXPECT_NE(e.find("\"accident\": expected true or false"), std::string::npos) << e.substr(0, 200);
  AccidentSpec s;
  const std::string space(200000, ' ');
  parse_accident_json("{\"accident\": true, \"kind\":" + space + "\"" + std::string(200000, 'k') + "\", \"pos_ned_m\": [" + space + "1," +
                          space + "2 ,3" + space + "], \"t_s\":" + space + "4.5}",
                      "a.json", &s);
  EXPECT_EQ(s.recorded_kind.size(), 200000u);
  ASSERT_TRUE(s.genuine_pos_ned_m.has_value());
  EXPECT_EQ((*s.genuine_pos_ned_m)[1], 2.0);
  EXPECT_EQ((*s.genuine_pos_ned_m)[2], 3.0);
  EXPECT_EQ(s.recorded_t_s, 4.5);
}

// A file that would leave the record silently unset is refused, naming the file: one cut short
// (keys after the cut would just be "absent"), one that never says whether the accident happened
// (another JSON file), and a directory (which reads as empty).
TEST(AccidentJson, TruncatedOrForeignFilesAreRefused) {
  const std::string whole = kFlown;
  std::string e = error_of(whole.substr(0, 60));
  EXPECT_NE(e.find("site/accident.json: not a complete JSON object"), std::string::npos) << e;
  e = error_of(R"({"scenario": "quad_square", "flown_s": 75.0})");
  EXPECT_NE(e.find("site/accident.json: no \"accident\" key"), std::string::npos) << e;
  EXPECT_NE(error_of("").find("not a complete JSON object"), std::string::npos);
  AccidentSpec s;
  try {
    read_accident_json("/tmp", &s);
    ADD_FAILURE() << "a directory was read as an accident.json";
  } catch (const std::runtime_error& x) {
    EXPECT_NE(std::string(x.what()).find("/tmp: is a directory"), std::string::npos) << x.what();
  }
}

TEST(AccidentJson, RecordsTheVehicleTheFlightWasFlownWith) {
  AccidentSpec s;
  parse_accident_json(R"({"vehicle": "rover", "accident": false})", "a.json", &s);
  EXPECT_EQ(s.recorded_vehicle, "rover");
}

}  // namespace
}  // namespace rvp::replay
