// The PX4 importer end to end and piece by piece:
//   - a field-simulator flight (scenarios/quad_square.txtpb) written as a PX4 ULog
//     (ulog_flight_fixture.hpp) imports back onto the same 400 Hz ticks: sensors exact or to
//     float precision, the estimate within its resampling error (50 Hz position, 100 Hz
//     attitude), the autopilot's mode, arming and mission events at their times;
//   - write_onboard_log's onboard.rvlog of it decodes (host_tools/logfile) with the same events;
//   - parameters map by name with their unit conversion and old values, the rest is listed;
//   - a slow IMU is held and warned, PWM outputs are normalised, unmapped modes and topics are
//     warned, a log without IMU is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/px4_import.hpp"
#include "host_tools/importers/px4_param_map.hpp"
#include "host_tools/importers/timeline.hpp"
#include "host_tools/importers/ulog_reader.hpp"
#include "host_tools/logfile/log_file.hpp"
#include "tests/core/logger/model_trajectory.hpp"
#include "tests/host_tools/importers/ulog_flight_fixture.hpp"

namespace rvp::importers {
namespace {

using core::Event;
using core::EventKind;
using test::FlightUlogWriter;
using test::UlogPayload;
using test::UlogWriter;

const test::RecordingTap& square_flight() {
  static const test::RecordingTap flight =
      test::fly_recorded(std::string(RVP_SCENARIO_DIR) + "/quad_square.txtpb");
  return flight;
}

const ImportedFlight& imported_square() {
  static const ImportedFlight f = [] {
    const std::vector<uint8_t> bytes = test::flight_to_ulog(square_flight());
    // The fuzz target's seed (tests/fuzz/CMakeLists.txt): RVP_ULOG_SEED_DIR=dir saves the file.
    if (const char* dir = std::getenv("RVP_ULOG_SEED_DIR")) {
      std::ofstream(std::string(dir) + "/quad_square.ulg", std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
    const UlogFile log = parse_ulog(bytes, "square.ulg");
    return import_px4(log, Px4ImportOptions{});
  }();
  return f;
}

bool has_warning(const ImportedFlight& f, const std::string& part) {
  return std::any_of(f.warnings.begin(), f.warnings.end(),
                     [&](const std::string& w) { return w.find(part) != std::string::npos; });
}

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }

std::vector<Event> of_kinds(const std::vector<Event>& all, std::initializer_list<EventKind> kinds) {
  std::vector<Event> out;
  for (const Event& e : all) {
    if (std::find(kinds.begin(), kinds.end(), e.kind) != kinds.end()) out.push_back(e);
  }
  return out;
}

TEST(Px4Import, AFieldsimFlightImportsOntoItsOwnTicks) {
  const auto& orig = square_flight().ticks;
  const ImportedFlight& f = imported_square();
  ASSERT_GT(orig.size(), 20000u);
  ASSERT_EQ(f.ticks.size(), orig.size());
  double pos_err = 0, vel_err = 0, ang_err = 0, baro_err = 0, gps_err = 0, pos_sq = 0, vel_sq = 0;
  test::LoggedCalibration cal;  // the flight's calibration so far, in PX4's logged readings
  bool calibrated = false;
  size_t next_event = 0;
  const auto& events = square_flight().events;
  for (size_t k = 0; k < orig.size(); ++k) {
    const test::RecordedTick& o = orig[k];
    const ImportedTick& t = f.ticks[k];
    ASSERT_EQ(t.frame.t_us, FlightUlogWriter::kBootUs + o.frame.t_us) << k;
    for (; next_event < events.size() && events[next_event].t_us <= o.frame.t_us; ++next_event) {
      if (events[next_event].kind != EventKind::kParamSet) continue;
      cal.note(events[next_event].param_set.name, events[next_event].param_set.new_value);
      calibrated = calibrated || (std::string(events[next_event].param_set.name).rfind("INS_ACCOFFS_", 0) == 0 &&
                                  events[next_event].param_set.new_value != 0.0f);
    }
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(t.frame.imu.gyro_body_radps[i], o.frame.imu.gyro_body_radps[i]) << k;
      ASSERT_EQ(t.frame.imu.accel_body_mps2[i], cal.corrected_accel_mps2(o.frame.imu, i)) << k;
      pos_sq += std::pow(t.estimate.pos_ned_m[i] - o.estimate.pos_ned_m[i], 2.0);
      vel_sq += std::pow(t.estimate.vel_ned_mps[i] - o.estimate.vel_ned_mps[i], 2.0);
      pos_err = std::max(pos_err, double(std::fabs(t.estimate.pos_ned_m[i] - o.estimate.pos_ned_m[i])));
      vel_err = std::max(vel_err, double(std::fabs(t.estimate.vel_ned_mps[i] - o.estimate.vel_ned_mps[i])));
      ang_err = std::max(ang_err, std::fabs(wrap_pi(t.estimate.euler_rad[i] - o.estimate.euler_rad[i])));
      ASSERT_EQ(t.estimate.rates_body_radps[i], o.frame.imu.gyro_body_radps[i]) << k;  // no angular-velocity topic
    }
    for (int m = 0; m < 4; ++m) ASSERT_EQ(t.command.motor[m], o.cmd.motor[m]) << k;
    ASSERT_EQ(t.frame.gps.fresh, o.frame.gps.fresh) << k;
    ASSERT_EQ(t.frame.baro.fresh, o.frame.baro.fresh) << k;
    ASSERT_EQ(t.frame.mag.fresh, o.frame.mag.fresh) << k;
    if (o.frame.gps.fresh) {
      EXPECT_EQ(t.frame.gps.has_fix, o.frame.gps.has_fix) << k;
      EXPECT_EQ(t.frame.gps.num_sats, o.frame.gps.num_sats) << k;
      for (int i = 0; i < 3; ++i) {
        gps_err = std::max(gps_err, double(std::fabs(t.frame.gps.pos_ned_m[i] - o.frame.gps.pos_ned_m[i])));
        EXPECT_EQ(t.frame.gps.vel_ned_mps[i], o.frame.gps.vel_ned_mps[i]) << k;
      }
    }
    if (o.frame.baro.fresh) baro_err = std::max(baro_err, double(std::fabs(t.frame.baro.alt_m - o.frame.baro.alt_m)));
    if (o.frame.mag.fresh) {
      for (int i = 0; i < 3; ++i) EXPECT_EQ(t.frame.mag.field_body_ga[i], cal.corrected_field_ga(o.frame.mag, i)) << k;
    }
  }
  EXPECT_TRUE(calibrated) << "the fixture flight has no accelerometer calibration: the check above is vacuous";
  // Flat-earth round trip of double lat/lon: float precision of the metres.
  EXPECT_LT(gps_err, 1e-3);
  // Resampling: position and velocity logged at 50 Hz, attitude at 100 Hz, interpolated to 400 Hz.
  // The estimate steps where a GPS reading is fused (5 Hz); a 50 Hz log cannot say where in its
  // 20 ms the step was, so the worst tick is off by up to a step, the typical one by far less.
  const double n = 3.0 * static_cast<double>(orig.size());
  printf("estimate resampling error: position rms %.4f max %.3f m, velocity rms %.4f max %.3f m/s, attitude max %.4f rad\n",
         std::sqrt(pos_sq / n), pos_err, std::sqrt(vel_sq / n), vel_err, ang_err);
  EXPECT_LT(std::sqrt(pos_sq / n), 0.01);
  EXPECT_LT(pos_err, 0.3);
  EXPECT_LT(std::sqrt(vel_sq / n), 0.02);
  EXPECT_LT(vel_err, 0.3);
  EXPECT_LT(ang_err, 0.01);
  // The barometer is zeroed on the estimate at its first reading: off by the estimate's error then.
  EXPECT_LT(baro_err, 0.5);
  EXPECT_TRUE(has_warning(f, "local NED origin: vehicle_local_position reference"));
}

TEST(Px4Import, TheFlightsModeArmingAndMissionEventsComeBackAtTheirTimes) {
  const ImportedFlight& f = imported_square();
  const std::vector<Event> want = of_kinds(square_flight().events, {EventKind::kModeChange, EventKind::kArm});
  const std::vector<Event> got = of_kinds(f.events, {EventKind::kModeChange, EventKind::kArm});
  ASSERT_GE(want.size(), 3u);  // AUTO, arm, disarm at least
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(got[i].kind, want[i].kind) << i;
    EXPECT_EQ(got[i].t_us, want[i].t_us + FlightUlogWriter::kBootUs) << i;
    if (want[i].kind == EventKind::kModeChange) {
      EXPECT_EQ(got[i].mode_change.new_mode, want[i].mode_change.new_mode) << i;
    } else {
      EXPECT_EQ(got[i].arm.armed, want[i].arm.armed) << i;
    }
  }
  const std::vector<Event> items_want = of_kinds(square_flight().events, {EventKind::kMissionItem});
  const std::vector<Event> items_got = of_kinds(f.events, {EventKind::kMissionItem});
  ASSERT_EQ(items_got.size(), items_want.size());
  for (size_t i = 0; i < items_want.size(); ++i) {
    const core::MissionItemEvent& a = items_got[i].mission;
    const core::MissionItemEvent& b = items_want[i].mission;
    EXPECT_EQ(items_got[i].t_us, f.ticks.front().frame.t_us);
    EXPECT_EQ(a.seq, b.seq);
    EXPECT_EQ(a.count, b.count);
    EXPECT_EQ(a.cmd, b.cmd);
    // navigator_mission_item's latitude/longitude are float32 degrees: ~0.4 m at 47 deg.
    EXPECT_NEAR(a.x_m, b.x_m, 0.6) << i;
    EXPECT_NEAR(a.y_m, b.y_m, 0.6) << i;
    EXPECT_NEAR(a.z_m, b.z_m, 1e-4) << i;
  }
  std::vector<Event> cur_want;
  for (const Event& e : of_kinds(square_flight().events, {EventKind::kMissionCurrent})) {
    if (e.mission.seq < items_want.size()) cur_want.push_back(e);
  }
  const std::vector<Event> cur_got = of_kinds(f.events, {EventKind::kMissionCurrent});
  ASSERT_EQ(cur_got.size(), cur_want.size());
  for (size_t i = 0; i < cur_want.size(); ++i) {
    EXPECT_EQ(cur_got[i].mission.seq, cur_want[i].mission.seq);
    EXPECT_EQ(cur_got[i].t_us, cur_want[i].t_us + FlightUlogWriter::kBootUs);
  }
  // The fixture's initial parameters: PX4's MPC_XY_VEL_P_ACC default differs from ours.
  const std::vector<Event> sets = of_kinds(f.events, {EventKind::kParamSet});
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_STREQ(sets[0].param_set.name, "PSC_VELXY_P");
  EXPECT_FLOAT_EQ(sets[0].param_set.old_value, 2.0f);
  EXPECT_FLOAT_EQ(sets[0].param_set.new_value, 1.8f);
  EXPECT_NE(std::find(f.unmapped_params.begin(), f.unmapped_params.end(), "SYS_AUTOSTART=4001 initial"),
            f.unmapped_params.end());
}

// Offsets of the messages of a ULog image (after the 16-byte header).
std::vector<size_t> message_offsets(const std::vector<uint8_t>& b) {
  std::vector<size_t> out;
  for (size_t p = 16; p + 3 <= b.size(); p += 3u + b[p] + 256u * b[p + 1]) out.push_back(p);
  return out;
}

TEST(Px4Import, ACorruptMessageMidFlightCostsOnlyTheStretchToTheNextSync) {
  std::vector<uint8_t> bytes = test::flight_to_ulog(square_flight());
  const std::vector<size_t> msgs = message_offsets(bytes);
  const size_t bad = msgs[msgs.size() / 2];
  bytes[bad] = 0xFF;  // its size now runs 64 KiB on, through the following messages
  bytes[bad + 1] = 0xFF;
  const UlogFile log = parse_ulog(bytes, "corrupt.ulg");
  ASSERT_EQ(log.stats.resync_offsets.size(), 1u);
  EXPECT_EQ(log.stats.resync_offsets[0], bad);
  const ImportedFlight f = import_px4(log, Px4ImportOptions{});
  EXPECT_TRUE(has_warning(f, "corrupt message at byte " + std::to_string(bad)));
  const auto& orig = square_flight().ticks;
  // At most the second up to the next sync message is lost; the ticks around it are the flight's.
  EXPECT_GE(f.ticks.size(), orig.size() - 400);
  EXPECT_LE(f.ticks.size(), orig.size());  // a gap under 0.5 s is held over, not cut out
  const ImportedTick& last = f.ticks.back();
  EXPECT_EQ(last.frame.t_us, FlightUlogWriter::kBootUs + orig.back().frame.t_us);
  test::LoggedCalibration cal;  // all of the flight's calibration is set long before its end
  for (const Event& e : square_flight().events) {
    if (e.kind == EventKind::kParamSet) cal.note(e.param_set.name, e.param_set.new_value);
  }
  EXPECT_EQ(last.frame.imu.accel_body_mps2[2], cal.corrected_accel_mps2(orig.back().frame.imu, 2));
  EXPECT_EQ(of_kinds(f.events, {EventKind::kArm}).size(), 2u);
}

// The reviewer's finding: 300 random byte changes in quad_square.ulg made a few timestamps
// hours to centuries late; sorted into place they stretched the import to 1.8e13 s (and its
// summary's seconds overflowed an int). ULog has no checksum: a sample off its topic's timeline
// is damage, dropped and counted, and so is an event timed far outside the sensor samples. The
// damage here: one sensor_combined sample 2^40 us late mid-flight, two adjacent ones 2^44 us late
// (a bit stuck over two messages), the last one 2^62 us late, and a vehicle_status 2^40 us late.
// With RVP_ULOG_SEED_DIR set, the damaged copy is left there as quad_square_damaged.ulg (the CLI
// test imports and replays it).
TEST(Px4Import, DamagedTimestampsCostTheirSamplesNotTheFlightsSpan) {
  std::vector<uint8_t> bytes = test::flight_to_ulog(square_flight());
  std::vector<size_t> imu, status;
  for (size_t p : message_offsets(bytes)) {
    if (bytes[p + 2] != 'D') continue;
    const unsigned id = bytes[p + 3] + 256u * bytes[p + 4];
    if (id == FlightUlogWriter::kImu) imu.push_back(p);
    if (id == FlightUlogWriter::kStatus) status.push_back(p);
  }
  ASSERT_GT(imu.size(), 3000u);
  ASSERT_GT(status.size(), 2u);
  const auto timestamp_byte = [&](size_t msg, int k) -> uint8_t& { return bytes[msg + 5 + static_cast<size_t>(k)]; };
  timestamp_byte(imu[1000], 5) ^= 0x01;  // + 2^40 us
  timestamp_byte(imu[2000], 5) ^= 0x10;  // + 2^44 us, twice
  timestamp_byte(imu[2001], 5) ^= 0x10;
  timestamp_byte(imu.back(), 7) ^= 0x40;  // + 2^62 us
  timestamp_byte(status[1], 5) ^= 0x01;
  if (const char* dir = std::getenv("RVP_ULOG_SEED_DIR")) {
    std::ofstream(std::string(dir) + "/quad_square_damaged.ulg", std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  const ImportedFlight f = import_px4(parse_ulog(bytes, "damaged.ulg"), Px4ImportOptions{});
  const ImportedFlight& whole = imported_square();
  ASSERT_EQ(f.ticks.size(), whole.ticks.size() - 1);  // the grid goes on through the lost samples
  EXPECT_EQ(f.ticks.front().frame.t_us, whole.ticks.front().frame.t_us);
  EXPECT_EQ(f.ticks.back().frame.t_us, whole.ticks[whole.ticks.size() - 2].frame.t_us);
  EXPECT_TRUE(has_warning(f, "4 samples had a timestamp off their topic's timeline")) << ::testing::PrintToString(f.warnings);
  EXPECT_TRUE(has_warning(f, ": sensor_combined 4 (the first at 1099519.128 s)"));
  EXPECT_FALSE(has_warning(f, "sensor_combined gap"));
  EXPECT_TRUE(has_warning(f, "events timed more than 60 s outside the sensor_combined samples (the first: "));
  for (const Event& e : f.events) {
    EXPECT_GE(e.t_us + kEventMarginUs, f.ticks.front().frame.t_us);
    EXPECT_LE(e.t_us, f.ticks.back().frame.t_us + kEventMarginUs);
  }
}

TEST(Px4Import, TheOnboardLogOfAnImportedFlightDecodesWithItsEvents) {
  const ImportedFlight& f = imported_square();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rvp_ulog_import_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "onboard.rvlog").string();
  write_onboard_log(f, test::synthetic_quad_model(), path);
  const logfile::LogFile log = logfile::load_log(path);
  EXPECT_EQ(log.stats.undecodable, 0u);
  std::vector<const proto::LogEvent*> events;
  uint64_t states = 0;
  for (const logfile::LogEntry& e : log.records) {
    if (e.record.has_event()) events.push_back(&e.record.event());
    states += e.record.has_state() ? 1u : 0u;
  }
  EXPECT_GT(states, 10u);
  ASSERT_EQ(events.size(), f.events.size());
  for (size_t i = 0; i < events.size(); ++i) {
    const Event& want = f.events[i];
    EXPECT_EQ(events[i]->t_us(), want.t_us) << i;
    switch (want.kind) {
      case EventKind::kParamSet:
        ASSERT_TRUE(events[i]->has_param_set()) << i;
        EXPECT_EQ(events[i]->param_set().name(), want.param_set.name);
        EXPECT_EQ(events[i]->param_set().new_value(), want.param_set.new_value);
        break;
      case EventKind::kModeChange:
        ASSERT_TRUE(events[i]->has_mode_change()) << i;
        break;
      case EventKind::kArm:
        ASSERT_TRUE(events[i]->has_arm()) << i;
        EXPECT_EQ(events[i]->arm().armed(), want.arm.armed);
        break;
      case EventKind::kMissionItem:
      case EventKind::kMissionCurrent:
        ASSERT_TRUE(events[i]->has_mission_item()) << i;
        EXPECT_EQ(events[i]->mission_item().seq(), want.mission.seq);
    }
  }
  std::filesystem::remove_all(dir);
}

// A minimal log's definitions; add_imu_samples() logs sensor_combined from t = 1 s.
UlogWriter imu_log() {
  UlogWriter w;
  w.flag_bits();
  w.format("sensor_combined:uint64_t timestamp;float[3] gyro_rad;float[3] accelerometer_m_s2;");
  w.format("vehicle_status:uint64_t timestamp;uint8_t nav_state;uint8_t arming_state;");
  w.format("actuator_outputs:uint64_t timestamp;uint32_t noutputs;float[16] output;");
  w.format("cpuload:uint64_t timestamp;float load;");
  return w;
}

void add_imu_samples(UlogWriter* w, double imu_hz, int n) {
  w->add_logged(0, 0, "sensor_combined");
  for (int i = 0; i < n; ++i) {
    UlogPayload p;
    p.u64(1000000 + static_cast<uint64_t>(std::llround(i * 1e6 / imu_hz)));
    p.f32(static_cast<float>(i)).f32(0).f32(0).f32(0).f32(0).f32(-9.81f);
    w->data(0, p);
  }
}

TEST(Px4Import, ParametersMapByNameWithUnitsAndTheirOldValues) {
  UlogWriter w = imu_log();
  w.param_float("MPC_XY_CRUISE", 8.0f);     // m/s -> WPNAV_SPEED cm/s
  w.param_float("MC_ROLLRATE_P", 0.135f);   // = our default: no event
  w.param_float("EKF2_GPS_DELAY", 110.0f);  // no counterpart
  add_imu_samples(&w, 400, 400);
  w.param_float("MPC_XY_CRUISE", 10.0f);
  w.param_float("MPC_TILTMAX_AIR", 35.0f);  // deg -> ANGLE_MAX cdeg
  w.param_int("COM_RC_LOSS_T", 1);
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "params.ulg"), {});
  const std::vector<Event> sets = of_kinds(f.events, {EventKind::kParamSet});
  ASSERT_EQ(sets.size(), 3u);
  EXPECT_STREQ(sets[0].param_set.name, "WPNAV_SPEED");
  EXPECT_EQ(sets[0].t_us, 1000000u);
  EXPECT_EQ(sets[0].param_set.old_value, 500.0f);
  EXPECT_EQ(sets[0].param_set.new_value, 800.0f);
  EXPECT_STREQ(sets[1].param_set.name, "WPNAV_SPEED");
  EXPECT_EQ(sets[1].param_set.old_value, 800.0f);
  EXPECT_EQ(sets[1].param_set.new_value, 1000.0f);
  EXPECT_EQ(sets[1].t_us, 1000000u + 399u * 2500u);  // the last data before the change
  EXPECT_STREQ(sets[2].param_set.name, "ANGLE_MAX");
  EXPECT_EQ(sets[2].param_set.new_value, 3500.0f);
  EXPECT_EQ(f.unmapped_params.size(), 2u);
  EXPECT_EQ(f.unmapped_params[0], "EKF2_GPS_DELAY=110 initial");
  EXPECT_EQ(f.unmapped_params[1], "COM_RC_LOSS_T=1 at 1.997 s");
  // The rover's table: NAV_ACC_RAD is WP_RADIUS in metres there, WPNAV_RADIUS in cm for the quad.
  EXPECT_EQ(map_px4_param("NAV_ACC_RAD", 2.5, ImportedVehicle::kRover)->name, "WP_RADIUS");
  EXPECT_EQ(map_px4_param("NAV_ACC_RAD", 2.5, ImportedVehicle::kRover)->value, 2.5);
  EXPECT_EQ(map_px4_param("NAV_ACC_RAD", 2.5, ImportedVehicle::kQuad)->value, 250.0);
  EXPECT_FALSE(map_px4_param("MPC_XY_CRUISE", 5.0, ImportedVehicle::kRover).has_value());
}

