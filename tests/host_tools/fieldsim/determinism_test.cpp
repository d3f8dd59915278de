// Acceptance (issue 3): the same scenario and seed give byte-identical outputs; a different seed
// changes them; a bad scenario gives an error and writes nothing (CLI path: fly_command).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "host_tools/fieldsim/flight_recorder.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::fieldsim {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

TEST(Determinism, SameScenarioAndSeedGiveByteIdenticalOutputs) {
  namespace fs = std::filesystem;
  const fs::path base = fs::temp_directory_path() / ("rvp_fieldsim_det_" + std::to_string(::getpid()));
  rvp::proto::Scenario s = load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/attack_short_spoofing.txtpb");
  s.mutable_environment()->set_wind_speed_mps(5.0);
  s.mutable_environment()->mutable_turbulence()->set_intensity_mps(1.0);
  s.set_duration_s(25.0);
  fly_to_directory(s, FlyOptions{}, (base / "a").string());
  fly_to_directory(s, FlyOptions{}, (base / "b").string());
  FlyOptions other;
  other.seed = s.seed() + 1;
  fly_to_directory(s, other, (base / "c").string());
  for (const char* f : {"truth.csv", "events.csv", "accident.json", "sensors.bin"}) {
    const std::string a = slurp(base / "a" / f);
    EXPECT_GT(a.size(), 100U) << f;
    EXPECT_EQ(a, slurp(base / "b" / f)) << f;
  }
  EXPECT_NE(slurp(base / "a" / "truth.csv"), slurp(base / "c" / "truth.csv"));
  EXPECT_NE(slurp(base / "a" / "sensors.bin"), slurp(base / "c" / "sensors.bin"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace rvp::fieldsim
