// The ArduPilot importer end to end: a flight of our field simulator (quad_square, rover_square)
// written as the DataFlash log ArduPilot would have written (dataflash_flight_fixture.hpp),
// imported back, must be the flight that flew, within the resampling error of the log's rates;
// and write_onboard_log over it must give an onboard.rvlog whose events are the DataFlash file's.
// Synthetic small logs check the rules one by one (boot dump, unknown names and modes, arming
// said twice, PWM defaults, no IMU).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <string>
#include <vector>

#include "core/control/sensor_calibration.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/importers/ardupilot_import.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "tests/core/logger/model_trajectory.hpp"
#include "tests/host_tools/importers/dataflash_flight_fixture.hpp"

namespace rvp::importers {
namespace {

namespace core = rvp::core;
namespace fs = std::filesystem;
using rvp::test::DataflashWriter;
using rvp::test::FlightRecording;
namespace ids = rvp::test::df_ids;

struct Flown {
  FlightRecording rec;
  std::vector<uint8_t> bin;
};

Flown fly_and_write(const std::string& scenario, core::Vehicle v) {
  Flown f;
  const rvp::proto::Scenario sc = rvp::fieldsim::load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/" + scenario);
  rvp::fieldsim::FlyOptions opt;
  opt.seed = 3;
  opt.tap = &f.rec;
  (void)rvp::fieldsim::fly(sc, opt);
  f.bin = rvp::test::FlightToDataflash(f.rec, v).write();
  return f;
}

const Flown& quad_flight() {
  static const Flown f = fly_and_write("quad_square.txtpb", core::Vehicle::kCopter);
  return f;
}

bool calibration_set(const core::Event& e) {
  core::ParamId id{};
  return e.kind == core::EventKind::kParamSet &&
         core::ParamTable(core::Vehicle::kCopter).find(e.param_set.name, &id) == rvp::Status::kOk &&
         core::is_sensor_calibration(id);
}

// The flight's events as an import of its DataFlash file has them: a guided target is not a
// mission item, and the sensor calibration is in the logged readings, not an event.
std::vector<core::Event> flown_events(const FlightRecording& rec) {
  std::vector<core::Event> out;
  for (const auto& te : rec.events) {
    const bool guided_target = te.e.kind == core::EventKind::kMissionCurrent && te.e.mission.seq == 0xFFFF;
    if (!guided_target && !calibration_set(te.e)) out.push_back(te.e);
  }
  std::stable_sort(out.begin(), out.end(), [](const core::Event& a, const core::Event& b) { return a.t_us < b.t_us; });
  return out;
}

struct MaxError {
  double v = 0.0;
  void add(double a, double b) { v = std::max(v, std::fabs(a - b)); }
};

double wrap_pi(double a) { return std::remainder(a, 2.0 * 3.14159265358979323846); }

TEST(DataflashImport, QuadFlightImportsBackAsItFlew) {
  const Flown& f = quad_flight();
  const ArdupilotImport imp = import_ardupilot(f.bin, "quad_square.bin", {});
  const ImportedFlight& got = imp.flight;
  EXPECT_EQ(got.vehicle, ImportedVehicle::kQuad);
  EXPECT_EQ(imp.streams.firmware, "ArduCopter V4.5.7 (fixture)");
  ASSERT_EQ(got.ticks.size(), f.rec.ticks.size());
  MaxError gps_pos, gps_vel, mag, est_pos, est_vel, att, motor;
  size_t fresh_mismatch = 0, gps_fresh = 0, next_event = 0;
  rvp::test::LoggedCalibration cal;  // the flight's calibration so far: in the logged readings
  bool calibrated = false;
  for (size_t k = 0; k < got.ticks.size(); ++k) {
    const ImportedTick& a = got.ticks[k];
    const ImportedTick& b = f.rec.ticks[k];
    ASSERT_EQ(a.frame.t_us, b.frame.t_us) << k;
    for (; next_event < f.rec.events.size() && f.rec.events[next_event].before_tick <= k; ++next_event) {
      const core::Event& e = f.rec.events[next_event].e;
      if (e.kind == core::EventKind::kParamSet) cal.note(e.param_set.name, e.param_set.new_value);
      calibrated = calibrated || (calibration_set(e) && e.param_set.new_value != 0.0f);
    }
    // Every tick has its own IMU sample in the log: exact, the accelerometer as ArduPilot logs
    // it (INS_ACCOFFS subtracted), so the replay must not subtract it again.
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(a.frame.imu.gyro_body_radps[i], b.frame.imu.gyro_body_radps[i]) << k;
      ASSERT_EQ(a.frame.imu.accel_body_mps2[i], cal.corrected_accel_mps2(b.frame.imu, i)) << k;
    }
    fresh_mismatch += size_t{a.frame.gps.fresh != b.frame.gps.fresh} + size_t{a.frame.baro.fresh != b.frame.baro.fresh} +
                      size_t{a.frame.mag.fresh != b.frame.mag.fresh};
    if (b.frame.gps.fresh) {
      ++gps_fresh;
      EXPECT_EQ(a.frame.gps.num_sats, b.frame.gps.num_sats);
      EXPECT_EQ(a.frame.gps.has_fix, b.frame.gps.has_fix);
      for (int i = 0; i < 3; ++i) {
        gps_pos.add(a.frame.gps.pos_ned_m[i], b.frame.gps.pos_ned_m[i]);
        gps_vel.add(a.frame.gps.vel_ned_mps[i], b.frame.gps.vel_ned_mps[i]);
      }
      EXPECT_NEAR(a.frame.gps.hacc_m, b.frame.gps.hacc_m, 0.006);
    }
    if (b.frame.baro.fresh) {
      EXPECT_EQ(a.frame.baro.alt_m, b.frame.baro.alt_m);
    }
    if (b.frame.mag.fresh) {
      for (int i = 0; i < 3; ++i) mag.add(a.frame.mag.field_body_ga[i], cal.corrected_field_ga(b.frame.mag, i));
    }
    for (int i = 0; i < 3; ++i) {
      est_pos.add(a.estimate.pos_ned_m[i], b.estimate.pos_ned_m[i]);
      est_vel.add(a.estimate.vel_ned_mps[i], b.estimate.vel_ned_mps[i]);
      att.add(wrap_pi(a.estimate.euler_rad[i] - b.estimate.euler_rad[i]), 0.0);
      EXPECT_EQ(a.estimate.rates_body_radps[i], b.frame.imu.gyro_body_radps[i]);
    }
    for (int i = 0; i < 4; ++i) motor.add(a.command.motor[i], b.command.motor[i]);
  }
  EXPECT_EQ(fresh_mismatch, 0u);
  EXPECT_GT(gps_fresh, 100u);
  EXPECT_TRUE(calibrated) << "the fixture flight has no pre-flight calibration: the check above is vacuous";
  EXPECT_FALSE(imp.calibration.empty());
  // Quantisation of the log's fields: lat/lng 1e-7 deg (1.1 cm), Alt 1 cm, MAG 1 mGauss, PWM 1 us.
  EXPECT_LT(gps_pos.v, 0.012);
  EXPECT_LT(gps_vel.v, 1e-4);
  EXPECT_LT(mag.v, 0.0006);
  EXPECT_LT(motor.v, 0.0006);
  // XKF1/ATT at 100 Hz interpolated to 400 Hz: the estimate moves little within 10 ms, except where
  // a GPS fusion steps it (the step is then spread over one 10 ms interval).
  EXPECT_LT(est_pos.v, 0.05) << "position, m";
  EXPECT_LT(est_vel.v, 0.25) << "velocity, m/s";
  EXPECT_LT(att.v, 0.02) << "attitude, rad";
}

void expect_same_event(const core::Event& a, const core::Event& b, size_t i) {
  ASSERT_EQ(a.kind, b.kind) << i;
  EXPECT_EQ(a.t_us, b.t_us) << i;
  switch (a.kind) {
    case core::EventKind::kParamSet:
      EXPECT_STREQ(a.param_set.name, b.param_set.name) << i;
      EXPECT_EQ(a.param_set.old_value, b.param_set.old_value) << i << " " << a.param_set.name;
      EXPECT_EQ(a.param_set.new_value, b.param_set.new_value) << i;
      break;
    case core::EventKind::kModeChange:
      EXPECT_EQ(a.mode_change.new_mode, b.mode_change.new_mode) << i;
      EXPECT_EQ(a.mode_change.reason, b.mode_change.reason) << i;
      break;
    case core::EventKind::kArm: EXPECT_EQ(a.arm.armed, b.arm.armed) << i; break;
    case core::EventKind::kMissionItem:
    case core::EventKind::kMissionCurrent:
      EXPECT_EQ(a.mission.seq, b.mission.seq) << i;
      EXPECT_EQ(a.mission.cmd, b.mission.cmd) << i;
      EXPECT_NEAR(a.mission.x_m, b.mission.x_m, 0.012) << i;
      EXPECT_NEAR(a.mission.y_m, b.mission.y_m, 0.012) << i;
      EXPECT_NEAR(a.mission.z_m, b.mission.z_m, 1e-5) << i;
      EXPECT_EQ(a.mission.param, b.mission.param) << i;
      if (a.kind == core::EventKind::kMissionItem) {
        EXPECT_EQ(a.mission.count, b.mission.count) << i;
      }
      break;
  }
}

TEST(DataflashImport, QuadFlightEventsAreTheFlightsEvents) {
  const Flown& f = quad_flight();
  const ArdupilotImport imp = import_ardupilot(f.bin, "quad_square.bin", {});
  const std::vector<core::Event> want = flown_events(f.rec);
  ASSERT_GE(want.size(), 5u);
  ASSERT_EQ(imp.flight.events.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) expect_same_event(imp.flight.events[i], want[i], i);
  // The boot dump is the initial table, not events; the two ArduPilot names ours lacks are listed.
  EXPECT_GT(imp.boot_params.size(), 50u);
  EXPECT_NE(std::find(imp.boot_unmapped.begin(), imp.boot_unmapped.end(), "LOG_BITMASK"), imp.boot_unmapped.end());
  EXPECT_TRUE(imp.flight.unmapped_params.empty());
  for (const std::string& w : imp.flight.warnings) EXPECT_EQ(w.find("MOT_PWM"), std::string::npos) << w;
}

TEST(DataflashImport, OnboardLogOfTheImportHoldsTheDataflashEvents) {
  // A flight with parameter updates in the air (quad_square's only sets are its calibration).
  static const Flown f = fly_and_write("attack_param_tampering.txtpb", core::Vehicle::kCopter);
  const ArdupilotImport imp = import_ardupilot(f.bin, "attack_param_tampering.bin", {});
  ASSERT_EQ(imp.flight.events.size(), flown_events(f.rec).size());
  const fs::path dir = fs::temp_directory_path() / "rvp_dataflash_import_test";
  fs::create_directories(dir);
  const std::string path = (dir / "onboard.rvlog").string();
  write_onboard_log(imp.flight, rvp::test::synthetic_quad_model(), path);
  const rvp::logfile::LogFile log = rvp::logfile::load_log(path);
  std::vector<rvp::proto::LogEvent> got;
  for (const auto& e : log.records) {
    if (e.record.has_event()) got.push_back(e.record.event());
  }
  const std::vector<core::Event>& want = imp.flight.events;
  ASSERT_EQ(got.size(), want.size());
  size_t params = 0, modes = 0, arms = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].t_us(), want[i].t_us) << i;
    if (want[i].kind == core::EventKind::kParamSet) {
      ++params;
      ASSERT_TRUE(got[i].has_param_set()) << i;
      EXPECT_EQ(got[i].param_set().name(), want[i].param_set.name);
      EXPECT_EQ(got[i].param_set().old_value(), want[i].param_set.old_value);
      EXPECT_EQ(got[i].param_set().new_value(), want[i].param_set.new_value);
    } else if (want[i].kind == core::EventKind::kModeChange) {
      ++modes;
      ASSERT_TRUE(got[i].has_mode_change()) << i;
      EXPECT_EQ(got[i].mode_change().new_mode(), want[i].mode_change.new_mode);
    } else if (want[i].kind == core::EventKind::kArm) {
      ++arms;
      ASSERT_TRUE(got[i].has_arm()) << i;
      EXPECT_EQ(got[i].arm().armed(), want[i].arm.armed);
    } else {
      ASSERT_TRUE(got[i].has_mission_item()) << i;
      EXPECT_EQ(got[i].mission_item().seq(), want[i].mission.seq);
    }
  }
  EXPECT_GT(params, 0u);
  EXPECT_GT(modes, 0u);
  EXPECT_GE(arms, 2u);
  EXPECT_EQ(log.stats.undecodable, 0u);
  fs::remove_all(dir);
}