TEST(Px4Import, ASlowImuIsHeldOnTheGridAndWarned) {
  UlogWriter w = imu_log();
  add_imu_samples(&w, 200, 100);
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "slow.ulg"), {});
  ASSERT_EQ(f.ticks.size(), 199u);  // 1 s .. 1.495 s at 2.5 ms
  for (size_t k = 0; k < f.ticks.size(); ++k) {
    EXPECT_EQ(f.ticks[k].frame.imu.gyro_body_radps[0], static_cast<float>(k / 2)) << k;
  }
  EXPECT_TRUE(has_warning(f, "sensor_combined logged at 200.0 Hz, held (zero-order) onto the 400.0 Hz"));
}

TEST(Px4Import, AnImuGapGetsNoTicksAndAWarning) {
  UlogWriter w = imu_log();
  w.add_logged(0, 0, "sensor_combined");
  for (const uint64_t t0 : {uint64_t{1000000}, uint64_t{11000000}}) {  // 10 s without IMU (a corrupt stretch)
    for (uint64_t i = 0; i < 40; ++i) w.data(0, UlogPayload().u64(t0 + 2500 * i).f32(1).f32(0).f32(0).f32(0).f32(0).f32(-9.81f));
  }
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "gap.ulg"), {});
  ASSERT_EQ(f.ticks.size(), 80u);  // not the 4000 the 10 s would hold
  EXPECT_EQ(f.ticks[39].frame.t_us, 1097500u);
  EXPECT_EQ(f.ticks[40].frame.t_us, 11000000u);
  EXPECT_TRUE(has_warning(f, "sensor_combined gap of 9.90"));
}

