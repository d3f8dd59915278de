// A corrupt, truncated, foreign or too-short profile gives a clear error naming file, line and
// what was expected; nothing is identified from it.
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "host_tools/sysid/identification.hpp"
#include "host_tools/sysid/profile_trace.hpp"
#include "profile_flights.hpp"

namespace rvp::sysid {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string write_temp(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::path(test::scratch_dir()) / ("err_" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p.string();
}

std::string error_of(const std::string& path) {
  try {
    (void)read_profile_trace(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

const std::string& good_trace() {
  static const std::string bytes = slurp(test::profile_dir("profile_rover_steps", 7, 12.0) + "/profile.csv");
  return bytes;
}

// Byte offset of the start of line `n` (1-based).
size_t line_start(const std::string& s, int n) {
  size_t pos = 0;
  for (int i = 1; i < n; ++i) pos = s.find('\n', pos) + 1;
  return pos;
}

TEST(ProfileTraceErrors, GoodTraceReadsBack) {
  const ProfileTrace t = read_profile_trace(write_temp("good.csv", good_trace()));
  EXPECT_EQ(t.vehicle, rvp::proto::VEHICLE_ROVER);
  EXPECT_EQ(t.rate_hz, 50U);
  EXPECT_EQ(t.seed, 7U);
  EXPECT_EQ(t.samples.size(), 600U);
}

TEST(ProfileTraceErrors, CorruptNumberNamesFileLineAndColumn) {
  std::string s = good_trace();
  const size_t p = line_start(s, 40);
  const size_t comma = s.find(',', p);
  s.replace(comma + 1, 3, "x#y");
  const std::string path = write_temp("corrupt.csv", s);
  const std::string e = error_of(path);
  EXPECT_NE(e.find(path + ":40: column 2: expected a number"), std::string::npos) << e;
}

TEST(ProfileTraceErrors, TruncatedRowIsReported) {
  const std::string s = good_trace();
  const std::string cut = s.substr(0, line_start(s, 100) + 30);  // mid-row, no newline
  const std::string e = error_of(write_temp("truncated.csv", cut));
  EXPECT_NE(e.find(":100: expected 24 comma-separated fields"), std::string::npos) << e;
}

TEST(ProfileTraceErrors, MissingRowsBreakTheTickSequence) {
  std::string s = good_trace();
  s.erase(line_start(s, 50), line_start(s, 52) - line_start(s, 50));
  const std::string e = error_of(write_temp("gap.csv", s));
  EXPECT_NE(e.find(":50: t_us"), std::string::npos) << e;
  EXPECT_NE(e.find("expected one tick of 20000 us"), std::string::npos) << e;
}

TEST(ProfileTraceErrors, NotAProfileTraceIsNamed) {
  const std::string e = error_of(write_temp("truth.csv", "t_s,pos_n_m\n0,0\n"));
  EXPECT_NE(e.find(":1: expected the header '# rvp_profile_trace"), std::string::npos) << e;
  const std::string missing = error_of("/nonexistent/profile.csv");
  EXPECT_NE(missing.find("/nonexistent/profile.csv: no such file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("--profile-trace"), std::string::npos) << missing;
}

TEST(ProfileTraceErrors, TooShortProfileIsRefused) {
  std::string s = good_trace();
  s = s.substr(0, line_start(s, 200));  // ~4 s of driving, mostly before the start
  const ProfileTrace t = read_profile_trace(write_temp("short.csv", s));
  const std::vector<FitTrace> fit = {{&t, measure_derivative(t)}};
  try {
    (void)identify(rvp::proto::VEHICLE_ROVER, fit, nullptr);
    FAIL() << "identified from a 4 s profile";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("profile too short"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rvp::sysid