void write_file(const std::string& path, const std::vector<uint8_t>& b) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

// The file path reads what the byte path reads. With RVP_DATAFLASH_FIXTURE_DIR set, the fixture
// .bin is also left there (a corpus for dataflash_fuzz, an input to try `rvplayer import` on).
TEST(DataflashImport, FileImportIsTheByteImport) {
  const Flown& f = quad_flight();
  const fs::path dir = fs::temp_directory_path() / "rvp_dataflash_file_test";
  fs::create_directories(dir);
  const std::string path = (dir / "quad_square.bin").string();
  write_file(path, f.bin);
  if (const char* keep = std::getenv("RVP_DATAFLASH_FIXTURE_DIR")) write_file(std::string(keep) + "/quad_square.bin", f.bin);
  const ArdupilotImport a = import_ardupilot_file(path, {});
  const ArdupilotImport b = import_ardupilot(f.bin, path, {});
  EXPECT_EQ(a.flight.ticks.size(), b.flight.ticks.size());
  EXPECT_EQ(a.flight.events.size(), b.flight.events.size());
  EXPECT_EQ(ardupilot_import_report(a), ardupilot_import_report(b));
  EXPECT_THROW(import_ardupilot_file((dir / "missing.bin").string(), {}), std::runtime_error);
  fs::remove_all(dir);
}

