// The on-board log end to end on the host: a field-simulator flight with the logger riding along
// (what `rvplayer fly --model` does), read back as `rvplayer log dump` reads it.
//   - every event of the flight (events.csv, source autopilot) is in the log, in order, same kind;
//   - the same scenario + seed gives a byte-identical onboard.rvlog (a different seed does not);
//   - non-finite inputs never reach a decoded record (libprotobuf, every float field).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>

#include "core/logger/adaptive_logger.hpp"
#include "host_tools/fieldsim/flight_recorder.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/onboard_log_sink.hpp"
#include "tests/core/logger/model_trajectory.hpp"

namespace rvp::logfile {
namespace {

namespace fs = std::filesystem;

struct CsvEvent {
  uint64_t t_us;
  std::string kind;
};

std::vector<CsvEvent> autopilot_events(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: t_s,t_us,source,scenario_id,kind,...
  std::vector<CsvEvent> out;
  while (std::getline(in, line)) {
    std::vector<std::string> col;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',') && col.size() < 5) col.push_back(c);
    if (col.size() == 5 && col[2] == "autopilot") out.push_back({std::stoull(col[1]), col[4]});
  }
  return out;
}

// The log's name for the kind events.csv gives (mission_current = a started mission item).
std::string csv_kind(const rvp::proto::LogEvent& e) {
  if (e.has_param_set()) return "param_set";
  if (e.has_mode_change()) return "mode";
  if (e.has_arm()) return "arm";
  if (e.has_mission_item()) return e.mission_item().started() ? "mission_current" : "mission_item";
  return "?";
}

std::string fly_with_log(const std::string& scenario, uint64_t seed, const std::string& dir) {
  rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/" + scenario);
  const core::LoggerModel model = rvp::test::synthetic_quad_model();
  core::AdaptiveLoggerConfig cfg;
  cfg.firmware_build = "test";
  OnboardLogSink sink(model, cfg, OnboardLogSink::sectors_for_flight(sc.duration_s(), 400.0));
  rvp::fieldsim::FlyOptions opt;
  opt.seed = seed;
  opt.tap = &sink;
  (void)rvp::fieldsim::fly_to_directory(sc, opt, dir);
  sink.finish();
  sink.write_file(dir + "/onboard.rvlog");
  return dir + "/onboard.rvlog";
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("rvp_onboard_log_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

TEST(OnboardLog, EveryFlightEventIsInTheLogInOrder) {
  const fs::path dir = temp_dir("events");
  const LogFile log = load_log(fly_with_log("quad_square.txtpb", 1, dir.string()));
  const std::vector<CsvEvent> want = autopilot_events((dir / "events.csv").string());
  ASSERT_GE(want.size(), 5u);  // mission upload, mode, arm, waypoints, disarm
  std::vector<CsvEvent> got;
  for (const LogEntry& e : log.records) {
    if (e.record.has_event()) got.push_back({e.record.event().t_us(), csv_kind(e.record.event())});
  }
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].t_us, want[i].t_us) << i;
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
  }
  EXPECT_EQ(log.stats.boots, 1u);
  EXPECT_EQ(log.stats.undecodable, 0u);
  uint64_t states = 0;
  for (const LogEntry& e : log.records) states += e.record.has_state() ? 1u : 0u;
  EXPECT_GT(states, 10u);
  fs::remove_all(dir);
}

TEST(OnboardLog, SameScenarioAndSeedGiveAByteIdenticalLog) {
  const fs::path a = temp_dir("det_a"), b = temp_dir("det_b"), c = temp_dir("det_c");
  const std::string la = read_bytes(fly_with_log("quad_square.txtpb", 7, a.string()));
  const std::string lb = read_bytes(fly_with_log("quad_square.txtpb", 7, b.string()));
  const std::string lc = read_bytes(fly_with_log("quad_square.txtpb", 8, c.string()));
  ASSERT_GT(la.size(), 4096u);
  EXPECT_TRUE(la == lb) << "same scenario + seed, different on-board log bytes";
  EXPECT_FALSE(la == lc) << "negative control: another seed must change the log";
  for (const fs::path& p : {a, b, c}) fs::remove_all(p);
}