// A sensor_combined message of its timestamp only is damage (PX4 writes the whole struct): it adds
// no tick (decoded, it was an IMU sample of NaN readings 0.9 s later) and is named in the warnings.
TEST(Px4Import, ATruncatedImuMessageIsSkippedAndWarned) {
  UlogWriter w = imu_log();
  add_imu_samples(&w, 400, 40);
  w.data(0, UlogPayload().u64(2000000));
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "short.ulg"), {});
  EXPECT_EQ(f.ticks.size(), 40u);
  EXPECT_EQ(f.ticks.back().frame.t_us, 1097500u);
  EXPECT_TRUE(has_warning(f, "1 data messages shorter than their format (damaged) skipped"));
}

// IMU samples 0.49 s apart are no gap (> 0.5 s is), so 6 to 24 h of them asked for 8.6 to 34
// million ticks (~11 GB). As the ArduPilot import does, the time the samples cover is limited (6 h
// by default) and a longer log refused before any tick is built, naming the file and the span.
TEST(Px4Import, ALogCoveringMoreThanTheDurationLimitIsRefused) {
  auto slow_imu = [](double hours) {
    UlogWriter w = imu_log();
    w.add_logged(0, 0, "sensor_combined");
    for (uint64_t t = 1000000; t < 1000000 + static_cast<uint64_t>(hours * 3600e6); t += 490000) {
      w.data(0, UlogPayload().u64(t).f32(0).f32(0).f32(0).f32(0).f32(0).f32(-9.81f));
    }
    return w;
  };
  const UlogWriter seven_h = slow_imu(7.0);
  try {
    (void)import_px4(parse_ulog(seven_h.bytes, "long.ulg"), {});
    FAIL() << "no error";
  } catch (const UlogError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("long.ulg: the sensor_combined samples cover 25199."), std::string::npos) << m;
    EXPECT_NE(m.find("more than the 21600.0"), std::string::npos) << m;
  }
  const UlogWriter four_s = slow_imu(4.0 / 3600);  // 9 samples covering 3.92 s
  Px4ImportOptions opt;
  opt.max_duration_s = 3.0;
  EXPECT_THROW((void)import_px4(parse_ulog(four_s.bytes, "short.ulg"), opt), UlogError);
  opt.max_duration_s = 4.0;
  EXPECT_EQ(import_px4(parse_ulog(four_s.bytes, "short.ulg"), opt).ticks.size(), 1569u);  // 3.92 s / 2.5 ms + 1
}