// A card's damage in the middle of a flight (a stale block written over half a message and the
// start of the next ones) costs the damaged stretch only: same tick grid, the same events, the
// samples of that stretch held, and a warning saying how many bytes were skipped and where.
TEST(DataflashImport, GarbageMidFlightCostsOnlyTheDamagedStretch) {
  const Flown& f = quad_flight();
  std::vector<uint8_t> bin = f.bin;
  const size_t at = bin.size() / 2 + 17;  // not on a message boundary
  for (size_t i = at; i < at + 4096; ++i) bin[i] = 0xFF;
  const ArdupilotImport imp = import_ardupilot(bin, "damaged.bin", {});
  EXPECT_EQ(imp.flight.ticks.size(), f.rec.ticks.size());
  const std::vector<core::Event> want = flown_events(f.rec);
  ASSERT_EQ(imp.flight.events.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) expect_same_event(imp.flight.events[i], want[i], i);
  EXPECT_EQ(imp.read.garbage_runs, 1u);
  EXPECT_GE(imp.read.garbage_bytes, 4096u);
  EXPECT_LT(imp.read.garbage_bytes, 4096u + 200u);  // + the torn message and the next one's start
  EXPECT_LE(imp.read.first_garbage_offset, at);  // the overwritten message is not decoded
  EXPECT_GT(imp.read.first_garbage_offset + 100, at);
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& w) { return w.find("were skipped") != std::string::npos; }));
  // Only the stretch's IMU samples are lost: about 4 KiB of a 400 Hz log of ~49 bytes per tick.
  const size_t imu_read = imp.streams.imu.size();
  EXPECT_LT(f.rec.ticks.size() - imu_read, 100u);
  EXPECT_GT(f.rec.ticks.size() - imu_read, 0u);
}

const Flown& rover_flight() {
  static const Flown f = fly_and_write("rover_square.txtpb", core::Vehicle::kRover);
  return f;
}

TEST(DataflashImport, RoverFlightIsDetectedAndItsThrottleAndSteeringImported) {
  const Flown& f = rover_flight();
  if (const char* keep = std::getenv("RVP_DATAFLASH_FIXTURE_DIR")) write_file(std::string(keep) + "/rover_square.bin", f.bin);
  const ArdupilotImport imp = import_ardupilot(f.bin, "rover_square.bin", {});
  ASSERT_EQ(imp.flight.vehicle, ImportedVehicle::kRover);
  EXPECT_EQ(imp.flight.loop_rate_hz, 50.0);
  ASSERT_EQ(imp.flight.ticks.size(), f.rec.ticks.size());
  MaxError thr, steer, pos;
  double max_throttle = 0.0;
  for (size_t k = 0; k < f.rec.ticks.size(); ++k) {
    const ImportedTick& a = imp.flight.ticks[k];
    const ImportedTick& b = f.rec.ticks[k];
    thr.add(a.command.motor[0], b.command.motor[0]);
    steer.add(a.command.motor[1], b.command.motor[1]);
    for (int i = 0; i < 2; ++i) pos.add(a.estimate.pos_ned_m[i], b.estimate.pos_ned_m[i]);
    EXPECT_EQ(a.estimate.pos_ned_m[2], 0.0f);
    max_throttle = std::max(max_throttle, double(b.command.motor[0]));
  }
  EXPECT_GT(max_throttle, 0.1);  // the rover drove
  EXPECT_LT(thr.v, 0.002);       // 1 us of 400
  EXPECT_LT(steer.v, 0.002);
  EXPECT_LT(pos.v, 0.2);  // XKF1 every 4th tick at 50 Hz: 80 ms spans at a few m/s
  const std::vector<core::Event> want = flown_events(f.rec);
  ASSERT_EQ(imp.flight.events.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) expect_same_event(imp.flight.events[i], want[i], i);
}

// A minimal log: FMTs, a boot dump, IMU samples at 400 Hz over 1 s.
DataflashWriter small_log(bool with_pwm_params) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kMsg, {uint64_t{0}, "ArduCopter V4.5.7"});
  w.write(ids::kParm, {uint64_t{100}, "PSC_VELXY_P", 2.0, 0.0});
  w.write(ids::kParm, {uint64_t{100}, "SERIAL0_BAUD", 115.0, 0.0});
  if (with_pwm_params) {
    w.write(ids::kParm, {uint64_t{100}, "MOT_PWM_MIN", 1100.0, 0.0});
    w.write(ids::kParm, {uint64_t{100}, "MOT_PWM_MAX", 1900.0, 0.0});
  }
  for (int k = 0; k <= 400; ++k) {
    w.write(ids::kImu, {uint64_t(1000000 + 2500 * k), 0, 0.1, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
    if (k == 200) {
      std::vector<rvp::test::DfValue> rc = {uint64_t(1000000 + 2500 * k), 1500, 1500, 1700, 1300};
      for (int c = 4; c < 14; ++c) rc.emplace_back(0);
      w.write(ids::kRcou, rc);
    }
  }
  return w;
}

TEST(DataflashImport, ParamSetsAfterTheBootDumpAreEventsAndUnknownNamesListed) {
  DataflashWriter w = small_log(true);
  w.write(ids::kParm, {uint64_t{1200000}, "PSC_VELXY_P", 19.0, 0.0});   // the tampering of issue 3
  w.write(ids::kParm, {uint64_t{1300000}, "SERIAL0_BAUD", 57.0, 0.0});  // a name our table lacks
  w.write(ids::kParm, {uint64_t{1400000}, "WPNAV_SPEED", 800.0, 0.0});  // not in the dump: old = our default
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "p.bin", {});
  const auto& ev = imp.flight.events;
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_STREQ(ev[0].param_set.name, "PSC_VELXY_P");
  EXPECT_EQ(ev[0].t_us, 1200000u);
  EXPECT_EQ(ev[0].param_set.old_value, 2.0f);
  EXPECT_EQ(ev[0].param_set.new_value, 19.0f);
  EXPECT_EQ(ev[1].param_set.old_value, core::ParamTable(core::Vehicle::kCopter).get(core::ParamId::WPNAV_SPEED));
  ASSERT_EQ(imp.flight.unmapped_params.size(), 1u);
  EXPECT_EQ(imp.flight.unmapped_params[0], "SERIAL0_BAUD=57 at 1.300 s");
  EXPECT_EQ(imp.boot_params.size(), 4u);
}