// Every float (singular or repeated, nested messages included) of a decoded message.
bool all_floats_finite(const google::protobuf::Message& m) {
  const google::protobuf::Descriptor* d = m.GetDescriptor();
  const google::protobuf::Reflection* r = m.GetReflection();
  for (int i = 0; i < d->field_count(); ++i) {
    const google::protobuf::FieldDescriptor* f = d->field(i);
    using FD = google::protobuf::FieldDescriptor;
    if (f->cpp_type() == FD::CPPTYPE_FLOAT) {
      if (f->is_repeated()) {
        for (int k = 0; k < r->FieldSize(m, f); ++k) {
          if (!std::isfinite(r->GetRepeatedFloat(m, f, k))) return false;
        }
      } else if (!std::isfinite(r->GetFloat(m, f))) {
        return false;
      }
    } else if (f->cpp_type() == FD::CPPTYPE_MESSAGE) {
      if (f->is_repeated()) {
        for (int k = 0; k < r->FieldSize(m, f); ++k) {
          if (!all_floats_finite(r->GetRepeatedMessage(m, f, k))) return false;
        }
      } else if (r->HasField(m, f) && !all_floats_finite(r->GetMessage(m, f))) {
        return false;
      }
    }
  }
  return true;
}

TEST(OnboardLog, NonFiniteInputsNeverReachADecodedRecord) {
  core::LoggerRing ring;
  const core::LoggerModel m = rvp::test::synthetic_quad_model();
  core::AdaptiveLoggerConfig cfg;
  cfg.alpha_min = 1.0f;
  cfg.log_pred_err = true;
  cfg.raw_sensors_with_state = false;
  core::AdaptiveLogger logger(ring, m, cfg);
  rvp::test::ModelTrajectory v(m, 400);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  uint64_t records = 0;
  for (uint32_t t = 0; t < 2000; ++t) {
    core::VehicleState s = v.state();
    core::ActuatorCommand u = v.command();
    core::SensorFrame f{};
    f.t_us = v.t_us();
    f.gps.fresh = f.baro.fresh = f.mag.fresh = f.range.fresh = (t % 10u) == 0u;
    if (t % 7u == 3u) s.euler_rad[t % 3u] = nan;
    if (t % 11u == 5u) u.motor[t % 4u] = -inf;
    if (t % 13u == 1u) f.mag.field_body_ga[1] = nan;
    if (t % 17u == 2u) f.gps.hacc_m = inf;
    if (t % 50u == 9u) {
      core::Event e{};
      e.t_us = v.t_us();
      e.kind = core::EventKind::kParamSet;
      e.param_set.old_value = nan;
      e.param_set.new_value = inf;
      logger.on_event(e);
    }
    logger.tick(v.t_us(), f, s, u);
    core::RingRecord r;
    while (ring.try_pop(r)) {
      if (r.lane == core::Lane::kGap) continue;
      rvp::proto::LogRecord rec;
      ASSERT_TRUE(rec.ParseFromArray(r.bytes, r.size_bytes)) << "tick " << t;
      ASSERT_TRUE(all_floats_finite(rec)) << "tick " << t << ": " << rec.ShortDebugString();
      ++records;
    }
    v.advance();
  }
  EXPECT_GT(records, 2000u);
  EXPECT_GT(logger.diagnostics().nonfinite_state_ticks, 400u);
  EXPECT_GT(logger.diagnostics().nonfinite_raw_ticks, 200u);
  EXPECT_EQ(logger.diagnostics().nonfinite_event_values, 2u * 40u);
}

}  // namespace
}  // namespace rvp::logfile
