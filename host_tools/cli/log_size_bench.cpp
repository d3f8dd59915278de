#include "host_tools/cli/log_size_bench.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "core/logger/record_builder.hpp"
#include "core/proto/log_encoder.hpp"
#include "host_tools/cli/command.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"

namespace rvp::cli {
namespace {

// Counts what naive full-rate logging of the same fields would store: every tick one State, one
// Disturbance (all fields present) and one RawSensors record with every sensor, framed.
class NaiveSizeTap final : public rvp::fieldsim::FlightTap {
 public:
  explicit NaiveSizeTap(rvp::logfile::OnboardLogSink& inner) : inner_(inner) {}
  void on_event(const rvp::core::Event& e) noexcept override { inner_.on_event(e); }
  void on_tick(const rvp::fieldsim::TickRecord& r) override {
    inner_.on_tick(r);
    namespace pb = rvp::core::pb;
    const uint64_t t = r.frame->t_us;
    bytes_ += pb::encoded_size(rvp::core::make_state_record(t, *r.estimate));
    pb::DisturbanceRecord d{};
    d.t_us = t;
    for (int i = 0; i < 3; ++i) {
      d.lin_accel_ned_mps2[i] = 0.1f;
      d.ang_accel_body_radps2[i] = 0.1f;
    }
    d.alpha = 1.0f;
    d.rate_hz = 400.0f;
    bytes_ += pb::encoded_size(d);
    bytes_ += pb::encoded_size(rvp::core::make_raw_sensors_record(t, *r.frame, {true, true, true, true}));
  }
  uint64_t bytes() const { return bytes_; }

 private:
  rvp::logfile::OnboardLogSink& inner_;
  uint64_t bytes_ = 0;
};

struct RunResult {
  double flown_s = 0;
  uint64_t log_bytes = 0;   // framed record bytes in the recovered log
  uint64_t card_bytes = 0;  // medium image size
  uint64_t naive_bytes = 0;
  double tick_median_ns = 0, tick_p99_ns = 0, tick_max_ns = 0;
  uint64_t disturbance_records = 0, events = 0, gaps = 0;
};

RunResult fly_once(const rvp::proto::Scenario& sc, const rvp::core::LoggerModel& model) {
  rvp::core::AdaptiveLoggerConfig cfg;
  cfg.loop_rate_hz = sc.vehicle() == rvp::proto::VEHICLE_QUAD ? 400u : 50u;
  rvp::logfile::OnboardLogSink sink(model, cfg,
                                    rvp::logfile::OnboardLogSink::sectors_for_flight(sc.duration_s(), cfg.loop_rate_hz));
  sink.enable_tick_timing(true);
  NaiveSizeTap tap(sink);
  rvp::fieldsim::FlyOptions opt;
  opt.tap = &tap;
  const rvp::fieldsim::FlightResult fr = rvp::fieldsim::fly(sc, opt);
  sink.finish();
  RunResult r;
  r.flown_s = fr.flown_s;
  r.naive_bytes = tap.bytes();
  r.card_bytes = sink.image().size();
  const rvp::logfile::LogFile log = rvp::logfile::decode_log_image(sink.image());
  for (const auto& e : log.records) {
    r.log_bytes += e.encoded_bytes + (e.encoded_bytes < 128 ? 1u : 2u);
    r.disturbance_records += e.record.has_disturbance() ? 1u : 0u;
    r.events += e.record.has_event() ? 1u : 0u;
    r.gaps += e.record.has_gap() ? 1u : 0u;
  }
  std::vector<uint32_t> ns = sink.tick_ns();
  if (!ns.empty()) {
    std::sort(ns.begin(), ns.end());
    r.tick_median_ns = ns[ns.size() / 2];
    r.tick_p99_ns = ns[std::min(ns.size() - 1, ns.size() * 99 / 100)];
    r.tick_max_ns = ns.back();
  }
  return r;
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
  int runs = 3;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{a + " needs a value"};
      return args[++i];
    };
    if (a == "--model") model_path = value();
    else if (a == "--runs") runs = std::max(1, parse_int(a, value()));
    else if (a == "--wind") winds.push_back(parse_double(a, value()));
    else if (!a.empty() && a[0] == '-') throw UsageError{"unknown option '" + a + "'"};
    else scenarios.push_back(a);
  }
  if (model_path.empty()) throw UsageError{"missing --model FILE"};
  if (scenarios.empty()) throw UsageError{"missing SCENARIO"};
  if (winds.empty()) winds.push_back(-1.0);  // the scenario's own wind
  const rvp::core::LoggerModel model = rvp::logfile::load_model_file(model_path);
  std::printf("%-28s %6s %8s %12s %12s %10s %9s %9s %9s %9s\n", "scenario", "wind", "flown_s", "MB/h", "naive MB/h",
              "reduction", "dist/s", "tick_med", "tick_p99", "tick_max");
  for (const std::string& path : scenarios) {
    for (double w : winds) {
      rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(path);
      if (w >= 0.0) sc.mutable_environment()->set_wind_speed_mps(w);
      std::vector<double> med, p99, mx;
      RunResult r;
      for (int k = 0; k < runs; ++k) {
        r = fly_once(sc, model);  // sizes are deterministic; timing varies
        med.push_back(r.tick_median_ns);
        p99.push_back(r.tick_p99_ns);
        mx.push_back(r.tick_max_ns);
      }
      const double h = r.flown_s / 3600.0;
      const double log_b = static_cast<double>(r.log_bytes), naive_b = static_cast<double>(r.naive_bytes);
      std::printf("%-28s %6.1f %8.1f %12.3f %12.3f %9.2f%% %9.1f %8.0fns %8.0fns %8.0fns\n", sc.name().c_str(),
                  w >= 0 ? w : sc.environment().wind_speed_mps(), r.flown_s, log_b / h / 1e6,
                  naive_b / h / 1e6, 100.0 * (1.0 - log_b / naive_b),
                  static_cast<double>(r.disturbance_records) / r.flown_s, median(med), median(p99), median(mx));
    }
  }
  return kExitOk;
}

}  // namespace rvp::cli