// A vehicle's own tuning is in the boot dump only; the replayer must fly it, so every known value
// that differs from our default is set at the first tick, before the flight's own events.
TEST(DataflashImport, BootDumpValuesOtherThanOurDefaultsAreSetAtTheFirstTick) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kParm, {uint64_t{100}, "PSC_VELXY_P", 2.0, 0.0});     // our default: nothing to set
  w.write(ids::kParm, {uint64_t{100}, "ATC_RAT_RLL_P", 0.2, 0.0});   // the airframe's tuning
  w.write(ids::kParm, {uint64_t{100}, "SERIAL0_BAUD", 115.0, 0.0});  // a name our table lacks
  w.write(ids::kParm, {uint64_t{100}, "WPNAV_SPEED", 800.0, 0.0});
  for (int k = 0; k <= 400; ++k) {
    w.write(ids::kImu, {uint64_t(1000000 + 2500 * k), 0, 0.1, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
  }
  w.write(ids::kParm, {uint64_t{1200000}, "WPNAV_SPEED", 1000.0, 0.0});  // in flight: old = the boot value
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "b.bin", {});
  const auto& ev = imp.flight.events;
  const core::ParamTable ours(core::Vehicle::kCopter);
  ASSERT_EQ(ev.size(), 3u);
  EXPECT_STREQ(ev[0].param_set.name, "ATC_RAT_RLL_P");
  EXPECT_EQ(ev[0].t_us, 1000000u);  // the first IMU sample, not the dump's TimeUS
  EXPECT_EQ(ev[0].param_set.old_value, ours.get(core::ParamId::ATC_RAT_RLL_P));
  EXPECT_EQ(ev[0].param_set.new_value, 0.2f);
  EXPECT_STREQ(ev[1].param_set.name, "WPNAV_SPEED");
  EXPECT_EQ(ev[1].t_us, 1000000u);
  EXPECT_EQ(ev[1].param_set.new_value, 800.0f);
  EXPECT_EQ(ev[2].t_us, 1200000u);
  EXPECT_EQ(ev[2].param_set.old_value, 800.0f);
  EXPECT_EQ(ev[2].param_set.new_value, 1000.0f);
  EXPECT_EQ(imp.boot_set, 2u);
  for (const std::string& w : imp.flight.warnings) EXPECT_EQ(w.find("outside our range"), std::string::npos) << w;
  EXPECT_NE(ardupilot_import_report(imp).find("(2 differ from our defaults and are set at the first tick)"),
            std::string::npos);
}

// A value our table refuses is still imported as it was logged, and said: the replayer will refuse it.
TEST(DataflashImport, ParamSetOutsideOurRangeIsAWarning) {
  DataflashWriter w = small_log(true);
  w.write(ids::kParm, {uint64_t{1200000}, "PSC_VELXY_P", 500.0, 0.0});
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "r.bin", {});
  ASSERT_EQ(imp.flight.events.size(), 1u);
  EXPECT_EQ(imp.flight.events[0].param_set.new_value, 500.0f);
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) {
    return s.find("PARM PSC_VELXY_P=500 at 1.200 s is outside our range") != std::string::npos;
  })) << (ws.empty() ? std::string("no warnings") : ws.front());
}

// Sets logged before the first IMU sample land on the first tick after the boot dump's, in file
// order; a refused value does not become the next set's old value; calibration is no event.
TEST(DataflashImport, EarlySetsFollowTheBootDumpAndCalibrationIsNoEvent) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kParm, {uint64_t{100}, "WPNAV_SPEED", 800.0, 0.0});
  w.write(ids::kParm, {uint64_t{100}, "COMPASS_OFS_X", 120.0, 0.0});
  w.write(ids::kParm, {uint64_t{200}, "WPNAV_SPEED", 900.0, 0.0});      // repeats: ends the dump
  w.write(ids::kParm, {uint64_t{300}, "PSC_VELXY_P", 500.0, 0.0});      // refused by the replayer
  w.write(ids::kParm, {uint64_t{400}, "PSC_VELXY_P", 3.0, 0.0});
  w.write(ids::kParm, {uint64_t{500}, "INS_ACCOFFS_Z", 0.2, 0.0});
  for (int k = 0; k <= 400; ++k) {
    w.write(ids::kImu, {uint64_t(1000000 + 2500 * k), 0, 0.1, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "e.bin", {});
  const auto& ev = imp.flight.events;
  ASSERT_EQ(ev.size(), 4u);
  for (const auto& e : ev) EXPECT_EQ(e.t_us, 1000000u);
  EXPECT_STREQ(ev[0].param_set.name, "WPNAV_SPEED");
  EXPECT_EQ(ev[0].param_set.new_value, 800.0f);
  EXPECT_STREQ(ev[1].param_set.name, "WPNAV_SPEED");
  EXPECT_EQ(ev[1].param_set.old_value, 800.0f);
  EXPECT_EQ(ev[1].param_set.new_value, 900.0f);
  EXPECT_EQ(ev[2].param_set.new_value, 500.0f);
  EXPECT_EQ(ev[3].param_set.old_value, core::ParamTable(core::Vehicle::kCopter).get(core::ParamId::PSC_VELXY_P));
  EXPECT_EQ(ev[3].param_set.new_value, 3.0f);
  ASSERT_EQ(imp.calibration.size(), 2u);
  EXPECT_EQ(imp.calibration[0], "COMPASS_OFS_X=120 at 0.000 s");
  EXPECT_NE(ardupilot_import_report(imp).find("sensor calibration (already applied by the vehicle"), std::string::npos);
}

TEST(DataflashImport, ModesMapByNumberAndUnknownModesAreWarnings) {
  DataflashWriter w = small_log(true);
  w.write(ids::kMode, {uint64_t{1100000}, 5, 5, 1});   // LOITER
  w.write(ids::kMode, {uint64_t{1150000}, 16, 16, 1});  // POSHOLD: ours has none
  w.write(ids::kMode, {uint64_t{1200000}, 6, 6, 8});   // RTL at MISSION_END
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "m.bin", {});
  const auto& ev = imp.flight.events;
  ASSERT_EQ(ev.size(), 2u);
  EXPECT_EQ(ev[0].mode_change.new_mode, 5);
  EXPECT_EQ(ev[1].mode_change.new_mode, 6);
  EXPECT_EQ(ev[1].mode_change.old_mode, 16);
  EXPECT_EQ(ev[1].mode_change.reason, core::EventReason::kMissionComplete);
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) { return s.find("MODE 16") != std::string::npos; }));
}

