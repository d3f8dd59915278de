#include "profile_flights.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "host_tools/fieldsim/flight_recorder.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::sysid::test {

namespace {

struct ScratchDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("rvp_sysid_" + std::to_string(::getpid()));
  ScratchDir() { std::filesystem::create_directories(path); }
  ~ScratchDir() {
    std::error_code ignored;  // cleanup at exit: nothing useful to do if it fails
    std::filesystem::remove_all(path, ignored);
  }
};

}  // namespace

std::string scratch_dir() {
  static const ScratchDir dir;
  return dir.path.string();
}

std::string profile_dir(const std::string& scenario, uint64_t seed, double duration_s) {
  static std::map<std::string, std::string> cache;
  const std::string key = scenario + "/" + std::to_string(seed) + "/" + std::to_string(duration_s);
  const auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scratch_dir()) / (scenario + "_s" + std::to_string(seed));
  rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/profile/" + scenario + ".txtpb");
  sc.set_duration_s(duration_s);
  rvp::fieldsim::FlyOptions opt;
  opt.seed = seed;
  opt.profile_trace = true;
  rvp::fieldsim::fly_to_directory(sc, opt, dir.string());
  cache[key] = dir.string();
  return dir.string();
}

std::vector<TruthRow> read_truth(const std::string& dir) {
  std::ifstream f(dir + "/truth.csv");
  if (!f) throw std::runtime_error(dir + "/truth.csv: cannot open");
  std::string line;
  std::getline(f, line);
  std::vector<TruthRow> rows;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    // Columns: truth_trace_writer.hpp.
    TruthRow r{};
    for (int i = 0; i < 3; ++i) {
      r.vel_ned[i] = v[static_cast<size_t>(4 + i)];
      r.euler[i] = v[static_cast<size_t>(7 + i)];
      r.wind_ned[i] = v[static_cast<size_t>(17 + i)];
    }
    for (int i = 0; i < 4; ++i) r.motor[i] = v[static_cast<size_t>(13 + i)];
    r.battery_v = v[20];
    rows.push_back(r);
  }
  return rows;
}

}  // namespace rvp::sysid::test
