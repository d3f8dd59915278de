// ParamTable: names, defaults, ranges, per-vehicle applicability.
#include "core/control/param_table.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace rvp::core {
namespace {

TEST(ParamTable, CopterDefaultsAreArduCopter40) {
  ParamTable t(Vehicle::kCopter);
  EXPECT_FLOAT_EQ(t.get(ParamId::ATC_RAT_RLL_P), 0.135f);
  EXPECT_FLOAT_EQ(t.get(ParamId::ATC_RAT_PIT_D), 0.0036f);
  EXPECT_FLOAT_EQ(t.get(ParamId::ATC_RAT_YAW_P), 0.18f);
  EXPECT_FLOAT_EQ(t.get(ParamId::ATC_ANG_RLL_P), 4.5f);
  EXPECT_FLOAT_EQ(t.get(ParamId::PSC_VELXY_P), 2.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::WPNAV_SPEED), 500.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::ANGLE_MAX), 3000.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::FS_CRASH_CHECK), 1.0f);
  EXPECT_FLOAT_EQ(t.get(ParamId::FS_CRASH_ANGLE), 30.0f);
}

TEST(ParamTable, RoverDefaultsAndApplicability) {
  ParamTable r(Vehicle::kRover);
  float v = 0.0f;
  ASSERT_EQ(r.get("ATC_STR_RAT_FF", &v), Status::kOk);
  EXPECT_FLOAT_EQ(v, 0.2f);
  ASSERT_EQ(r.get("WP_SPEED", &v), Status::kOk);
  EXPECT_FLOAT_EQ(v, 2.0f);
  ASSERT_EQ(r.get("CRASH_BLK_SPD", &v), Status::kOk);
  EXPECT_FLOAT_EQ(v, 0.08f);
  EXPECT_EQ(r.get("ATC_RAT_RLL_P", &v), Status::kNotFound);  // copter-only
  ParamTable c(Vehicle::kCopter);
  EXPECT_EQ(c.get("ATC_SPEED_P", &v), Status::kNotFound);    // rover-only
}

TEST(ParamTable, LookupByNameIsExact) {
  ParamTable t(Vehicle::kCopter);
  ParamId id{};
  ASSERT_EQ(t.find("PSC_VELXY_P", &id), Status::kOk);
  EXPECT_EQ(id, ParamId::PSC_VELXY_P);
  EXPECT_EQ(t.find("PSC_VELXY", &id), Status::kNotFound);
  EXPECT_EQ(t.find("psc_velxy_p", &id), Status::kNotFound);
  EXPECT_EQ(t.find("PSC_VELXY_P_EXTRA_LONG", &id), Status::kNotFound);
  EXPECT_EQ(t.find(nullptr, &id), Status::kInvalidArgument);
}

TEST(ParamTable, SetChecksRangeAndFiniteness) {
  ParamTable t(Vehicle::kCopter);
  const uint32_t rev = t.revision();
  EXPECT_EQ(t.set("WPNAV_SPEED", 1000.0f), Status::kOk);
  EXPECT_FLOAT_EQ(t.get(ParamId::WPNAV_SPEED), 1000.0f);
  EXPECT_GT(t.revision(), rev);
  EXPECT_EQ(t.set("WPNAV_SPEED", 5000.0f), Status::kInvalidArgument);
  EXPECT_EQ(t.set("WPNAV_SPEED", 1.0f), Status::kInvalidArgument);
  float nan;
  const uint32_t bits = 0x7fc00000u;
  std::memcpy(&nan, &bits, sizeof nan);
  EXPECT_EQ(t.set("WPNAV_SPEED", nan), Status::kInvalidArgument);
  EXPECT_FLOAT_EQ(t.get(ParamId::WPNAV_SPEED), 1000.0f);
  // The paper's tampering (x9.5 on the velocity gain) is accepted, as ArduPilot accepts it.
  EXPECT_EQ(t.set("PSC_VELXY_P", 19.0f), Status::kOk);
  t.reset_to_defaults();
  EXPECT_FLOAT_EQ(t.get(ParamId::PSC_VELXY_P), 2.0f);
}

TEST(ParamTable, EveryRowHasAValidNameAndRange) {
  for (std::size_t i = 0; i < kParamCount; ++i) {
    const ParamInfo& p = ParamTable::info(static_cast<ParamId>(i));
    EXPECT_GT(std::strlen(p.name), 0u);
    EXPECT_LE(std::strlen(p.name), kParamNameMax);
    EXPECT_LE(p.min, p.max) << p.name;
    EXPECT_TRUE(p.copter || p.rover) << p.name;
  }
}

}  // namespace
}  // namespace rvp::core
