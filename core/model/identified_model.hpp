// IdentifiedModel: an identified on-board model as the vehicle and the replayer use it — the
// vehicle type, the core/model coefficients, E_max per state (paper Eq. 5) and the coefficient
// digest (proto/model.proto VehicleModel.coeff_digest). Host code fills it from a model file
// (host_tools/sysid/model_file.hpp); firmware may bake one in. Plain data, trivially copyable.
//
// model_derivative / model_step / model_command_lag dispatch on the vehicle, so a caller steps
// "the model" without knowing which one. Feed them as command_lag.hpp says.
// float32, core/math only. Complexity O(1) / Allocates no / Callable from the control context.
#pragma once
#include <cstdint>
#include <type_traits>

#include "core/control/sensor_frame.hpp"
#include "core/control/vehicle_state.hpp"
#include "core/model/command_lag.hpp"
#include "core/model/quad_model.hpp"
#include "core/model/rover_model.hpp"

namespace rvp::core::model {

// Values equal proto VehicleType (common.proto).
enum class ModelVehicle : uint8_t { kUnknown = 0, kQuad = 1, kRover = 2 };

inline constexpr int kModelStateCount = 12;  // StateIndex order (common.proto)

struct IdentifiedModel {
  ModelVehicle vehicle = ModelVehicle::kUnknown;
  QuadCoefficients quad{};    // used when vehicle == kQuad
  RoverCoefficients rover{};  // used when vehicle == kRover
  float e_max[kModelStateCount] = {};  // <= 0: state not used by this vehicle's model
  uint64_t digest = 0;                 // coefficient_digest() of the coefficients
  float dt_s = 0.0f;                   // tick period the model was identified at
};
static_assert(std::is_trivially_copyable_v<IdentifiedModel>);

VehicleState model_derivative(const IdentifiedModel& m, const VehicleState& s,
                              const ActuatorCommand& z) noexcept;
VehicleState model_step(const IdentifiedModel& m, const VehicleState& s, const ActuatorCommand& z,
                        float dt_s) noexcept;
CommandLag model_command_lag(const IdentifiedModel& m, float dt_s) noexcept;

// FNV-1a 64 over each coefficient in kNames order: name bytes, 0x00, float bits little-endian
// (the definition of VehicleModel.coeff_digest in proto/model.proto). 0 for kUnknown.
uint64_t coefficient_digest(const IdentifiedModel& m) noexcept;

// States the vehicle's model predicts (rover: N, E, vel N, vel E, yaw, r).
bool model_uses_state(ModelVehicle v, int state_index) noexcept;

}  // namespace rvp::core::model