TEST(DataflashImport, ArmingSaidByEvAndArmIsOneEventPerChange) {
  DataflashWriter w = small_log(true);
  for (uint64_t t : {1100000u, 1300000u}) {
    const bool armed = t == 1100000u;
    w.write(ids::kArm, {t, armed ? 1 : 0, 0, 0, 0});
    w.write(ids::kEv, {t, armed ? 10 : 11});
  }
  w.write(ids::kEv, {uint64_t{1350000}, 18});  // LAND_COMPLETE: not mapped, counted
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "a.bin", {});
  ASSERT_EQ(imp.flight.events.size(), 2u);
  EXPECT_TRUE(imp.flight.events[0].arm.armed);
  EXPECT_FALSE(imp.flight.events[1].arm.armed);
  EXPECT_EQ(imp.streams.unmapped.at("EV Id 18"), 1u);
}

TEST(DataflashImport, MotorsAreNormalisedWithTheLogsPwmRangeElseDefaultsAndAWarning) {
  const ArdupilotImport with = import_ardupilot(small_log(true).bytes(), "w.bin", {});
  const ImportedTick& a = with.flight.ticks.back();
  EXPECT_NEAR(a.command.motor[0], 0.5f, 1e-6);    // 1500 in 1100..1900
  EXPECT_NEAR(a.command.motor[2], 0.75f, 1e-6);   // 1700
  EXPECT_NEAR(a.command.motor[3], 0.25f, 1e-6);   // 1300
  EXPECT_EQ(with.flight.ticks.front().command.motor[0], 0.0f);  // before the first RCOU
  // Neither MOT_PWM_MIN/MAX nor RC3_MIN/MAX: ArduCopter would use RC3's range, its defaults are assumed.
  const ArdupilotImport without = import_ardupilot(small_log(false).bytes(), "wo.bin", {});
  EXPECT_NEAR(without.flight.ticks.back().command.motor[2], 0.75f, 1e-6);  // 1700 in 1100..1900
  const auto& ws = without.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) {
    return s.find("MOT_PWM_MIN/MAX unset or no range") != std::string::npos &&
           s.find("RC3_MIN/MAX not both in the log: the RC defaults 1100/1900 us assumed") != std::string::npos;
  })) << ::testing::PrintToString(ws);
}

