// rvplayer eval replay-accuracy | replay-fidelity | replay-speed: the replayer's benchmarks
// (issue 6; paper §V-B "Replay Accuracy", Fig. 11 "Fidelity of What-if Analysis").
// Every flight is flown in the field simulator with the vehicle's own on-board logger riding
// along (replay::record_flight); the replay sees only the log, the ground truth is for scoring.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "host_tools/cli/bench_inputs.hpp"
#include "host_tools/cli/command.hpp"
#include "host_tools/forensics/parallel_for.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/replay/recorded_flight.hpp"
#include "host_tools/replay/replay_executor.hpp"
#include "host_tools/replay/replayer.hpp"
#include "host_tools/replay/trace_error.hpp"

namespace rvp::cli {
namespace {

using rvp::replay::RecordedFlight;
using rvp::replay::ReplayPolicy;
using rvp::replay::TraceError;

struct BenchArgs {
  std::string quad_model, rover_model, scenario_dir = default_scenario_dir();
  std::vector<double> winds = {4.0, 9.0, 20.0};
  unsigned threads = 0;  // 0 = hardware concurrency (the default; --threads itself needs >= 1)
  int runs = 5;
  int sync_every = 1;  // 0 = no state synchronisation
};

BenchArgs parse_bench_args(const std::vector<std::string>& args) {
  BenchArgs b;
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    const std::string& a = args[i];
    if (a == "--quad-model") b.quad_model = value();
    else if (a == "--rover-model") b.rover_model = value();
    else if (a == "--scenarios") b.scenario_dir = value();
    else if (a == "--threads") b.threads = static_cast<unsigned>(parse_int_at_least(a, value(), 1));
    else if (a == "--runs") b.runs = parse_int_at_least(a, value(), 1);
    else if (a == "--sync-every") b.sync_every = parse_int(a, value());
    else if (a == "--winds") {
      b.winds.clear();
      std::string s = value();
      size_t p = 0;
      while (p <= s.size()) {
        const size_t q = std::min(s.find(',', p), s.size());
        b.winds.push_back(parse_wind_mps("--winds", s.substr(p, q - p)));
        p = q + 1;
      }
    } else throw UsageError{"unknown option '" + a + "'"};
  }
  return b;
}

// Error vs `reference` (the truth, or the vehicle's full-rate estimate) from arming (the
// mission) to the end of the replayed trace.
TraceError error_vs(const rvp::replay::ReplayOutcome& o, const std::vector<rvp::replay::StateSample>& reference) {
  uint64_t t_arm = 0;
  for (const rvp::replay::ReplaySample& s : o.trace) {
    if (s.armed) {
      t_arm = s.t_us;
      break;
    }
  }
  return rvp::replay::trace_error(o.trace, reference, t_arm, o.trace.empty() ? 0 : o.trace.back().t_us);
}

void print_error(const char* label, const TraceError& e) {
  std::printf(" %s %6.3f %6.3f %6.2f %6.2f |", label, e.mean_pos_m, e.max_pos_m, e.mean_att_deg, e.max_att_deg);
}

int replay_accuracy(const BenchArgs& b) {
  if (b.quad_model.empty() || b.rover_model.empty()) throw UsageError{"replay-accuracy needs --quad-model and --rover-model"};
  const rvp::core::LoggerModel qm = load_model_for("--quad-model", b.quad_model, true);
  const rvp::core::LoggerModel rm = load_model_for("--rover-model", b.rover_model, false);
  struct Row {
    std::string vehicle, mission;
    double wind;
    rvp::proto::Scenario scenario;
    TraceError vanilla, baseline, baseline_corr, floor;
    TraceError vanilla_est, baseline_est;  // vs the full-rate on-board estimate (paper §V-B)
    bool ok = false;
  };
  std::vector<Row> rows;
  for (const char* v : {"quad", "rover"}) {
    for (const char* m : {"square", "star", "straight", "zigzag"}) {
      // Read here, before any flight, so a missing or wrong file stops the run at once.
      const std::string name = std::string(v) + "_" + m + ".txtpb";
      const rvp::proto::Scenario sc = load_builtin_scenario(b.scenario_dir, name, "--scenarios");
      const bool quad = std::string(v) == "quad";
      check_model_flies(quad ? qm : rm, quad ? b.quad_model : b.rover_model, sc, b.scenario_dir + "/" + name);
      for (double w : b.winds) rows.push_back(Row{v, m, w, sc, {}, {}, {}, {}, {}, {}, false});
    }
  }
  rvp::forensics::parallel_for(rows.size(), b.threads, [&](size_t i) {
    Row& r = rows[i];
    rvp::proto::Scenario sc = r.scenario;
    sc.mutable_environment()->set_wind_speed_mps(r.wind);  // SIM_WIND_SPD
    if (!(std::fabs(sc.environment().wind_dir_deg()) > 0.0)) sc.mutable_environment()->set_wind_dir_deg(45.0);
    const RecordedFlight f = rvp::replay::record_flight(sc, r.vehicle == "quad" ? qm : rm);
    ReplayPolicy vanilla;
    vanilla.state_sync = b.sync_every > 0;
    vanilla.sync_every = std::max(1, b.sync_every);
    ReplayPolicy baseline = vanilla;
    baseline.disturbances = false;
    const rvp::replay::ReplayOutcome o = rvp::replay::replay(f.input, vanilla);
    r.vanilla = error_vs(o, f.truth);
    r.vanilla_est = error_vs(o, f.estimate);
    const rvp::replay::ReplayOutcome ob = rvp::replay::replay(f.input, baseline);
    r.baseline = error_vs(ob, f.truth);
    r.baseline_est = error_vs(ob, f.estimate);
    // The baseline is a what-if (no disturbance): with recorded-state sync every record pulls
    // it back onto the true path, hiding what the missing disturbance does between records.
    ReplayPolicy baseline_corr = baseline;
    baseline_corr.sync_source = rvp::replay::SyncSource::kCorrection;
    r.baseline_corr = error_vs(rvp::replay::replay(f.input, baseline_corr), f.truth);
    // The log's own error: its state records (the vehicle's estimate) against the truth.
    r.floor = rvp::replay::trace_error(f.truth, f.input.states, o.trace.empty() ? 0 : 1000000,
                                       o.trace.empty() ? 0 : o.trace.back().t_us);
    r.ok = true;
  });
  std::printf("replay accuracy vs field-simulator ground truth (from arming to the end; pos m, att deg; %s)\n",
              b.sync_every > 0 ? ("state sync every " + std::to_string(b.sync_every) + " state record(s)").c_str()
                               : "no state sync");
  std::printf("vehicle mission  wind |  vanilla: mean_pos max_pos mean_att max_att |  no-disturbance baseline"
              " (recorded-state sync): same | pos x | baseline (correction sync): same | pos x |"
              " log floor (state records vs truth): mean_pos mean_att |"
              " vs the full-rate on-board estimate (paper §V-B): vanilla mean_pos mean_att, baseline same, pos x\n");
  bool goal = true;
  for (const Row& r : rows) {
    std::printf("%-7s %-8s %4.0f |", r.vehicle.c_str(), r.mission.c_str(), r.wind);
    print_error("", r.vanilla);
    print_error("", r.baseline);
    const double ratio = r.vanilla.mean_pos_m > 0 ? r.baseline.mean_pos_m / r.vanilla.mean_pos_m : 0.0;
    std::printf(" %5.1f |", ratio);
    print_error("", r.baseline_corr);
    const double ratio_c = r.vanilla.mean_pos_m > 0 ? r.baseline_corr.mean_pos_m / r.vanilla.mean_pos_m : 0.0;
    std::printf(" %5.1f | %6.3f %6.2f |", ratio_c, r.floor.mean_pos_m, r.floor.mean_att_deg);
    const double ratio_e = r.vanilla_est.mean_pos_m > 0 ? r.baseline_est.mean_pos_m / r.vanilla_est.mean_pos_m : 0.0;
    std::printf(" %6.3f %6.2f %6.3f %6.2f %5.1f\n", r.vanilla_est.mean_pos_m, r.vanilla_est.mean_att_deg,
                r.baseline_est.mean_pos_m, r.baseline_est.mean_att_deg, ratio_e);
    goal = goal && r.vanilla.mean_pos_m <= 0.5 && r.vanilla.mean_att_deg <= 4.0;
  }
  std::printf("goal (every row mean pos <= 0.5 m, mean att <= 4 deg): %s\n", goal ? "MET" : "NOT MET");
  return kExitOk;
}

// Paper Fig. 11: a square mission with three parameter updates; every subset disabled in replay
// vs. the field simulator re-flying with the same subset disabled and the same seed.
int replay_fidelity(const BenchArgs& b) {
  if (b.quad_model.empty()) throw UsageError{"replay-fidelity needs --quad-model"};
  const rvp::core::LoggerModel qm = load_model_for("--quad-model", b.quad_model, true);
  rvp::proto::Scenario sc = load_builtin_scenario(b.scenario_dir, "quad_square.txtpb", "--scenarios");
  check_model_flies(qm, b.quad_model, sc, b.scenario_dir + "/quad_square.txtpb");
  sc.set_name("fidelity_square");
  sc.mutable_environment()->set_wind_speed_mps(4.0);
  sc.mutable_environment()->set_wind_dir_deg(135.0);  // SE breeze, as the paper's field day
  sc.mutable_environment()->mutable_turbulence()->set_intensity_mps(0.5);
  // Three updates that each shape the flight (a WPNAV_SPEED raise would not: 30 m legs at
  // WPNAV_ACCEL 100 cm/s/s never reach 5 m/s).
  const char* names[3] = {"WP_YAW_BEHAVIOR", "WPNAV_ACCEL", "LAND_SPEED"};
  const double values[3] = {0.0, 250.0, 30.0};
  const double times[3] = {12.0, 10.0, 20.0};
  for (int i = 0; i < 3; ++i) {
    rvp::proto::Event* e = sc.add_event();
    e->set_t_s(times[i]);
    e->mutable_param_set()->set_name(names[i]);
    e->mutable_param_set()->set_value(values[i]);
  }
  const RecordedFlight rec = rvp::replay::record_flight(sc, qm);
  // Replay event index of each scenario event: the param set with its name at its time.
  int replay_index[3] = {-1, -1, -1};
  for (int i = 0; i < 3; ++i) {
    for (size_t k = 0; k < rec.input.events.size(); ++k) {
      const auto& e = rec.input.events[k];
      if (e.kind == rvp::replay::ReplayEventKind::kParamSet && e.name == names[i] &&
          std::llabs(static_cast<long long>(e.t_us) - static_cast<long long>(times[i] * 1e6)) < 3000) {
        replay_index[i] = static_cast<int>(k);
      }
    }
    if (replay_index[i] < 0) throw std::runtime_error(std::string("fidelity: ") + names[i] + " not in the log");
  }
  struct Row {
    int mask;
    TraceError replay_vs_refly, refly_vs_all, replay_vs_refly_est, refly_est_vs_all;
  };
  std::vector<Row> rows(8);
  // Each re-flight's ground truth and its full-rate on-board estimate: the estimate is what the
  // paper's re-execution traces are (the vehicle's own states) and is free of the GPS wander
  // that sits between estimate and truth in every replay (the log floor of replay-accuracy).
  std::vector<std::vector<rvp::replay::StateSample>> refly(8), refly_est(8);
  std::vector<ReplayPolicy> policies(8);
  for (int mask = 0; mask < 8; ++mask) {
    // A what-if leaves the recorded path: synchronise by the vanilla replay's corrections, not
    // by the recorded states (ReplayPolicy SyncSource).
    policies[static_cast<size_t>(mask)].sync_source = rvp::replay::SyncSource::kCorrection;
    for (int i = 0; i < 3; ++i) {
      if ((mask >> i) & 1) policies[static_cast<size_t>(mask)].disabled_events.insert(replay_index[i]);
    }
  }
  const std::vector<rvp::replay::ReplayOutcome> outs = rvp::replay::replay_all(rec.input, policies, {}, b.threads);
  rvp::forensics::parallel_for(8, b.threads, [&](size_t mask) {
    rvp::fieldsim::FlyOptions opt;
    for (int i = 0; i < 3; ++i) {
      if ((mask >> i) & 1) opt.disabled_events.insert(sc.event_size() - 3 + i);
    }
    RecordedFlight f = rvp::replay::record_flight(sc, qm, opt);
    refly[mask] = std::move(f.truth);
    refly_est[mask] = std::move(f.estimate);
  });
  std::printf("what-if fidelity (paper Fig. 11): square mission, updates A=WP_YAW_BEHAVIOR 0 @12 s, B=WPNAV_ACCEL 250 @10 s, C=LAND_SPEED 30 @20 s\n");
  std::printf("disabled | replay vs re-flight truth: mean_pos max_pos mean_att max_att | re-flight truth vs no update disabled: same |"
              " replay vs re-flight on-board estimate: same | re-flight estimate vs no update disabled: same\n");
  for (int mask = 0; mask < 8; ++mask) {
    Row& r = rows[static_cast<size_t>(mask)];
    const auto& o = outs[static_cast<size_t>(mask)];
    const uint64_t t_end = o.trace.empty() ? 0 : o.trace.back().t_us;
    r.replay_vs_refly = rvp::replay::trace_error(o.trace, refly[static_cast<size_t>(mask)], 1000000, t_end);
    r.refly_vs_all = rvp::replay::trace_error(refly[static_cast<size_t>(mask)], refly[0], 1000000, t_end);
    r.replay_vs_refly_est = rvp::replay::trace_error(o.trace, refly_est[static_cast<size_t>(mask)], 1000000, t_end);
    r.refly_est_vs_all = rvp::replay::trace_error(refly_est[static_cast<size_t>(mask)], refly_est[0], 1000000, t_end);
    std::string label;
    for (int i = 0; i < 3; ++i) {
      if ((mask >> i) & 1) label += static_cast<char>('A' + i);
    }
    std::printf("%-8s |", label.empty() ? "-" : label.c_str());
    print_error("", r.replay_vs_refly);
    print_error("", r.refly_vs_all);
    print_error("", r.replay_vs_refly_est);
    print_error("", r.refly_est_vs_all);
    std::printf("\n");
  }
  return kExitOk;
}

double thread_cpu_now_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

int replay_speed(const BenchArgs& b) {
  if (b.quad_model.empty()) throw UsageError{"replay-speed needs --quad-model"};
  const rvp::core::LoggerModel qm = load_model_for("--quad-model", b.quad_model, true);
  rvp::proto::Scenario sc = load_builtin_scenario(b.scenario_dir, "quad_square.txtpb", "--scenarios");
  check_model_flies(qm, b.quad_model, sc, b.scenario_dir + "/quad_square.txtpb");
  sc.mutable_environment()->set_wind_speed_mps(9.0);
  const RecordedFlight rec = rvp::replay::record_flight(sc, qm);
  std::vector<double> ratios;
  for (int i = 0; i < b.runs; ++i) {
    const double c0 = thread_cpu_now_s();
    const rvp::replay::ReplayOutcome o = rvp::replay::replay(rec.input, ReplayPolicy{});
    const double cpu = thread_cpu_now_s() - c0;
    ratios.push_back(o.replayed_s / cpu);
    std::printf("run %d: %.1f replayed s in %.4f CPU s = %.0fx real time\n", i + 1, o.replayed_s, cpu, o.replayed_s / cpu);
  }
  std::sort(ratios.begin(), ratios.end());
  std::printf("replay-speed median (quad 400 Hz, one core): %.0fx real time (goal >= 2000x)\n", ratios[ratios.size() / 2]);
  std::vector<ReplayPolicy> ps(8);
  for (size_t i = 0; i < ps.size(); ++i) ps[i].thresholds["FS_CRASH_ANGLE"] = 20.0f + static_cast<float>(i);
  std::vector<double> speedups;
  for (int i = 0; i < b.runs; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    (void)rvp::replay::replay_all(rec.input, ps, {}, 1);
    const double w1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    (void)rvp::replay::replay_all(rec.input, ps, {}, 2);
    const double w2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    speedups.push_back(w1 / w2);
    std::printf("run %d: 8 replays: 1 thread %.3f s, 2 threads %.3f s, speed-up %.2fx\n", i + 1, w1, w2, w1 / w2);
  }
  std::sort(speedups.begin(), speedups.end());
  std::printf("executor speed-up on 2 threads (median): %.2fx (wall clock; the machine is shared)\n",
              speedups[speedups.size() / 2]);
  return kExitOk;
}

}  // namespace

