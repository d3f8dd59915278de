#include "host_tools/cli/log_size_bench.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <iostream>

#include "core/logger/record_builder.hpp"
#include "core/proto/log_encoder.hpp"
#include "host_tools/cli/bench_inputs.hpp"
#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/fieldsim/truth_state.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"

namespace rvp::cli {
namespace {

namespace pb = rvp::core::pb;

// The simulator's ground truth in the estimate's form: what a logger with a perfect estimator
// would be given (--oracle-state).
rvp::core::VehicleState truth_as_estimate(const rvp::fieldsim::TruthState& t) {
  rvp::core::VehicleState s{};
  const Eigen::Vector3d euler = rvp::fieldsim::euler_zyx(t.att_body_to_ned);
  for (int i = 0; i < 3; ++i) {
    s.pos_ned_m[i] = static_cast<float>(t.pos_ned_m[i]);
    s.vel_ned_mps[i] = static_cast<float>(t.vel_ned_mps[i]);
    s.euler_rad[i] = static_cast<float>(euler[i]);
    s.rates_body_radps[i] = static_cast<float>(t.rates_body_radps[i]);
  }
  return s;
}

// Counts the naive full-rate bytes (see the header) while passing the flight to the real logger.
// With `oracle`, the logger is handed the ground-truth state instead of the estimate (the
// autopilot still flies on its estimate): a bound, not a vehicle — how many samples the model's
// own error asks for once estimator noise and corrections are gone.
class NaiveSizeTap final : public rvp::fieldsim::FlightTap {
 public:
  NaiveSizeTap(rvp::logfile::OnboardLogSink& inner, uint32_t loop_rate_hz, bool oracle)
      : inner_(inner), rate_hz_(loop_rate_hz), oracle_(oracle) {}
  void on_event(const rvp::core::Event& e) noexcept override { inner_.on_event(e); }
  void on_tick(const rvp::fieldsim::TickRecord& r) override {
    if (oracle_ && r.truth != nullptr) {
      const rvp::core::VehicleState truth = truth_as_estimate(*r.truth);
      rvp::fieldsim::TickRecord o = r;
      o.estimate = &truth;
      inner_.on_tick(o);
    } else {
      inner_.on_tick(r);
    }
    const uint64_t t = r.frame->t_us;
    bytes_ += pb::encoded_size(rvp::core::make_state_record(t, *r.estimate));
    pb::DisturbanceRecord d{};
    d.t_us = t;
    d.alpha = 1.0f;
    d.rate_hz = static_cast<float>(rate_hz_);
    bytes_ += pb::encoded_size(d);  // fixed32 floats: the size does not depend on the values
    const rvp::core::RawSensorsParts fresh{r.frame->gps.fresh, r.frame->baro.fresh, r.frame->mag.fresh,
                                           r.frame->range.fresh};
    bytes_ += pb::encoded_size(rvp::core::make_raw_sensors_record(t, *r.frame, fresh));
  }
  uint64_t bytes() const { return bytes_; }