// nav_cmd and arming_state are integers in PX4's formats; a hostile file may declare them float
// and log NaN or 1e30 (NaN also when the column is missing: the minimised fuzz input had nav_cmd
// renamed), whose cast to an integer was undefined (found by ulog_fuzz, UBSan). Such an
// item is not imported and such a state is not armed; the valid ones around them still are.
TEST(Px4Import, NonIntegerMissionCommandsAndArmingStatesAreNotImported) {
  UlogWriter w = imu_log();
  w.format("vehicle_status:uint64_t timestamp;uint8_t nav_state;float arming_state;");
  w.format("navigator_mission_item:uint64_t timestamp;uint16_t sequence_current;float nav_cmd;");
  add_imu_samples(&w, 400, 400);
  w.add_logged(0, 1, "vehicle_status");
  w.add_logged(0, 2, "navigator_mission_item");
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float arming[] = {2.0f, nan, 2.0f, 1e30f, 2.0f};  // 2: ARMING_STATE_ARMED
  const float nav_cmd[] = {16.0f, nan, 1e30f, -1.0f, 22.0f};
  for (uint16_t i = 0; i < 5; ++i) {
    const uint64_t t = 1100000u + 100000u * i;
    w.data(1, UlogPayload().u64(t).put<uint8_t>(3).f32(arming[i]));
    w.data(2, UlogPayload().u64(t).put<uint16_t>(i).f32(nav_cmd[i]));
  }
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "non_integer.ulg"), {});
  const std::vector<Event> arms = of_kinds(f.events, {EventKind::kArm});
  ASSERT_EQ(arms.size(), 5u);  // armed, not, armed, not, armed
  for (size_t i = 0; i < arms.size(); ++i) {
    EXPECT_EQ(arms[i].arm.armed, i % 2 == 0) << i;
    EXPECT_EQ(arms[i].t_us, 1100000u + 100000u * i) << i;
  }
  const std::vector<Event> items = of_kinds(f.events, {EventKind::kMissionItem});
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[0].mission.seq, 0u);
  EXPECT_EQ(items[0].mission.cmd, 16u);
  EXPECT_EQ(items[1].mission.seq, 4u);
  EXPECT_EQ(items[1].mission.cmd, 22u);
}

