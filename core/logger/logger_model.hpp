// LoggerModel: what the adaptive logger needs from the identified model file (proto/model.proto
// VehicleModel): the vehicle type, the core/model coefficients, E_max per state (Eq. 5) and the
// identity written into the Boot record (model_id, coeff digest).
//
// Kept separate from the system-identification output type so the logger does not depend on how
// sysid stores its results: a composition root (rvplayer fly, the firmware images) fills one of
// these from whatever it loaded (host: host_tools/logfile/model_file.hpp; M4: a baked-in model).
// E_max entries <= 0 mark states the vehicle's model does not use; alpha ignores them.
//
// Plain data, trivially copyable. Allocates no. Callable from any context.
#pragma once
#include <cstdint>
#include <type_traits>

#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"
#include "core/proto/fixed_string.hpp"
#include "core/proto/log_records.hpp"

namespace rvp::core {

// State order of E^i and E_max^i: common.proto StateIndex (pos N E D, vel N E D, roll pitch yaw,
// p q r).
inline constexpr uint32_t kLoggedStateCount = 12;

struct LoggerModel {
  pb::VehicleType vehicle = pb::VehicleType::kUnknown;  // kQuad or kRover
  model::QuadCoefficients quad{};    // used when vehicle == kQuad
  model::RoverCoefficients rover{};  // used when vehicle == kRover
  float e_max[kLoggedStateCount] = {};
  pb::FixedString<pb::kModelIdChars> model_id{};
  uint64_t coeff_digest = 0;  // VehicleModel.coeff_digest (FNV-1a 64, model.proto)
};
static_assert(std::is_trivially_copyable_v<LoggerModel>, "models are copied into the logger");

}  // namespace rvp::core
