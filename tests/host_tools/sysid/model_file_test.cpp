// The model file round-trips (binary and text), carries the digest model.proto defines, and a
// loader refuses edited, incomplete or foreign files.
#include <filesystem>

#include <gtest/gtest.h>

#include "host_tools/sysid/model_file.hpp"
#include "profile_flights.hpp"

namespace rvp::sysid {
namespace {

using rvp::core::model::IdentifiedModel;
using rvp::core::model::ModelVehicle;

IdentifiedModel sample_quad() {
  IdentifiedModel m;
  m.vehicle = ModelVehicle::kQuad;
  m.quad.thrust_mps2 = 9.1f;
  m.quad.drag_xy_per_s = 0.12f;
  m.quad.thrust_expo = 0.6f;
  m.quad.motor_lag_s = 0.035f;
  for (int i = 0; i < 12; ++i) m.e_max[i] = 0.001f * static_cast<float>(i + 1);
  m.dt_s = 0.0025f;
  return m;
}

TEST(ModelFile, BinaryAndTextRoundTrip) {
  const std::string path = (std::filesystem::path(test::scratch_dir()) / "sample.model").string();
  const rvp::proto::VehicleModel p = to_proto(sample_quad());
  write_model_file(p, path);
  for (const std::string& f : {path, path + ".txt"}) {
    const IdentifiedModel back = to_identified_model(read_model_file(f), f);
    EXPECT_EQ(back.vehicle, ModelVehicle::kQuad) << f;
    EXPECT_EQ(back.quad.to_array(), sample_quad().quad.to_array()) << f;
    EXPECT_EQ(back.digest, p.coeff_digest()) << f;
    for (int i = 0; i < 12; ++i) EXPECT_EQ(back.e_max[i], sample_quad().e_max[i]) << f;
  }
}

TEST(ModelFile, DigestIsFnv1aOverNamesAndFloatBits) {
  // Independent re-computation of the model.proto definition for a one-change difference.
  IdentifiedModel a = sample_quad();
  IdentifiedModel b = a;
  b.quad.drag_z_per_s = 1e-30f;  // any bit change must change the digest
  EXPECT_NE(rvp::core::model::coefficient_digest(a), rvp::core::model::coefficient_digest(b));
  uint64_t h = 0xcbf29ce484222325ULL;
  const auto values = a.quad.to_array();
  for (size_t i = 0; i < values.size(); ++i) {
    for (const char* c = rvp::core::model::QuadCoefficients::kNames[i]; *c; ++c) h = (h ^ static_cast<uint8_t>(*c)) * 0x100000001b3ULL;
    h = (h ^ 0u) * 0x100000001b3ULL;
    uint32_t bits;
    std::memcpy(&bits, &values[i], 4);
    for (int k = 0; k < 4; ++k) h = (h ^ ((bits >> (8 * k)) & 0xFF)) * 0x100000001b3ULL;
  }
  EXPECT_EQ(rvp::core::model::coefficient_digest(a), h);
}

TEST(ModelFile, EditedCoefficientFailsTheDigestCheck) {
  rvp::proto::VehicleModel p = to_proto(sample_quad());
  p.mutable_coefficients(0)->set_value(9.2f);
  EXPECT_THROW((void)to_identified_model(p, "edited"), ModelFileError);
}

TEST(ModelFile, MissingOrForeignCoefficientIsNamed) {
  rvp::proto::VehicleModel p = to_proto(sample_quad());
  p.mutable_coefficients()->RemoveLast();
  try {
    (void)to_identified_model(p, "m.model");
    FAIL();
  } catch (const ModelFileError& e) {
    EXPECT_NE(std::string(e.what()).find("missing coefficient 'motor_lag_s'"), std::string::npos) << e.what();
  }
  p = to_proto(sample_quad());
  p.set_vehicle(rvp::proto::VEHICLE_ROVER);
  EXPECT_THROW((void)to_identified_model(p, "m.model"), ModelFileError);
}

}  // namespace
}  // namespace rvp::sysid