// Without mission_result, the item count is the highest seq + 1; a seq of 65535 made 65536,
// cast to uint16_t undefined (found by ulog_fuzz, UBSan; it came out as a count of 0 on x86-64).
TEST(Px4Import, AnItemAtTheLastSequenceNumberKeepsACount) {
  UlogWriter w = imu_log();
  w.format("navigator_mission_item:uint64_t timestamp;uint16_t sequence_current;uint16_t nav_cmd;");
  add_imu_samples(&w, 400, 400);
  w.add_logged(0, 1, "navigator_mission_item");
  w.data(1, UlogPayload().u64(1100000).put<uint16_t>(65535).put<uint16_t>(16));
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "last_seq.ulg"), {});
  const std::vector<Event> items = of_kinds(f.events, {EventKind::kMissionItem});
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].mission.seq, 65535u);
  EXPECT_EQ(items[0].mission.count, 65535u);
}

// A relative mission altitude is above home; z_m is above the NED origin (vehicle_local_position
// ref_alt, the EKF's reference), so home's height above it is added, as PX4's navigator does
// (home_position alt is AMSL). Without home_position, nothing to add: said in a warning.
UlogWriter relative_waypoint_log(bool with_home) {
  UlogWriter w = imu_log();
  w.format("vehicle_local_position:uint64_t timestamp;float x;float y;float z;float vx;float vy;float vz;"
           "double ref_lat;double ref_lon;float ref_alt;bool xy_global;uint8_t[3] _padding0;");
  w.format("home_position:uint64_t timestamp;double lat;double lon;float alt;float x;float y;float z;float yaw;"
           "bool valid_alt;bool valid_hpos;bool valid_lpos;bool manual_home;uint8_t[4] _padding0;");
  w.format("navigator_mission_item:uint64_t timestamp;uint16_t sequence_current;uint16_t nav_cmd;float latitude;"
           "float longitude;float altitude;bool altitude_is_relative;uint8_t[3] _padding0;");
  add_imu_samples(&w, 400, 400);
  w.add_logged(0, 1, "vehicle_local_position");
  w.add_logged(0, 2, "home_position");
  w.add_logged(0, 3, "navigator_mission_item");
  w.data(1, UlogPayload().u64(1000000).f32(0).f32(0).f32(0).f32(0).f32(0).f32(0).put<double>(47.397742)
                .put<double>(8.545594).f32(480.0f).u8(1).zeros(3));
  if (with_home) {
    w.data(2, UlogPayload().u64(1050000).put<double>(47.397742).put<double>(8.545594).f32(483.0f).f32(0).f32(0)
                  .f32(-3.0f).f32(0).u8(1).u8(1).u8(1).u8(0).zeros(4));
  }
  w.data(3, UlogPayload().u64(1100000).u16(0).u16(16).f32(47.397742f).f32(8.545594f).f32(20.0f).u8(1).zeros(3));
  w.data(3, UlogPayload().u64(1200000).u16(1).u16(16).f32(47.397742f).f32(8.545594f).f32(530.0f).u8(0).zeros(3));
  return w;
}

