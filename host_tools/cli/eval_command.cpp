// rvplayer eval: benchmarks and long evaluations (not tests). Sub-benchmarks:
//   sim-speed  quad at 400 Hz: simulated seconds per wall-clock second on one core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::cli {
namespace {

// A 400 Hz quad flying the square mission in light turbulence, 120 s: the default workload.
constexpr const char* kSpeedScenario = R"(
name: "sim_speed_square"
vehicle: VEHICLE_QUAD
seed: 7
duration_s: 120
mission {
  takeoff_alt_m: 10
  waypoint { north_m: 30 east_m: 0 alt_m: 10 }
  waypoint { north_m: 30 east_m: 30 alt_m: 10 }
  waypoint { north_m: 0 east_m: 30 alt_m: 10 }
  waypoint { north_m: 0 east_m: 0 alt_m: 10 }
}
environment { wind_speed_mps: 3 wind_dir_deg: 45 turbulence { intensity_mps: 0.5 } }
accident { crash: true }
)";

void eval_help(std::ostream& out) {
  out << "usage: rvplayer eval sim-speed [--runs N] [--scenario FILE]\n\n"
         "Benchmarks (not tests; timings depend on the machine).\n"
         "  sim-speed   flies a 400 Hz quad scenario (default: built-in 120 s square mission in light\n"
         "              wind) N times (default 5) on one core without writing outputs, and reports\n"
         "              simulated seconds per wall-clock second for each run and the median.\n"
         "              Goal: >= 1000x real time.\n\n"
         "example: rvplayer eval sim-speed --runs 7\n";
}

int eval_run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"missing benchmark name (sim-speed)"};
  if (args[0] != "sim-speed") throw UsageError{"unknown benchmark '" + args[0] + "' (known: sim-speed)"};
  int runs = 5;
  std::string file;
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    if (args[i] == "--runs") runs = std::max(1, parse_int("--runs", value()));
    else if (args[i] == "--scenario") file = value();
    else throw UsageError{"unknown option '" + args[i] + "'"};
  }
  const rvp::proto::Scenario sc = file.empty()
                                      ? rvp::fieldsim::parse_scenario_text(kSpeedScenario, "<built-in sim-speed>")
                                      : rvp::fieldsim::load_scenario_file(file);
  std::vector<double> ratios;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const rvp::fieldsim::FlightResult r = rvp::fieldsim::fly(sc, rvp::fieldsim::FlyOptions{});
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ratio = r.flown_s / wall;
    ratios.push_back(ratio);
    std::printf("run %d: %.1f simulated s in %.3f wall s = %.0fx real time%s\n", i + 1, r.flown_s, wall,
                ratio, r.accident.happened ? " (ended by accident)" : "");
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("sim-speed median: %.0fx real time (%s, %.0f Hz, %d runs)\n", ratios[ratios.size() / 2],
              sc.name().c_str(), sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400.0 : 50.0, runs);
  return kExitOk;
}

}  // namespace

const Command& eval_command() {
  static const Command c{"eval", "benchmarks: sim-speed (simulated s per wall s)", eval_help, eval_run};
  return c;
}

}  // namespace rvp::cli
