// The on-board log end to end on the host: a field-simulator flight with the logger riding along
// (what `rvplayer fly --model` does), read back as `rvplayer log dump` reads it.
//   - every event of the flight (events.csv, source autopilot) is in the log, in order, same kind;
//   - the same scenario + seed gives a byte-identical onboard.rvlog (a different seed does not);
//   - non-finite inputs never reach a decoded record (libprotobuf, every float field).
#include <gtest/gtest.h>

#include <algorithm>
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

// The IMU of each RawSensors record is the mean of the readings since the previous record that
// reached the log (core/logger/imu_interval_mean.hpp): with a reading that changes every tick,
// the records sum back to the exact delta angle whatever their rate, a tick with a non-finite
// reading is left out, and records the full ring refused leave their ticks to the next accepted
// one (the log's next record then covers them).
TEST(OnboardLog, RawImuIsTheMeanOverTheTicksSinceTheLastLoggedRecord) {
  core::LoggerRing ring;
  const core::LoggerModel m = rvp::test::synthetic_quad_model();
  core::AdaptiveLoggerConfig cfg;
  cfg.alpha_min = 0.3f;  // a record every third or fourth tick
  core::AdaptiveLogger logger(ring, m, cfg);
  rvp::test::ModelTrajectory v(m, 400);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  struct Reading {
    uint64_t t_us;
    bool finite;
    double gyro_x, accel_z;
  };
  std::vector<Reading> fed;
  size_t covered = 0;  // readings before this index are covered by earlier records
  int records = 0;
  size_t longest = 0;  // ticks covered by one record
  for (uint32_t t = 0; t < 600; ++t) {
    core::SensorFrame f{};
    f.t_us = v.t_us();
    f.imu.gyro_body_radps[0] = 0.01f * static_cast<float>(t % 37u);
    f.imu.accel_body_mps2[2] = -9.8f + 0.001f * static_cast<float>(t % 11u);
    const bool finite = t % 29u != 7u;
    if (!finite) f.imu.gyro_body_radps[1] = nan;
    fed.push_back({f.t_us, finite, f.imu.gyro_body_radps[0], f.imu.accel_body_mps2[2]});
    logger.tick(v.t_us(), f, v.state(), v.command());
    v.advance();
    if (t >= 200u && t < 300u) continue;  // the writer stalls: the bulk lane fills and refuses
    core::RingRecord r;
    while (ring.try_pop(r)) {
      if (r.lane == core::Lane::kGap) continue;
      rvp::proto::LogRecord rec;
      ASSERT_TRUE(rec.ParseFromArray(r.bytes, r.size_bytes));
      if (!rec.has_raw_sensors()) continue;
      const auto& raw = rec.raw_sensors();
      double sum_g = 0.0, sum_a = 0.0;
      int n = 0;
      const size_t first = covered;
      while (covered < fed.size() && fed[covered].t_us <= raw.t_us()) {
        if (fed[covered].finite) {
          sum_g += fed[covered].gyro_x;
          sum_a += fed[covered].accel_z;
          ++n;
        }
        ++covered;
      }
      longest = std::max(longest, covered - first);
      ASSERT_GT(n, 0) << "t_us " << raw.t_us();
      EXPECT_NEAR(raw.gyro_body_radps(0), sum_g / n, 1e-6) << "t_us " << raw.t_us() << ", " << n << " readings";
      EXPECT_NEAR(raw.accel_body_mps2(2), sum_a / n, 1e-5) << "t_us " << raw.t_us();
      ++records;
    }
  }
  EXPECT_GT(records, 100);
  EXPECT_GT(logger.diagnostics().refused[static_cast<int>(core::pb::RecordKind::kRawSensors)], 10u);
  EXPECT_GT(longest, 50u) << "the record after the stall covers the refused records' ticks";
}

}  // namespace
}  // namespace rvp::logfile