TEST(Px4Import, ARelativeMissionAltitudeIsMadeAboveTheOriginWithHomesAltitude) {
  const ImportedFlight f = import_px4(parse_ulog(relative_waypoint_log(true).bytes, "home.ulg"), {});
  const std::vector<Event> items = of_kinds(f.events, {EventKind::kMissionItem});
  ASSERT_EQ(items.size(), 2u);
  EXPECT_FLOAT_EQ(items[0].mission.z_m, 23.0f);  // 20 m above a home 3 m above the origin
  EXPECT_FLOAT_EQ(items[1].mission.z_m, 50.0f);  // AMSL 530 over the origin's 480: no home in it
  EXPECT_FALSE(has_warning(f, "home_position"));
  const ImportedFlight without = import_px4(parse_ulog(relative_waypoint_log(false).bytes, "nohome.ulg"), {});
  const std::vector<Event> as_before = of_kinds(without.events, {EventKind::kMissionItem});
  ASSERT_EQ(as_before.size(), 2u);
  EXPECT_FLOAT_EQ(as_before[0].mission.z_m, 20.0f);
  EXPECT_TRUE(has_warning(without, "no home_position: relative mission altitudes are taken as above the origin"));
  EXPECT_EQ(px4_imported_topics().count("home_position"), 1u);  // the CLI decodes only these
}

TEST(Px4Import, PwmOutputsAreNormalisedWithTheVehiclesRange) {
  for (const bool with_params : {true, false}) {
    UlogWriter w = imu_log();
    if (with_params) {
      w.param_int("PWM_MAIN_MIN", 1100);
      w.param_int("PWM_MAIN_MAX", 1900);
    }
    add_imu_samples(&w, 400, 10);
    w.add_logged(0, 1, "actuator_outputs");
    UlogPayload p;
    p.u64(1000000).put<uint32_t>(4).f32(1100).f32(1500).f32(1900).f32(2000);
    for (int i = 4; i < 16; ++i) p.f32(0);
    w.data(1, p);
    const ImportedFlight f = import_px4(parse_ulog(w.bytes, "pwm.ulg"), {});
    const core::ActuatorCommand& c = f.ticks.back().command;
    if (with_params) {
      EXPECT_FLOAT_EQ(c.motor[0], 0.0f);
      EXPECT_FLOAT_EQ(c.motor[1], 0.5f);
      EXPECT_FLOAT_EQ(c.motor[2], 1.0f);
      EXPECT_FLOAT_EQ(c.motor[3], 1.0f);  // clamped
      EXPECT_TRUE(has_warning(f, "normalised with PWM_MAIN_MIN/MAX"));
    } else {
      EXPECT_FLOAT_EQ(c.motor[0], 0.1f);
      EXPECT_FLOAT_EQ(c.motor[1], 0.5f);
      EXPECT_TRUE(has_warning(f, "assumed 1000..2000 us"));
    }
  }
}

