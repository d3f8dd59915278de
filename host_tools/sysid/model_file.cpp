#include "host_tools/sysid/model_file.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <sstream>

#include "host_tools/logfile/input_file.hpp"

namespace rvp::sysid {
namespace {

using rvp::core::model::IdentifiedModel;
using rvp::core::model::ModelVehicle;

template <typename Coeffs>
void put_coefficients(rvp::proto::VehicleModel& p, const Coeffs& c) {
  const auto values = c.to_array();
  for (size_t i = 0; i < Coeffs::kCount; ++i) {
    rvp::proto::Coefficient* out = p.add_coefficients();
    out->set_name(Coeffs::kNames[i]);
    out->set_value(values[i]);
  }
}

template <typename Coeffs>
Coeffs get_coefficients(const rvp::proto::VehicleModel& p, const std::string& src) {
  std::array<float, Coeffs::kCount> values{};
  std::array<bool, Coeffs::kCount> seen{};
  for (const auto& c : p.coefficients()) {
    size_t i = 0;
    while (i < Coeffs::kCount && c.name() != Coeffs::kNames[i]) ++i;
    if (i == Coeffs::kCount) throw ModelFileError(src + ": unknown coefficient '" + c.name() + "' for this vehicle");
    if (seen[i]) throw ModelFileError(src + ": coefficient '" + c.name() + "' given twice");
    seen[i] = true;
    values[i] = c.value();
  }
  for (size_t i = 0; i < Coeffs::kCount; ++i) {
    if (!seen[i]) throw ModelFileError(src + ": missing coefficient '" + std::string(Coeffs::kNames[i]) + "'");
  }
  return Coeffs::from_array(values);
}

}  // namespace

rvp::proto::VehicleModel to_proto(const IdentifiedModel& m) {
  rvp::proto::VehicleModel p;
  p.set_format_version(kModelFormatVersion);
  p.set_vehicle(static_cast<rvp::proto::VehicleType>(m.vehicle));
  if (m.vehicle == ModelVehicle::kQuad) put_coefficients(p, m.quad);
  if (m.vehicle == ModelVehicle::kRover) put_coefficients(p, m.rover);
  p.set_coeff_digest(rvp::core::model::coefficient_digest(m));
  char id[40];
  std::snprintf(id, sizeof id, "%s-%016llx", m.vehicle == ModelVehicle::kQuad ? "quad" : "rover",
                static_cast<unsigned long long>(p.coeff_digest()));
  p.set_model_id(id);
  for (float e : m.e_max) p.add_e_max(e);
  p.set_dt_s(m.dt_s);
  p.set_created_by(kCreatedBy);
  return p;
}

IdentifiedModel to_identified_model(const rvp::proto::VehicleModel& p, const std::string& src) {
  if (p.format_version() != kModelFormatVersion) {
    throw ModelFileError(src + ": format_version " + std::to_string(p.format_version()) + ", expected 1");
  }
  IdentifiedModel m;
  if (p.vehicle() == rvp::proto::VEHICLE_QUAD) {
    m.vehicle = ModelVehicle::kQuad;
    m.quad = get_coefficients<rvp::core::model::QuadCoefficients>(p, src);
  } else if (p.vehicle() == rvp::proto::VEHICLE_ROVER) {
    m.vehicle = ModelVehicle::kRover;
    m.rover = get_coefficients<rvp::core::model::RoverCoefficients>(p, src);
  } else {
    throw ModelFileError(src + ": vehicle must be VEHICLE_QUAD or VEHICLE_ROVER");
  }
  if (p.e_max_size() != 12) {
    throw ModelFileError(src + ": " + std::to_string(p.e_max_size()) + " e_max values, expected 12");
  }
  for (int i = 0; i < 12; ++i) m.e_max[i] = p.e_max(i);
  m.dt_s = p.dt_s();
  m.digest = rvp::core::model::coefficient_digest(m);
  if (m.digest != p.coeff_digest()) {
    throw ModelFileError(src + ": coeff_digest does not match the coefficients (edited or corrupt file)");
  }
  return m;
}

std::string serialize_deterministic(const rvp::proto::VehicleModel& p) {
  std::string out;
  {
    google::protobuf::io::StringOutputStream zs(&out);
    google::protobuf::io::CodedOutputStream cs(&zs);
    cs.SetSerializationDeterministic(true);
    p.SerializeToCodedStream(&cs);
  }
  return out;
}

void write_model_file(const rvp::proto::VehicleModel& p, const std::string& path) {
  std::string text;
  if (!google::protobuf::TextFormat::PrintToString(p, &text)) throw std::runtime_error(path + ": text format failed");
  const std::string header = "# rvp.proto.VehicleModel (proto/model.proto), written by rvplayer sysid\n";
  for (const auto& [name, bytes] : {std::pair{path, serialize_deterministic(p)}, std::pair{path + ".txt", header + text}}) {
    std::ofstream f(name, std::ios::binary | std::ios::trunc);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!f) throw std::runtime_error(name + ": write failed");
  }
}

rvp::proto::VehicleModel read_model_file(const std::string& path) {
  std::string bytes, error;
  if (!rvp::logfile::read_input_file(path, "a model file (`rvplayer sysid --out`)", &bytes, &error)) {
    throw ModelFileError(error);
  }
  rvp::proto::VehicleModel p;
  const bool text = rvp::logfile::is_text_model_path(path);
  const bool ok = text ? google::protobuf::TextFormat::ParseFromString(bytes, &p) : p.ParseFromString(bytes);
  if (!ok) throw ModelFileError(path + ": not a VehicleModel (" + (text ? "text" : "binary") + " form)");
  return p;
}

}  // namespace rvp::sysid
