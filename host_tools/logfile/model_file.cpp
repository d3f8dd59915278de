#include "host_tools/logfile/model_file.hpp"

#include <google/protobuf/text_format.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>

#include "host_tools/logfile/input_file.hpp"

namespace rvp::logfile {
namespace {

template <class Coeffs>
Coeffs coefficients_by_name(const std::map<std::string, float>& by_name, const std::string& vehicle) {
  std::array<float, Coeffs::kCount> a{};
  for (size_t i = 0; i < Coeffs::kCount; ++i) {
    const auto it = by_name.find(Coeffs::kNames[i]);
    if (it == by_name.end()) {
      throw ModelFileError(std::string("model file: ") + vehicle + " coefficient '" + Coeffs::kNames[i] +
                           "' is missing");
    }
    if (!std::isfinite(it->second)) {
      throw ModelFileError(std::string("model file: ") + vehicle + " coefficient '" + Coeffs::kNames[i] +
                           "' is not a finite number");
    }
    a[i] = it->second;
  }
  return Coeffs::from_array(a);
}

}  // namespace

uint64_t coeff_digest(const rvp::proto::VehicleModel& m) {
  uint64_t h = 0xcbf29ce484222325ULL;
  const auto mix = [&h](uint8_t b) {
    h ^= b;
    h *= 0x100000001b3ULL;
  };
  for (const auto& c : m.coefficients()) {
    for (char ch : c.name()) mix(static_cast<uint8_t>(ch));
    mix(0);
    const float v = c.value();
    uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 4; ++i) mix(static_cast<uint8_t>(bits >> (8 * i)));
  }
  return h;
}

rvp::proto::VehicleModel read_model_file(const std::string& path) {
  std::string bytes, error;
  if (!read_input_file(path, "a model file (`rvplayer sysid --out`)", &bytes, &error)) throw ModelFileError(error);
  rvp::proto::VehicleModel m;
  const bool text = is_text_model_path(path);
  const bool ok = text ? google::protobuf::TextFormat::ParseFromString(bytes, &m) : m.ParseFromString(bytes);
  if (!ok) throw ModelFileError(path + ": not a VehicleModel (" + (text ? "text" : "binary") + " protobuf)");
  return m;
}

core::LoggerModel logger_model_from(const rvp::proto::VehicleModel& m) {
  // A later format may mean something else by the same fields: read only what we know.
  if (m.format_version() != 1u) {
    throw ModelFileError("model file: format_version " + std::to_string(m.format_version()) +
                         ", expected 1 (a model of `rvplayer sysid` of this version)");
  }
  core::LoggerModel out;
  std::map<std::string, float> by_name;
  for (const auto& c : m.coefficients()) by_name[c.name()] = c.value();
  if (m.vehicle() == rvp::proto::VEHICLE_QUAD) {
    out.vehicle = core::pb::VehicleType::kQuad;
    out.quad = coefficients_by_name<core::model::QuadCoefficients>(by_name, "quad");
  } else if (m.vehicle() == rvp::proto::VEHICLE_ROVER) {
    out.vehicle = core::pb::VehicleType::kRover;
    out.rover = coefficients_by_name<core::model::RoverCoefficients>(by_name, "rover");
  } else {
    throw ModelFileError("model file: vehicle must be VEHICLE_QUAD or VEHICLE_ROVER");
  }
  if (m.e_max_size() != static_cast<int>(core::kLoggedStateCount)) {
    throw ModelFileError("model file: e_max needs 12 entries (StateIndex order), has " +
                         std::to_string(m.e_max_size()));
  }
  for (uint32_t i = 0; i < core::kLoggedStateCount; ++i) {
    // A NaN E_max would make every alpha "beyond E_max" (logging at the full rate for ever) and an
    // infinite one would never raise the rate: both are damage, not a model.
    out.e_max[i] = m.e_max(static_cast<int>(i));
    // 0 marks a state the vehicle's model does not predict; below 0 no deviation is "normal".
    if (!std::isfinite(out.e_max[i]) || out.e_max[i] < 0.0f) {
      throw ModelFileError("model file: e_max[" + std::to_string(i) + "] must be a finite number >= 0, is " +
                           std::to_string(out.e_max[i]));
    }
  }
  if (out.model_id.assign(m.model_id().c_str()) != rvp::Status::kOk) {
    throw ModelFileError("model file: model_id must be <= 32 printable ASCII chars");
  }
  const uint64_t digest = coeff_digest(m);
  if (m.coeff_digest() != 0 && m.coeff_digest() != digest) {
    throw ModelFileError("model file: coeff_digest does not match the coefficients (file damaged?)");
  }
  out.coeff_digest = digest;
  return out;
}

core::LoggerModel load_model_file(const std::string& path) {
  try {
    return logger_model_from(read_model_file(path));
  } catch (const ModelFileError& e) {
    const std::string what = e.what();
    if (what.rfind(path, 0) == 0) throw;
    throw ModelFileError(path + ": " + what);
  }
}

}  // namespace rvp::logfile