 private:
  rvp::logfile::OnboardLogSink& inner_;
  uint32_t rate_hz_;
  bool oracle_;
  uint64_t bytes_ = 0;
};

constexpr int kKinds = 6;  // boot state disturbance raw_sensors event gap
const char* const kKindNames[kKinds] = {"boot", "state", "disturbance", "raw_sensors", "event", "gap"};

int kind_index(const rvp::proto::LogRecord& r) {
  if (r.has_boot()) return 0;
  if (r.has_state()) return 1;
  if (r.has_disturbance()) return 2;
  if (r.has_raw_sensors()) return 3;
  if (r.has_event()) return 4;
  return 5;
}

struct RunResult {
  double flown_s = 0;
  uint64_t log_bytes = 0;   // framed record bytes in the recovered log
  uint64_t card_bytes = 0;  // medium bytes in use (valid sectors x 512)
  uint64_t naive_bytes = 0;
  std::array<uint64_t, kKinds> kind_bytes{}, kind_count{};
  std::array<uint32_t, rvp::core::kAlphaHistogramBins> alpha_hist{};
  uint32_t ticks = 0;
  double tick_median_ns = 0, tick_p99_ns = 0, tick_max_ns = 0;
  // With --pred-err: how often each state had the largest E^i / E_max^i among logged samples.
  std::array<uint64_t, 12> argmax{};
};

RunResult fly_once(const rvp::proto::Scenario& sc, const rvp::core::LoggerModel& model, bool raw_with_state,
                   bool pred_err, bool oracle) {
  rvp::core::AdaptiveLoggerConfig cfg;
  cfg.loop_rate_hz = sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400u : 50u;
  cfg.raw_sensors_with_state = raw_with_state;
  cfg.log_pred_err = pred_err;
  rvp::logfile::OnboardLogSink sink(model, cfg,
                                    rvp::logfile::OnboardLogSink::sectors_for_flight(sc.duration_s(), cfg.loop_rate_hz));
  sink.enable_tick_timing(true);
  NaiveSizeTap tap(sink, cfg.loop_rate_hz, oracle);
  rvp::fieldsim::FlyOptions opt;
  opt.tap = &tap;
  const rvp::fieldsim::FlightResult fr = rvp::fieldsim::fly(sc, opt);
  sink.finish();
  RunResult r;
  r.flown_s = fr.flown_s;
  const rvp::logfile::LogFile log = rvp::logfile::decode_log_image(sink.image());
  r.card_bytes = uint64_t{log.stats.sectors_read} * 512u;
  uint64_t shared = 0;  // boot, event, gap: written by both schemes
  for (const auto& e : log.records) {
    const uint64_t framed = e.encoded_bytes + (e.encoded_bytes < 128 ? 1u : 2u);
    const int k = kind_index(e.record);
    r.log_bytes += framed;
    r.kind_bytes[static_cast<size_t>(k)] += framed;
    ++r.kind_count[static_cast<size_t>(k)];
    if (k == 0 || k == 4 || k == 5) shared += framed;
    if (pred_err && e.record.has_disturbance() && e.record.disturbance().pred_err_size() == 12) {
      int best = 0;
      float best_ratio = -1.0f;
      for (int i = 0; i < 12; ++i) {
        if (!(model.e_max[i] > 0.0f)) continue;
        const float ratio = e.record.disturbance().pred_err(i) / model.e_max[i];
        if (ratio > best_ratio) {
          best_ratio = ratio;
          best = i;
        }
      }
      ++r.argmax[static_cast<size_t>(best)];
    }
  }
  r.naive_bytes = tap.bytes() + shared;
  const rvp::core::AdaptiveLoggerDiagnostics d = sink.logger_diagnostics();
  r.ticks = d.ticks;
  for (uint32_t b = 0; b < rvp::core::kAlphaHistogramBins; ++b) r.alpha_hist[b] = d.alpha_histogram[b];
  std::vector<uint32_t> ns = sink.tick_ns();
  if (!ns.empty()) {
    std::sort(ns.begin(), ns.end());
    r.tick_median_ns = ns[ns.size() / 2];
    r.tick_p99_ns = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
    r.tick_max_ns = ns.back();
  }
  return r;
}

double reduction(const RunResult& r) {
  return 1.0 - static_cast<double>(r.log_bytes) / static_cast<double>(r.naive_bytes);
}

void print_alpha(const RunResult& r) {
  uint64_t n = 0;
  double mean = 0.0;
  for (uint32_t b = 0; b < rvp::core::kAlphaHistogramBins; ++b) {
    n += r.alpha_hist[b];
    mean += (static_cast<double>(b) + 0.5) / rvp::core::kAlphaHistogramBins * r.alpha_hist[b];
  }
  std::printf("    alpha histogram [0,.1) .. [.9,1] (%% of ticks):");
  for (uint32_t b = 0; b < rvp::core::kAlphaHistogramBins; ++b) {
    std::printf(" %.1f", n != 0 ? 100.0 * r.alpha_hist[b] / static_cast<double>(n) : 0.0);
  }
  std::printf("   mean ~%.3f\n", n != 0 ? mean / static_cast<double>(n) : 0.0);
}

void print_kinds(const RunResult& r) {
  std::printf("    bytes/record:");
  for (int k = 0; k < kKinds; ++k) {
    const auto kk = static_cast<size_t>(k);
    if (r.kind_count[kk] == 0) continue;
    std::printf(" %s %.1f (%llu, %.1f%%)", kKindNames[k],
                static_cast<double>(r.kind_bytes[kk]) / static_cast<double>(r.kind_count[kk]),
                static_cast<unsigned long long>(r.kind_count[kk]),
                100.0 * static_cast<double>(r.kind_bytes[kk]) / static_cast<double>(r.log_bytes));
  }
  std::printf("\n");
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

}  // namespace

int run_log_size_bench(const std::vector<std::string>& args) {
  std::string model_path;
  std::vector<std::string> scenarios;
  std::vector<double> winds;
  std::vector<bool> placements;  // raw_sensors_with_state
  int runs = 3;
  bool pred_err = false, verbose = false, oracle = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--model") model_path = value();
    else if (a == "--runs") runs = parse_int_at_least(a, value(), 1);
    else if (a == "--wind") winds.push_back(parse_wind_mps(a, value()));
    else if (a == "--raw-with") {
      const std::string& v = value();
      if (v == "state" || v == "both") placements.push_back(true);
      if (v == "disturbance" || v == "both") placements.push_back(false);
      if (v != "state" && v != "disturbance" && v != "both") throw UsageError{"--raw-with state|disturbance|both"};
    } else if (a == "--pred-err") pred_err = true;
    else if (a == "--verbose") verbose = true;
    else if (a == "--oracle-state") oracle = true;
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else scenarios.push_back(a);
  }
  if (model_path.empty()) throw UsageError{"missing --model FILE"};
  if (scenarios.empty()) throw UsageError{"missing SCENARIO"};
  if (winds.empty()) winds.push_back(-1.0);  // the scenario's own wind
  if (placements.empty()) placements.push_back(rvp::core::AdaptiveLoggerConfig{}.raw_sensors_with_state);
  const rvp::core::LoggerModel model = rvp::logfile::load_model_file(model_path);
  // Every scenario read and checked against the model before the first flight, so a wrong one
  // does not surface after minutes of rows.
  std::vector<rvp::proto::Scenario> loaded;
  for (const std::string& path : scenarios) {
    loaded.push_back(rvp::fieldsim::load_scenario_file(path));
    check_model_flies(model, model_path, loaded.back(), path);
  }
  std::printf("%-24s %5s %-5s %7s %10s %10s %10s %9s %7s %7s %7s %8s\n", "scenario", "wind", "raw", "flown_s",
              "MB/h", "card_MB/h", "naive_MB/h", "reduction", "dist/s", "a>=.9", "tick_med", "tick_p99");
  for (const rvp::proto::Scenario& scenario : loaded) {
    for (double w : winds) {
      for (const bool with_state : placements) {
        rvp::proto::Scenario sc = scenario;
        if (w >= 0.0) sc.mutable_environment()->set_wind_speed_mps(w);
        std::vector<RunResult> rs;
        std::vector<double> red, med, p99;
        const uint64_t seed0 = sc.seed();
        for (int k = 0; k < runs; ++k) {
          sc.set_seed(seed0 + static_cast<uint64_t>(k));
          rs.push_back(fly_once(sc, model, with_state, pred_err, oracle));
          red.push_back(reduction(rs.back()));
          med.push_back(rs.back().tick_median_ns);
          p99.push_back(rs.back().tick_p99_ns);
        }
        // The run whose reduction is the median represents the row.
        std::vector<size_t> order(rs.size());
        for (size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return red[a] < red[b]; });
        const RunResult& r = rs[order[order.size() / 2]];
        const double h = r.flown_s / 3600.0;
        const double hi_alpha = static_cast<double>(r.alpha_hist[rvp::core::kAlphaHistogramBins - 1]) /
                                std::max<uint32_t>(1, r.ticks);
        std::printf("%-24s %5.1f %-5s %7.1f %10.3f %10.3f %10.3f %8.2f%% %7.1f %6.1f%% %6.0fns %6.0fns\n",
                    sc.name().c_str(), w >= 0 ? w : sc.environment().wind_speed_mps(), with_state ? "state" : "dist",
                    r.flown_s, static_cast<double>(r.log_bytes) / h / 1e6, static_cast<double>(r.card_bytes) / h / 1e6,
                    static_cast<double>(r.naive_bytes) / h / 1e6, 100.0 * reduction(r),
                    static_cast<double>(r.kind_count[2]) / r.flown_s, 100.0 * hi_alpha, median(med), median(p99));
        if (verbose) {
          print_kinds(r);
          print_alpha(r);
          std::printf("    reductions of the %d runs:", runs);
          for (double x : red) std::printf(" %.2f%%", 100.0 * x);
          std::printf("\n");
        }
        if (pred_err) {
          std::printf("    state with the largest E/E_max in logged samples:");
          for (int i = 0; i < 12; ++i) {
            if (r.argmax[static_cast<size_t>(i)] != 0) {
              std::printf(" %d:%llu", i, static_cast<unsigned long long>(r.argmax[static_cast<size_t>(i)]));
            }
          }
          std::printf("\n");
        }
      }
    }
  }
  return kExitOk;
}

}  // namespace rvp::cli