// ArduCopter's motor range (AP_MotorsMulticopter::get_pwm_output_min/max): MOT_PWM_MIN/MAX only
// when both are set (> 0) and MAX > MIN, else both ends from the throttle channel's RCn_MIN/MAX,
// n = RCMAP_THROTTLE. Outputs C1..C3 1900/1100/1500 tell the ranges apart.
DataflashWriter pwm_log(const std::vector<std::pair<std::string, double>>& params) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kMsg, {uint64_t{0}, "ArduCopter V4.5.7"});
  for (const auto& [name, value] : params) w.write(ids::kParm, {uint64_t{100}, name, value, 0.0});
  for (int k = 0; k <= 40; ++k) {
    w.write(ids::kImu, {uint64_t(1000000 + 2500 * k), 0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
    if (k == 20) {
      std::vector<rvp::test::DfValue> rc = {uint64_t(1000000 + 2500 * k), 1900, 1100, 1500, 1500};
      for (int c = 4; c < 14; ++c) rc.emplace_back(0);
      w.write(ids::kRcou, rc);
    }
  }
  return w;
}

TEST(DataflashImport, UnsetMotPwmRangeIsTheThrottleChannelsRcRange) {
  const ArdupilotImport imp = import_ardupilot(
      pwm_log({{"MOT_PWM_MIN", 0.0}, {"MOT_PWM_MAX", 0.0}, {"RCMAP_THROTTLE", 3.0}, {"RC3_MIN", 1100.0}, {"RC3_MAX", 1900.0}})
          .bytes(),
      "rc.bin", {});
  const core::ActuatorCommand& c = imp.flight.ticks.back().command;
  EXPECT_FLOAT_EQ(c.motor[0], 1.0f);  // 1900 = RC3_MAX: full thrust
  EXPECT_FLOAT_EQ(c.motor[1], 0.0f);
  EXPECT_FLOAT_EQ(c.motor[2], 0.5f);
  for (const std::string& w : imp.flight.warnings) EXPECT_EQ(w.find("assumed"), std::string::npos) << w;
}

TEST(DataflashImport, OneInvalidMotPwmBoundTakesBothFromTheRcRange) {
  // MOT_PWM_MIN alone is not used: 1500 is 450 of RC3's 800 us, not 400 of 1100..2000's 900.
  const ArdupilotImport half = import_ardupilot(
      pwm_log({{"MOT_PWM_MIN", 1100.0}, {"MOT_PWM_MAX", 0.0}, {"RC3_MIN", 1050.0}, {"RC3_MAX", 1850.0}}).bytes(), "h.bin", {});
  EXPECT_FLOAT_EQ(half.flight.ticks.back().command.motor[2], 0.5625f);
  EXPECT_FLOAT_EQ(half.flight.ticks.back().command.motor[0], 1.0f);
  // MAX below MIN is no range either.
  const ArdupilotImport inverted = import_ardupilot(
      pwm_log({{"MOT_PWM_MIN", 1900.0}, {"MOT_PWM_MAX", 1100.0}, {"RC3_MIN", 1050.0}, {"RC3_MAX", 1850.0}}).bytes(), "i.bin", {});
  EXPECT_FLOAT_EQ(inverted.flight.ticks.back().command.motor[2], 0.5625f);
}

TEST(DataflashImport, RcmapThrottlePicksTheRcChannelOfTheMotorRange) {
  const ArdupilotImport imp = import_ardupilot(
      pwm_log({{"RCMAP_THROTTLE", 2.0}, {"RC2_MIN", 1000.0}, {"RC2_MAX", 1800.0}, {"RC3_MIN", 1100.0}, {"RC3_MAX", 1900.0}})
          .bytes(),
      "map.bin", {});
  const core::ActuatorCommand& c = imp.flight.ticks.back().command;
  EXPECT_FLOAT_EQ(c.motor[2], 0.625f);  // 1500 in RC2's 1000..1800
  EXPECT_FLOAT_EQ(c.motor[1], 0.125f);
}

// Old (TimeMS-era) GPS messages: TimeMS is the GPS time of week, the boot time is T (ms). The
// messages without any time (old PARM, MODE) take the time of the GPS before them.
TEST(DataflashImport, OldGpsIsTimedByItsBootTimeNotTheGpsTimeOfWeek) {
  DataflashWriter w;
  w.define(60, "MSG", "Z", "Message");
  w.define(61, "IMU", "IffffffII", "TimeMS,GyrX,GyrY,GyrZ,AccX,AccY,AccZ,ErrG,ErrA");
  w.define(62, "GPS", "BIHBcLLeeEefI", "Status,TimeMS,Week,NSats,HDop,Lat,Lng,RelAlt,Alt,Spd,GCrs,VZ,T");
  w.define(63, "MODE", "Mh", "Mode,ThrCrs");
  w.define(64, "PARM", "Nf", "Name,Value");
  w.write(60, {"ArduCopter V3.2.1"});
  for (int k = 0; k <= 100; ++k) {
    const int t_ms = 1000 + 10 * k;
    w.write(61, {t_ms, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0});
    if (k == 50) {
      // Week 1769, 130040.903 s into it (~36 h): the boot time is 1.5 s.
      w.write(62, {3, 130040903, 1769, 10, 1.2, -35.3547178, 149.1696673, 20.0, 605.5, 0.5, 90.0, 0.0, t_ms});
      w.write(63, {5, 0});  // LOITER
      w.write(64, {"WPNAV_SPEED", 800.0});
    }
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "old.bin", {});
  ASSERT_EQ(imp.streams.gps.size(), 1u);
  EXPECT_EQ(imp.streams.gps[0].t_us, 1500000u);
  ASSERT_EQ(imp.streams.mode.size(), 1u);
  EXPECT_EQ(imp.streams.mode[0].t_us, 1500000u);
  ASSERT_EQ(imp.streams.parm.size(), 1u);
  EXPECT_EQ(imp.streams.parm[0].t_us, 1500000u);
  const auto mode = std::find_if(imp.flight.events.begin(), imp.flight.events.end(),
                                 [](const core::Event& e) { return e.kind == core::EventKind::kModeChange; });
  ASSERT_NE(mode, imp.flight.events.end());
  EXPECT_EQ(mode->t_us, 1500000u);
  EXPECT_EQ(imp.flight.ticks.size(), 401u);  // 1..2 s: the GPS did not stretch the span
  EXPECT_TRUE(imp.flight.ticks[200].frame.gps.fresh);
}

// Old RFND formats have no Dist/Stat (QCC: TimeUS,Dist1,Dist2): the distance is Dist1, and
// without a status a reading is healthy only if it has a distance (0 is ArduPilot's "none").
TEST(DataflashImport, OldRangefinderWithoutDistOrStatReadsDist1) {
  DataflashWriter w = small_log(true);
  w.define(ids::kRfnd, "RFND", "QCC", "TimeUS,Dist1,Dist2");
  w.write(ids::kRfnd, {uint64_t{1200000}, 2.5, 0.0});
  w.write(ids::kRfnd, {uint64_t{1500000}, 0.0, 3.0});
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "rfnd.bin", {});
  ASSERT_EQ(imp.streams.range_m.size(), 2u);
  EXPECT_FLOAT_EQ(imp.streams.range_m[0].value, 2.5f);
  EXPECT_TRUE(imp.streams.range_m[0].healthy);
  EXPECT_FLOAT_EQ(imp.streams.range_m[1].value, 0.0f);
  EXPECT_FALSE(imp.streams.range_m[1].healthy);
  const core::RangefinderSample& r = imp.flight.ticks[80].frame.range;  // 1.2 s
  EXPECT_TRUE(r.fresh);
  EXPECT_TRUE(r.healthy);
  EXPECT_FLOAT_EQ(r.dist_m, 2.5f);
  EXPECT_FALSE(imp.flight.ticks[200].frame.range.healthy);  // 1.5 s
}

// A message of a known type dropped because garbage follows it is no header of an undefined
// type: the warning names what it is, the type and where it was.
TEST(DataflashImport, AMessageDroppedBeforeGarbageIsNotCalledAnUnknownType) {
  DataflashWriter w = small_log(true);
  const size_t imu_at = w.bytes().size();
  w.write(ids::kImu, {uint64_t{2002500}, 0, 0.1, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
  w.raw(std::vector<uint8_t>(100, 0xFF));
  w.write(ids::kImu, {uint64_t{2005000}, 0, 0.1, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "g.bin", {});
  const auto& ws = imp.flight.warnings;
  for (const std::string& s : ws) EXPECT_EQ(s.find("no FMT defines"), std::string::npos) << s;
  const std::string want = "1 messages right before garbage were skipped with it (the first: IMU at offset " +
                           std::to_string(imu_at) + ")";
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [&](const std::string& s) { return s.find(want) != std::string::npos; }))
      << ::testing::PrintToString(ws);
}

TEST(DataflashImport, TicksSpanTheImuSamplesOnTheLoopGrid) {
  const ArdupilotImport imp = import_ardupilot(small_log(true).bytes(), "t.bin", {});
  ASSERT_EQ(imp.flight.ticks.size(), 401u);
  EXPECT_EQ(imp.flight.ticks.front().frame.t_us, 1000000u);
  EXPECT_EQ(imp.flight.ticks.back().frame.t_us, 2000000u);
  EXPECT_EQ(imp.flight.loop_rate_hz, 400.0);
}

// A hole in the IMU samples (logging paused, a jump of TimeUS) costs no ticks: the grid restarts
// at the next sample, as the PX4 import's does, and says so. Six hours of held readings would
// be 8.6 million ticks (~1.4 GB) of a vehicle that was not logging.
TEST(DataflashImport, AnImuGapCostsNoTicksAndIsWarned) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  const uint64_t hole_us = 60000000;  // a minute: the old grid would hold 24,000 ticks through it
  for (uint64_t start : {uint64_t{1000000}, 1000000 + hole_us}) {
    for (int k = 0; k <= 400; ++k) {  // 1 s at 400 Hz on either side of the hole
      w.write(ids::kImu, {start + uint64_t(2500 * k), 0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
    }
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "gap.bin", {});
  ASSERT_EQ(imp.flight.ticks.size(), 802u);
  EXPECT_EQ(imp.flight.ticks[400].frame.t_us, 2000000u);
  EXPECT_EQ(imp.flight.ticks[401].frame.t_us, 1000000 + hole_us);  // restarted at the next sample
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) {
    return s.find("IMU gap of 59.000 s after TimeUS 2.000 s") != std::string::npos;
  })) << ::testing::PrintToString(ws);
}

