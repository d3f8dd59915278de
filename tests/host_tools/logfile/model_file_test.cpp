// Model files (host_tools/logfile/model_file): what `rvplayer sysid` writes loads back bit for bit,
// and damaged files are refused with a message naming the problem, never half-loaded.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

#include "core/model/quad_model.hpp"
#include "host_tools/logfile/model_file.hpp"

namespace rvp::logfile {
namespace {

rvp::proto::VehicleModel quad_file() {
  rvp::proto::VehicleModel m;
  m.set_format_version(1);
  m.set_vehicle(rvp::proto::VEHICLE_QUAD);
  m.set_model_id("quad-test");
  for (size_t i = 0; i < core::model::QuadCoefficients::kCount; ++i) {
    auto* c = m.add_coefficients();
    c->set_name(core::model::QuadCoefficients::kNames[i]);
    c->set_value(0.5f + static_cast<float>(i));
  }
  for (uint32_t i = 0; i < core::kLoggedStateCount; ++i) m.add_e_max(0.01f * static_cast<float>(i + 1));
  m.set_coeff_digest(coeff_digest(m));
  return m;
}

std::string error_of(const rvp::proto::VehicleModel& m) {
  try {
    (void)logger_model_from(m);
  } catch (const ModelFileError& e) {
    return e.what();
  }
  return "";
}

TEST(ModelFile, LoadsEveryCoefficientAndEmax) {
  const rvp::proto::VehicleModel m = quad_file();
  const core::LoggerModel lm = logger_model_from(m);
  EXPECT_EQ(lm.vehicle, core::pb::VehicleType::kQuad);
  const auto a = lm.quad.to_array();
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], 0.5f + static_cast<float>(i)) << core::model::QuadCoefficients::kNames[i];
  for (uint32_t i = 0; i < core::kLoggedStateCount; ++i) EXPECT_EQ(lm.e_max[i], 0.01f * static_cast<float>(i + 1));
  EXPECT_EQ(lm.coeff_digest, m.coeff_digest());
}

TEST(ModelFile, NonFiniteCoefficientIsRefusedByName) {
  rvp::proto::VehicleModel m = quad_file();
  m.mutable_coefficients(2)->set_value(std::numeric_limits<float>::quiet_NaN());
  m.set_coeff_digest(0);  // no digest: the value check itself must catch it
  const std::string e = error_of(m);
  EXPECT_NE(e.find(core::model::QuadCoefficients::kNames[2]), std::string::npos) << e;
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
}

TEST(ModelFile, NonFiniteEmaxIsRefusedByIndex) {
  rvp::proto::VehicleModel m = quad_file();
  m.set_e_max(7, std::numeric_limits<float>::infinity());
  const std::string e = error_of(m);
  EXPECT_NE(e.find("e_max[7]"), std::string::npos) << e;
}

TEST(ModelFile, NegativeEmaxAndAnotherFormatVersionAreRefused) {
  rvp::proto::VehicleModel m = quad_file();
  m.set_e_max(3, -1.0f);
  std::string e = error_of(m);
  EXPECT_NE(e.find("e_max[3] must be a finite number >= 0"), std::string::npos) << e;
  m = quad_file();
  m.set_e_max(3, 0.0f);  // a state the model does not predict
  EXPECT_EQ(error_of(m), "");
  m.set_format_version(2);
  e = error_of(m);
  EXPECT_NE(e.find("format_version 2, expected 1"), std::string::npos) << e;
}

TEST(ModelFile, DamagedCoefficientFailsTheDigest) {
  rvp::proto::VehicleModel m = quad_file();
  m.mutable_coefficients(0)->set_value(0.75f);
  EXPECT_NE(error_of(m).find("coeff_digest"), std::string::npos);
}

TEST(ModelFile, MissingCoefficientAndWrongEmaxCountAreNamed) {
  rvp::proto::VehicleModel m = quad_file();
  m.mutable_coefficients()->RemoveLast();
  m.set_coeff_digest(0);
  const std::string last = core::model::QuadCoefficients::kNames[core::model::QuadCoefficients::kCount - 1];
  EXPECT_NE(error_of(m).find(last + "' is missing"), std::string::npos);
  m = quad_file();
  m.mutable_e_max()->RemoveLast();
  EXPECT_NE(error_of(m).find("has 11"), std::string::npos);
}

TEST(ModelFile, GarbageFileNamesThePath) {
  const std::string path = ::testing::TempDir() + "/garbage.model";
  std::ofstream(path, std::ios::binary) << "\xff\xff\xff\xff not a protobuf";
  try {
    (void)load_model_file(path);
    FAIL() << "garbage accepted";
  } catch (const ModelFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rvp::logfile
