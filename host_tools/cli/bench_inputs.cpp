#include "host_tools/cli/bench_inputs.hpp"

#include <filesystem>
#include <stdexcept>

#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/model_file.hpp"

namespace rvp::cli {
namespace {

const char* vehicle_name(bool quad) { return quad ? "quad" : "rover"; }

bool is_quad(const rvp::core::LoggerModel& m) { return m.vehicle == rvp::core::pb::VehicleType::kQuad; }

}  // namespace

std::string default_scenario_dir() {
#ifdef RVP_SOURCE_SCENARIO_DIR
  std::error_code ec;
  if (std::filesystem::is_directory(RVP_SOURCE_SCENARIO_DIR, ec)) return RVP_SOURCE_SCENARIO_DIR;
#endif
  return "scenarios";
}

rvp::proto::Scenario load_builtin_scenario(const std::string& dir, const std::string& name, const std::string& option) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw std::runtime_error("scenario directory '" + dir + "' not found (" + option + " DIR names another)");
  }
  const std::string path = dir + "/" + name;
  if (!std::filesystem::exists(path, ec)) {
    throw std::runtime_error("scenario directory '" + dir + "' holds no " + name + " (" + option +
                             " DIR names another)");
  }
  return rvp::fieldsim::load_scenario_file(path);
}

rvp::core::LoggerModel load_model_for(const std::string& option, const std::string& path, bool quad) {
  const rvp::core::LoggerModel m = rvp::logfile::load_model_file(path);
  if (is_quad(m) != quad) {
    throw std::runtime_error(option + " " + path + " is a " + vehicle_name(is_quad(m)) + " model, expected a " +
                             vehicle_name(quad) + " model");
  }
  return m;
}

void check_model_flies(const rvp::core::LoggerModel& model, const std::string& model_path,
                       const rvp::proto::Scenario& sc, const std::string& scenario_path) {
  const bool sc_quad = sc.vehicle() == rvp::proto::VEHICLE_QUAD;
  if (is_quad(model) == sc_quad) return;
  throw std::runtime_error(model_path + " is a " + vehicle_name(is_quad(model)) + " model, the scenario " + scenario_path +
                           " flies a " + vehicle_name(sc_quad));
}

}  // namespace rvp::cli
