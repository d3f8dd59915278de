// Issue 6 (replay accuracy floor): the pre-flight compass and accelerometer calibration. The
// fits recover offsets from readings alone; a calibrated vehicle's own estimate stays closer to
// the truth than an uncalibrated one's (heading above all: a hard-iron offset turns into a heading
// error that follows the heading).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/preflight_calibration.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::fieldsim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

rvp::proto::Scenario load(const std::string& name) {
  return load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/" + name + ".txtpb");
}

TEST(SphereFit, RecoversCentreAndRadiusFromNoisyPoints) {
  const Eigen::Vector3d c(0.3, -0.2, 0.5);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 200; ++i) {  // a spiral over the whole sphere, radius perturbed +-1 %
    const double z = -1.0 + 2.0 * (i + 0.5) / 200.0;
    const double a = 2.399963 * i;
    const double rr = std::sqrt(1.0 - z * z);
    const double radius = 2.0 * (1.0 + 0.01 * std::sin(7.0 * i));
    pts.push_back(c + radius * Eigen::Vector3d(rr * std::cos(a), rr * std::sin(a), z));
  }
  const SphereFitResult r = fit_sphere(pts);
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.centre - c).norm(), 0.01);
  EXPECT_NEAR(r.radius, 2.0, 0.02);
}

TEST(SphereFit, RejectsPointsThatDoNotSpanThreeDimensions) {
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(std::cos(0.3 * i), std::sin(0.3 * i), 0.0);
  EXPECT_FALSE(fit_sphere(pts).ok);
  EXPECT_FALSE(fit_sphere({Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()}).ok);
}

TEST(PreflightCalibration, FitsTheEarthFieldAndGravityAndSetsSixParameters) {
  SensorConfig cfg;
  const PreflightCalibration c = calibrate_sensors(cfg, 7);
  ASSERT_TRUE(c.compass.ok);
  ASSERT_TRUE(c.accelerometer.ok);
  // The radii are the physical magnitudes the sensors see when still.
  EXPECT_NEAR(c.compass.radius, SensorSuite::earth_field_ned_ga().norm(), 0.002);
  EXPECT_NEAR(c.accelerometer.radius, kGravityMps2, 0.01);
  // What remains around the fitted sphere is the readings' white noise (0.003 Ga compass).
  EXPECT_LT(c.compass.rms_residual, 0.006);
  ASSERT_EQ(c.params.size(), 6U);
  EXPECT_EQ(c.params[0].name, "COMPASS_OFS_X");
  EXPECT_EQ(c.params[5].name, "INS_ACCOFFS_Z");
  EXPECT_FLOAT_EQ(c.params[0].value, static_cast<float>(-1000.0 * c.compass.centre.x()));
  EXPECT_FLOAT_EQ(c.params[5].value, static_cast<float>(c.accelerometer.centre.z()));
  // Same seed, same hardware: the calibration is reproducible.
  EXPECT_EQ(calibrate_sensors(cfg, 7).params[1].value, c.params[1].value);
}

// Mean absolute estimate-vs-truth errors from arming to the end.
class EstimateError final : public FlightObserver {
 public:
  void on_tick(const TickRecord& r) override {
    if (!r.armed) return;
    const Eigen::Vector3d e = euler_zyx(r.truth->att_body_to_ned);
    const double d_yaw = std::remainder(static_cast<double>(r.estimate->euler_rad[2]) - e.z(), 2.0 * kPi);
    yaw_deg += std::fabs(d_yaw) * kRadToDeg;
    roll_deg += std::fabs(static_cast<double>(r.estimate->euler_rad[0]) - e.x()) * kRadToDeg;
    pitch_deg += std::fabs(static_cast<double>(r.estimate->euler_rad[1]) - e.y()) * kRadToDeg;
    const Eigen::Vector3d p(r.estimate->pos_ned_m[0], r.estimate->pos_ned_m[1], r.estimate->pos_ned_m[2]);
    pos_m += (p - r.truth->pos_ned_m).norm();
    ++n;
  }
  void finish() {
    const double k = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
    yaw_deg *= k; roll_deg *= k; pitch_deg *= k; pos_m *= k;
  }
  double yaw_deg = 0, roll_deg = 0, pitch_deg = 0, pos_m = 0;
  uint64_t n = 0;
};

EstimateError fly_and_score(const std::string& scenario, bool calibrated, double wind_mps) {
  rvp::proto::Scenario s = load(scenario);
  s.mutable_environment()->set_wind_speed_mps(wind_mps);
  FlyOptions o;
  o.preflight_calibration = calibrated;
  EstimateError err;
  (void)fly(s, o, &err);
  err.finish();
  std::printf("%-14s wind %4.1f %-12s yaw %5.2f deg roll %5.2f pitch %5.2f pos %5.3f m\n", scenario.c_str(),
              wind_mps, calibrated ? "calibrated" : "uncalibrated", err.yaw_deg, err.roll_deg, err.pitch_deg,
              err.pos_m);
  return err;
}

class CalibratedFlight : public ::testing::TestWithParam<const char*> {};

TEST_P(CalibratedFlight, HeadingErrorFallsBelowTheUncalibratedOne) {
  const EstimateError raw = fly_and_score(GetParam(), false, 4.0);
  const EstimateError cal = fly_and_score(GetParam(), true, 4.0);
  ASSERT_GT(cal.n, 1000U);
  EXPECT_GT(raw.yaw_deg, 2.0);  // the uncalibrated floor this test guards against
  EXPECT_LT(cal.yaw_deg, 1.5);
  EXPECT_LT(cal.yaw_deg, 0.5 * raw.yaw_deg);
}

INSTANTIATE_TEST_SUITE_P(QuadAndRover, CalibratedFlight, ::testing::Values("quad_square", "rover_square"));

}  // namespace
}  // namespace rvp::fieldsim