// The longest flight an import takes (max_duration_s) is counted in time the ticks cover: the
// IMU span less its gaps, since a gap costs nothing.
TEST(DataflashImport, TheDurationLimitCountsTheTimeTheTicksCover) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  for (uint64_t start : {uint64_t{1000000}, uint64_t{61000000}}) {
    for (int k = 0; k <= 400; ++k) {
      w.write(ids::kImu, {start + uint64_t(2500 * k), 0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
    }
  }
  ArdupilotImportOptions opt;
  opt.max_duration_s = 3.0;  // the span is 61 s, the samples cover 2 s
  EXPECT_EQ(import_ardupilot(w.bytes(), "gap.bin", opt).flight.ticks.size(), 802u);
  opt.max_duration_s = 1.5;
  try {
    (void)import_ardupilot(w.bytes(), "gap.bin", opt);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gap.bin: the IMU samples cover 2.0"), std::string::npos) << e.what();
  }
}

TEST(DataflashImport, SlowImuIsHeldAndItsRateWarned) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  for (int k = 0; k <= 50; ++k) {  // 50 Hz
    w.write(ids::kImu, {uint64_t(20000 * k), 0, double(k), 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 50, 50});
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "s.bin", {});
  ASSERT_EQ(imp.flight.ticks.size(), 401u);
  EXPECT_EQ(imp.flight.ticks[7].frame.imu.gyro_body_radps[0], 0.0f);  // held from t = 0
  EXPECT_EQ(imp.flight.ticks[8].frame.imu.gyro_body_radps[0], 1.0f);  // the sample at 20 ms
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) { return s.find("50 Hz") != std::string::npos; }));
}

TEST(DataflashImport, LogWithoutImuIsAnErrorSayingWhatWasExpected) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kMsg, {uint64_t{0}, "ArduCopter V4.5.7"});
  try {
    (void)import_ardupilot(w.bytes(), "noimu.bin", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("noimu.bin: no IMU"), std::string::npos) << e.what();
  }
}

TEST(DataflashImport, RoverOptionOverridesTheFirmwareString) {
  ArdupilotImportOptions opt;
  opt.rover = true;
  const ArdupilotImport imp = import_ardupilot(small_log(true).bytes(), "r.bin", opt);
  EXPECT_EQ(imp.flight.vehicle, ImportedVehicle::kRover);
  EXPECT_EQ(imp.flight.ticks.size(), 51u);  // 1 s at 50 Hz
  const auto& ws = imp.flight.warnings;
  EXPECT_TRUE(std::any_of(ws.begin(), ws.end(), [](const std::string& s) { return s.find("ArduCopter") != std::string::npos; }));
}