TEST(Px4Import, UnmappedModesAndTopicsAreNamedInTheWarnings) {
  UlogWriter w = imu_log();
  add_imu_samples(&w, 400, 400);
  w.add_logged(0, 1, "vehicle_status");
  w.add_logged(0, 2, "cpuload");
  w.data(1, UlogPayload().u64(1100000).u8(3).u8(2));   // AUTO_MISSION, armed
  w.data(1, UlogPayload().u64(1200000).u8(10).u8(2));  // ACRO: none of ours
  w.data(1, UlogPayload().u64(1300000).u8(5).u8(1));   // AUTO_RTL, disarmed
  w.data(2, UlogPayload().u64(1100000).f32(0.3f));
  w.data(2, UlogPayload().u64(1200000).f32(0.3f));
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "modes.ulg"), {});
  const std::vector<Event> ev = of_kinds(f.events, {EventKind::kModeChange, EventKind::kArm});
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_EQ(ev[0].mode_change.new_mode, 3);  // AUTO
  EXPECT_EQ(ev[1].kind, EventKind::kArm);
  EXPECT_TRUE(ev[1].arm.armed);
  EXPECT_EQ(ev[2].mode_change.old_mode, 3);
  EXPECT_EQ(ev[2].mode_change.new_mode, 6);  // RTL
  EXPECT_EQ(ev[3].kind, EventKind::kArm);
  EXPECT_FALSE(ev[3].arm.armed);
  EXPECT_TRUE(has_warning(f, "PX4 mode ACRO has no mode of ours"));
  EXPECT_TRUE(has_warning(f, "topic cpuload: 2 messages not imported"));
  EXPECT_TRUE(has_warning(f, "no mission_result or navigator_mission_item"));
}

TEST(Px4Import, ARoverGetsFiftyHertzTicksThrottleSteeringAndRoverModes) {
  UlogWriter w = imu_log();
  w.format("actuator_motors:uint64_t timestamp;float[12] control;");
  w.format("actuator_servos:uint64_t timestamp;float[8] control;");
  w.format("vehicle_local_position:uint64_t timestamp;float x;float y;float z;float vx;float vy;float vz;");
  w.param_float("NAV_ACC_RAD", 3.0f);     // -> WP_RADIUS 3 m (ours: 2)
  w.param_float("MPC_XY_CRUISE", 3.0f);   // a multicopter parameter: unmapped for a rover
  add_imu_samples(&w, 400, 400);           // 1 s of IMU
  w.add_logged(0, 1, "vehicle_status");
  w.add_logged(0, 3, "actuator_motors");
  w.add_logged(0, 4, "actuator_servos");
  w.add_logged(0, 5, "vehicle_local_position");
  w.data(1, UlogPayload().u64(1000000).u8(4).u8(1));  // AUTO_LOITER = HOLD
  w.data(1, UlogPayload().u64(1500000).u8(3).u8(2));  // AUTO_MISSION, armed
  UlogPayload m;
  m.u64(1200000).f32(0.4f);
  for (int i = 1; i < 12; ++i) m.f32(0);
  w.data(3, m);
  UlogPayload sv;
  sv.u64(1200000).f32(-0.25f);
  for (int i = 1; i < 8; ++i) sv.f32(0);
  w.data(4, sv);
  w.data(5, UlogPayload().u64(1000000).f32(1).f32(2).f32(-3).f32(0.5f).f32(0).f32(-0.2f));
  Px4ImportOptions opt;
  opt.vehicle = ImportedVehicle::kRover;
  const ImportedFlight f = import_px4(parse_ulog(w.bytes, "rover.ulg"), opt);
  EXPECT_EQ(f.loop_rate_hz, 50.0);
  ASSERT_EQ(f.ticks.size(), 50u);  // 1 s .. 1.98 s at 20 ms
  const ImportedTick& last = f.ticks.back();
  EXPECT_FLOAT_EQ(last.command.motor[0], 0.4f);   // throttle
  EXPECT_FLOAT_EQ(last.command.motor[1], -0.25f);  // steering
  EXPECT_FLOAT_EQ(last.estimate.pos_ned_m[0], 1.0f);
  EXPECT_EQ(last.estimate.pos_ned_m[2], 0.0f);  // the rover's state has no height
  const std::vector<Event> ev = of_kinds(f.events, {EventKind::kModeChange, EventKind::kArm, EventKind::kParamSet});
  ASSERT_EQ(ev.size(), 4u);
  EXPECT_STREQ(ev[0].param_set.name, "WP_RADIUS");
  EXPECT_EQ(ev[1].mode_change.new_mode, 4);   // HOLD
  EXPECT_EQ(ev[2].mode_change.new_mode, 10);  // AUTO
  EXPECT_TRUE(ev[3].arm.armed);
  EXPECT_NE(std::find(f.unmapped_params.begin(), f.unmapped_params.end(), "MPC_XY_CRUISE=3 initial"),
            f.unmapped_params.end());
  // The rover's own logger takes it: the log decodes with the rover's events.
  const std::string path = (std::filesystem::temp_directory_path() / "rvp_ulog_rover_import.rvlog").string();
  write_onboard_log(f, test::synthetic_rover_model(), path);
  const logfile::LogFile log = logfile::load_log(path);
  size_t events = 0;
  for (const logfile::LogEntry& e : log.records) events += e.record.has_event() ? 1u : 0u;
  EXPECT_EQ(events, f.events.size());
  EXPECT_EQ(log.boot.vehicle(), proto::VEHICLE_ROVER);
  std::filesystem::remove(path);
}