bool is_replay_benchmark(const std::string& name) {
  return name == "replay-accuracy" || name == "replay-fidelity" || name == "replay-speed";
}

void replay_benchmark_help(std::ostream& out) {
  out << "  replay-accuracy --quad-model F --rover-model F [--winds 4,9,20] [--threads N] [--sync-every K|0]\n"
         "              [--scenarios DIR]\n"
         "              quad and rover x square/star/straight/zigzag x wind: mean/max position and attitude\n"
         "              error of the vanilla replay vs the ground truth, and of the no-disturbance baseline\n"
         "  replay-fidelity --quad-model F [--threads N] [--scenarios DIR]   square mission with three\n"
         "              parameter updates: every subset disabled in replay vs the field simulator\n"
         "              re-flying with that subset disabled (its ground truth, and its full-rate estimate)\n"
         "  replay-speed --quad-model F [--runs N] [--scenarios DIR]   single-core replay speed (quad\n"
         "              400 Hz) and the executor's 2-thread speed-up\n"
         "  options of the replay benchmarks:\n"
         "    --quad-model F, --rover-model F   identified models (`rvplayer sysid`) of that vehicle\n"
         "    --scenarios DIR   the directory holding {quad,rover}_{square,star,straight,zigzag}.txtpb\n"
         "                      (default: " << default_scenario_dir() << ")\n"
         "    --winds LIST      wind speeds in m/s, >= 0, comma-separated (default 4,9,20)\n"
         "    --threads N       flights in parallel, N >= 1 (default: every core)\n"
         "    --runs N          repetitions, N >= 1 (default 5)\n"
         "    --sync-every K    state synchronisation every K state records, 0 for none (default 1)\n";
}

int run_replay_benchmark(const std::vector<std::string>& args) {
  const BenchArgs b = parse_bench_args(args);
  if (args[0] == "replay-accuracy") return replay_accuracy(b);
  if (args[0] == "replay-fidelity") return replay_fidelity(b);
  return replay_speed(b);
}

}  // namespace rvp::cli