bool has_warning(const ArdupilotImport& imp, const std::string& part) {
  const auto& ws = imp.flight.warnings;
  return std::any_of(ws.begin(), ws.end(), [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

void write_imu(DataflashWriter& w, uint64_t t_us) {
  w.write(ids::kImu, {t_us, 0, 0.0, 0.0, 0.0, 0.0, 0.0, -9.8, 0, 0, 25.0, 1, 1, 400, 400});
}

void write_gps(DataflashWriter& w, uint64_t t_us) {
  w.write(ids::kGps, {t_us, 0, 3, 0, 0, 10, 0.8, rvp::test::kOriginLatDeg, rvp::test::kOriginLngDeg, 488.0, 0.0, 0.0,
                      0.0, 0.0, 1});
}

// The reviewer's finding: one flipped bit (48) in one IMU TimeUS of rover_square.bin put that
// sample 78 h ahead; every later sample then "went back in time" and was dropped (1999 of them)
// and the log spanned 281475016 s, which `rvplayer replay` refuses. DataFlash has no checksum,
// so a damaged time is read as any other: the sample off its stream's timeline is dropped and
// counted, and the flight keeps every other sample and its own span. With
// RVP_DATAFLASH_FIXTURE_DIR set, the damaged copy is left there as rover_square_flipped.bin (the
// CLI test imports and replays it).
TEST(DataflashImport, OneFlippedTimeBitCostsOneSampleNotTheRestOfTheFlight) {
  const Flown& f = rover_flight();
  std::vector<uint64_t> imu_at;
  dataflash::read_dataflash(f.bin, "r.bin", [&](const dataflash::MessageView& m) {
    if (m.name() == "IMU") imu_at.push_back(m.offset());
  });
  ASSERT_GT(imu_at.size(), 1000u);
  std::vector<uint8_t> bin = f.bin;
  bin[imu_at[imu_at.size() / 2] + 3 + 6] ^= 0x01;  // TimeUS (the first field, after the 3-byte header), bit 48
  if (const char* keep = std::getenv("RVP_DATAFLASH_FIXTURE_DIR")) write_file(std::string(keep) + "/rover_square_flipped.bin", bin);
  const ArdupilotImport imp = import_ardupilot(bin, "flipped.bin", {});
  EXPECT_EQ(imp.streams.imu.size(), imu_at.size() - 1);
  ASSERT_EQ(imp.flight.ticks.size(), f.rec.ticks.size());  // the grid goes on through the lost sample
  EXPECT_EQ(imp.flight.ticks.back().frame.t_us, f.rec.ticks.back().frame.t_us);
  EXPECT_TRUE(has_warning(imp, "1 sensor/estimate/output samples had a TimeUS off their stream's timeline"))
      << ::testing::PrintToString(imp.flight.warnings);
  EXPECT_TRUE(has_warning(imp, ": IMU 1 (the first at TimeUS 2814"));
  EXPECT_FALSE(has_warning(imp, "back in time"));
  EXPECT_FALSE(has_warning(imp, "IMU gap"));
}

// Damaged times wherever they fall: the first IMU sample, one mid-flight and the last one 2^48 us
// late, a GPS fix 99 s early (its high bytes cleared), a MODE 78 h late; and an IMU sample 0.3 s
// late, less than a jump (0.5 s): it is ahead of both neighbours and costs itself only, not the
// 119 samples after it that the old rule dropped as "back in time" until time caught up.
TEST(DataflashImport, DamagedTimesAreDroppedWhereverTheyFall) {
  constexpr uint64_t kFlip = uint64_t{1} << 48;
  constexpr uint64_t kT0 = 100000000;  // 100 s after boot
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  w.write(ids::kMsg, {uint64_t{0}, "ArduCopter V4.5.7"});
  for (int k = 0; k <= 800; ++k) {  // 2 s at 400 Hz
    const uint64_t t = kT0 + uint64_t(2500 * k);
    write_imu(w, k == 0 || k == 400 || k == 800 ? t + kFlip : k == 600 ? t + 300000 : t);
    if (k % 80 == 0) write_gps(w, k == 160 ? uint64_t{1000000} : t);  // 5 Hz
    if (k == 200) w.write(ids::kMode, {t, 5, 5, 2});
    if (k == 240) w.write(ids::kMode, {t + kFlip, 3, 3, 2});
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "d.bin", {});
  ASSERT_EQ(imp.flight.ticks.size(), 799u);  // samples 1..799 on the 400 Hz grid
  EXPECT_EQ(imp.flight.ticks.front().frame.t_us, kT0 + 2500);
  EXPECT_EQ(imp.flight.ticks.back().frame.t_us, kT0 + 799 * 2500);
  EXPECT_EQ(imp.streams.imu.size(), 797u);  // 801 less the 4 damaged
  EXPECT_EQ(imp.streams.gps.size(), 10u);
  EXPECT_TRUE(has_warning(imp, "4 sensor/estimate/output samples had a TimeUS off their stream's timeline"))
      << ::testing::PrintToString(imp.flight.warnings);
  EXPECT_TRUE(has_warning(imp, "IMU 3 (the first at TimeUS 281475076.711 s), GPS 1 (the first at TimeUS 1.000 s)"));
  EXPECT_TRUE(has_warning(imp, "1 sensor/estimate/output samples went back in time (or ahead of both neighbours)"));
  ASSERT_EQ(imp.flight.events.size(), 1u);
  EXPECT_EQ(imp.flight.events[0].t_us, kT0 + 500000);
  EXPECT_TRUE(has_warning(imp, "1 events timed more than 60 s outside the IMU samples (the first: mode change at 281475077.311 s"));
}

// What the rule must leave alone: a log starting 3 h after boot, a 30 s pause of the whole log,
// a GPS silent for 40 s (200 of its intervals) in the middle of the IMU's second stretch, and a
// fix alone before the log's first IMU sample (GPS is logged from boot, the IMU from arming).
TEST(DataflashImport, PausesSilencesAndALateStartAreNoDamage) {
  constexpr uint64_t kT0 = 3ull * 3600 * 1000000;
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  size_t fixes = 0;
  for (uint64_t start : {kT0, uint64_t{kT0 + 31000000}}) {
    for (uint64_t k = 0; k <= 40000; ++k) {  // 100 s at 400 Hz (but only 1 s of it before the pause)
      const uint64_t t = start + 2500 * k;
      if (start == kT0 && t > kT0 + 1000000) break;
      write_imu(w, t);
      const bool gps_silent = t > kT0 + 40000000 && t < kT0 + 80000000;
      if (k % 80 == 0 && !gps_silent) {
        write_gps(w, t);
        ++fixes;
      }
    }
  }
  const ArdupilotImport imp = import_ardupilot(w.bytes(), "late.bin", {});
  EXPECT_EQ(imp.streams.gps.size(), fixes);
  EXPECT_EQ(imp.streams.imu.size(), 401u + 40001u);
  ASSERT_EQ(imp.flight.ticks.size(), 401u + 40001u);
  EXPECT_EQ(imp.flight.ticks.front().frame.t_us, kT0);
  EXPECT_FALSE(has_warning(imp, "timeline")) << ::testing::PrintToString(imp.flight.warnings);
  EXPECT_FALSE(has_warning(imp, "back in time"));
  EXPECT_TRUE(has_warning(imp, "IMU gap of 30.000 s"));
}

// A log whose samples, once the damaged times are left out, still span more than a replay takes
// (6 h, gaps included) is refused with its span; it was imported (its samples cover 2 s) and
// only `rvplayer replay` said it could not run it.
TEST(DataflashImport, ALogStillSpanningMoreThanAReplayTakesIsRefusedSayingSo) {
  DataflashWriter w;
  rvp::test::define_ardupilot_formats(w);
  for (uint64_t start : {uint64_t{1000000}, uint64_t{1000000 + 7ull * 3600 * 1000000}}) {
    for (uint64_t k = 0; k <= 400; ++k) write_imu(w, start + 2500 * k);
  }
  try {
    (void)import_ardupilot(w.bytes(), "long.bin", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("long.bin: the IMU samples span 25201.0 s (7.0 h) from TimeUS 1.000 s to 25202.000 s"),
              std::string::npos) << m;
    EXPECT_NE(m.find("more than the 21600 s (6.0 h) a replay covers"), std::string::npos) << m;
  }
}

TEST(DataflashImport, TheFirmwareStringSaysWhatTheVehicleIs) {
  const auto logged = [](const char* firmware) {
    DataflashWriter w;
    rvp::test::define_ardupilot_formats(w);
    if (firmware != nullptr) w.write(ids::kMsg, {uint64_t{0}, firmware});
    write_imu(w, 1000000);
    write_imu(w, 1002500);
    return import_ardupilot(w.bytes(), "v.bin", {}).logged_vehicle;
  };
  EXPECT_EQ(logged("ArduCopter V4.5.7 (abc)").kind, LoggedKind::kMulticopter);
  EXPECT_EQ(logged("ArduCopter V4.5.7 (abc)").source, "firmware 'ArduCopter V4.5.7 (abc)'");
  EXPECT_EQ(logged("ArduRover V4.5.1").kind, LoggedKind::kRover);
  EXPECT_EQ(logged("APMrover2 V3.4.2").kind, LoggedKind::kRover);
  EXPECT_EQ(logged("ArduPlane V4.5.0").kind, LoggedKind::kOther);
  EXPECT_EQ(logged(nullptr).kind, LoggedKind::kUnknown);
  EXPECT_EQ(logged_vehicle_conflict(logged("ArduCopter V4.5.7"), ImportedVehicle::kRover),
            "the log says it is a copter (firmware 'ArduCopter V4.5.7'), not a rover");
  EXPECT_EQ(logged_vehicle_conflict(logged("ArduCopter V4.5.7"), ImportedVehicle::kQuad), "");
  EXPECT_EQ(logged_vehicle_conflict(logged("ArduPlane V4.5.0"), ImportedVehicle::kQuad),
            "the log says it is a plane (firmware 'ArduPlane V4.5.0'), not a quad");
  EXPECT_EQ(logged_vehicle_conflict(logged(nullptr), ImportedVehicle::kRover), "");
}

}  // namespace
}  // namespace rvp::importers
