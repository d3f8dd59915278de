// rvplayer eval: benchmarks and long evaluations (not tests). Sub-benchmarks:
//   sim-speed  quad at 400 Hz: simulated seconds per second of this thread's CPU time (one core),
//              with the wall-clock ratio alongside (on a loaded machine wall time includes waiting
//              for a core, which says nothing about the simulator).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"
#include "host_tools/cli/attack_eval.hpp"
#include "host_tools/cli/bench_inputs.hpp"
#include "host_tools/cli/log_size_bench.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::cli {

bool is_replay_benchmark(const std::string& name);  // replay_bench.cpp
void replay_benchmark_help(std::ostream& out);
int run_replay_benchmark(const std::vector<std::string>& args);

namespace {

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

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
         "              wind) N >= 1 times (default 5) on one core without writing outputs, and reports\n"
         "              simulated seconds per CPU second (and per wall second) for each run, medians.\n"
         "              Goal: >= 1000x real time.\n\n"
         "example: rvplayer eval sim-speed --runs 7\n\n";
  out << "usage: rvplayer eval log-size --model FILE [--runs N] [--wind MPS]... [--raw-with state|disturbance|both]\n"
         "                              [--verbose] [--pred-err] [--oracle-state] SCENARIO...\n"
         "  log-size    bytes per flight-hour of the on-board log and reduction vs naive full-rate\n"
         "              logging (median of N >= 1 seeds, default 3), bytes per record kind, alpha\n"
         "              histogram (--verbose), the state that drives alpha (--pred-err). --wind MPS\n"
         "              (>= 0, repeatable) overrides the scenarios' wind; the model must be of the\n"
         "              scenarios' vehicle. Same as `rvplayer log size-bench`.\n"
         "              --oracle-state hands the logger the simulator's ground-truth state instead of\n"
         "              the estimate (the autopilot still flies on its estimate): a bound showing how\n"
         "              much of the sample rate is the model's own error, with no estimator noise.\n\n";
  out << "usage: rvplayer eval attacks --quad-model FILE --rover-model FILE [--suite DIR]\n"
         "  attacks     the attack suite flown and diagnosed: Table VIII per kind (TP/FP/FN, start-time\n"
         "              error, replays, wall time); --quad-model and --rover-model are identified\n"
         "              models of those vehicles; --suite DIR holds the cases (*.txtpb; default:\n"
         "              " << default_scenario_dir() << "/attacks)\n\n";
  replay_benchmark_help(out);
}

// Every benchmark `rvplayer eval` runs, for the messages that name them.
constexpr const char* kBenchmarks =
    "sim-speed, log-size, attacks, replay-accuracy, replay-fidelity, replay-speed";

int eval_run(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{std::string("missing benchmark name (one of: ") + kBenchmarks + ")"};
  if (is_replay_benchmark(args[0])) return run_replay_benchmark(args);
  if (args[0] == "attacks") return run_attack_eval(args);
  if (args[0] == "log-size") return run_log_size_bench(std::vector<std::string>(args.begin() + 1, args.end()));
  if (args[0] != "sim-speed") throw UsageError{"unknown benchmark '" + args[0] + "' (known: " + kBenchmarks + ")"};
  int runs = 5;
  std::string file;
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    if (args[i] == "--runs") runs = parse_int_at_least("--runs", value(), 1);
    else if (args[i] == "--scenario") file = value();
    else throw UsageError{"unknown option '" + args[i] + "'"};
  }
  const rvp::proto::Scenario sc = file.empty()
                                      ? rvp::fieldsim::parse_scenario_text(kSpeedScenario, "<built-in sim-speed>")
                                      : rvp::fieldsim::load_scenario_file(file);
  std::vector<double> ratios, wall_ratios;
  for (int i = 0; i < runs; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_s();
    const rvp::fieldsim::FlightResult r = rvp::fieldsim::fly(sc, rvp::fieldsim::FlyOptions{});
    const double cpu = thread_cpu_s() - c0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ratios.push_back(r.flown_s / cpu);
    wall_ratios.push_back(r.flown_s / wall);
    std::printf("run %d: %.1f simulated s in %.3f CPU s = %.0fx real time (wall %.3f s = %.0fx)%s\n", i + 1,
                r.flown_s, cpu, r.flown_s / cpu, wall, r.flown_s / wall,
                r.accident.happened ? " (ended by accident)" : "");
  }
  std::sort(ratios.begin(), ratios.end());
  std::sort(wall_ratios.begin(), wall_ratios.end());
  std::printf("sim-speed median: %.0fx real time on one core (CPU time; wall-clock median %.0fx) (%s, %.0f Hz, %d runs)\n",
              ratios[ratios.size() / 2], wall_ratios[wall_ratios.size() / 2], sc.name().c_str(),
              sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400.0 : 50.0, runs);
  return kExitOk;
}

}  // namespace

const Command& eval_command() {
  static const Command c{"eval", "benchmarks: sim-speed, log-size, attacks (Table VIII), replay-accuracy, -fidelity, -speed", eval_help, eval_run};
  return c;
}

}  // namespace rvp::cli