TEST(Px4Import, ALogWithoutImuIsRefused) {
  UlogWriter w = imu_log();
  w.add_logged(0, 2, "cpuload");
  w.data(2, UlogPayload().u64(1100000).f32(0.3f));
  try {
    (void)import_px4(parse_ulog(w.bytes, "noimu.ulg"), {});
    FAIL() << "no error";
  } catch (const UlogError& e) {
    EXPECT_NE(std::string(e.what()).find("noimu.ulg: no sensor_combined"), std::string::npos) << e.what();
  }
}

// Once the damaged timestamps are left out, a log that still spans more than a replay takes
// (6 h with its gaps; its samples cover 0.2 s) is refused with its span; it was imported.
TEST(Px4Import, ALogStillSpanningMoreThanAReplayTakesIsRefusedSayingSo) {
  UlogWriter w = imu_log();
  w.add_logged(0, 0, "sensor_combined");
  for (const uint64_t t0 : {uint64_t{1000000}, uint64_t{1000000 + 7ull * 3600 * 1000000}}) {
    for (uint64_t i = 0; i < 40; ++i) w.data(0, UlogPayload().u64(t0 + 2500 * i).f32(0).f32(0).f32(0).f32(0).f32(0).f32(-9.81f));
  }
  try {
    (void)import_px4(parse_ulog(w.bytes, "long.ulg"), {});
    FAIL() << "no error";
  } catch (const UlogError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("long.ulg: the sensor_combined samples span 25200.1 s (7.0 h) from timestamp 1.000 s to"),
              std::string::npos) << m;
    EXPECT_NE(m.find("more than the 21600 s (6.0 h) a replay covers"), std::string::npos) << m;
  }
}

// What a PX4 log says its vehicle is: what the commander ran it as (vehicle_status, the value
// most samples hold: one damaged sample does not outvote them), else MAV_TYPE, else the airframe
// number's group, never a SITL airframe number (gz_r1_rover is 4009 there).
TEST(Px4Import, TheLogsOwnVehicleTypeIsReadFromStatusMavTypeOrAirframe) {
  struct Given {
    int autostart = -1, mav_type = -1;
    bool sitl = false;
    std::vector<int> vehicle_type;  // vehicle_status samples
    std::vector<int> is_vtol;
  };
  const auto logged = [](const Given& g) {
    UlogWriter w;
    w.flag_bits();
    if (g.sitl) w.info("char[8] ver_hw", "PX4_SITL");
    w.format("vehicle_status:uint64_t timestamp;uint8_t nav_state;uint8_t arming_state;uint8_t vehicle_type;"
             "bool is_vtol;uint8_t system_type;");
    if (g.autostart >= 0) w.param_int("SYS_AUTOSTART", g.autostart);
    if (g.mav_type >= 0) w.param_int("MAV_TYPE", g.mav_type);
    w.add_logged(0, 0, "vehicle_status");
    for (size_t i = 0; i < g.vehicle_type.size(); ++i) {
      const int vtol = i < g.is_vtol.size() ? g.is_vtol[i] : 0;
      w.data(0, UlogPayload().u64(1000000 + 500000 * i).u8(4).u8(1).u8(static_cast<uint8_t>(g.vehicle_type[i]))
                    .u8(static_cast<uint8_t>(vtol)).u8(0));
    }
    return px4_logged_vehicle(parse_ulog(w.bytes, "v.ulg"));
  };
  Given quad;
  quad.autostart = 4001;
  EXPECT_EQ(logged(quad).kind, LoggedKind::kMulticopter);
  EXPECT_EQ(logged_vehicle_conflict(logged(quad), ImportedVehicle::kRover),
            "the log says it is a multicopter (SYS_AUTOSTART 4001, a multicopter airframe), not a rover");
  EXPECT_EQ(logged_vehicle_conflict(logged(quad), ImportedVehicle::kQuad), "");
  Given rover;
  rover.autostart = 50000;
  EXPECT_EQ(logged(rover).kind, LoggedKind::kRover);
  Given sitl;
  sitl.autostart = 4009;
  sitl.sitl = true;
  EXPECT_EQ(logged(sitl).kind, LoggedKind::kUnknown);
  Given plane_number;
  plane_number.autostart = 2100;  // the 2xxx group holds airships too: not judged
  EXPECT_EQ(logged(plane_number).kind, LoggedKind::kUnknown);
  Given plane = quad;
  plane.mav_type = 1;  // MAV_TYPE outranks the airframe number
  EXPECT_EQ(logged(plane).kind, LoggedKind::kOther);
  EXPECT_EQ(logged(plane).source, "parameter MAV_TYPE 1");
  Given status = quad;
  status.mav_type = 2;
  status.vehicle_type = {3, 3, 1, 3};  // what it ran as outranks both; one damaged sample outvoted
  EXPECT_EQ(logged(status).kind, LoggedKind::kRover);
  EXPECT_EQ(logged(status).source, "vehicle_status.vehicle_type 3");
  Given vtol = status;
  vtol.vehicle_type = {1, 1, 2, 1};
  vtol.is_vtol = {1, 1, 1, 1};
  EXPECT_EQ(logged(vtol).is, "a VTOL");
  EXPECT_EQ(logged(Given{}).kind, LoggedKind::kUnknown);
}

}  // namespace
}  // namespace rvp::importers
