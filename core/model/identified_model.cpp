#include "core/model/identified_model.hpp"

#include <cstring>

namespace rvp::core::model {
namespace {

constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
constexpr uint64_t kFnvPrime = 0x100000001b3ULL;

uint64_t fnv_byte(uint64_t h, uint8_t b) noexcept { return (h ^ b) * kFnvPrime; }

template <std::size_t N>
uint64_t digest_of(const std::array<const char*, N>& names, const std::array<float, N>& values) noexcept {
  uint64_t h = kFnvOffset;
  for (std::size_t i = 0; i < N; ++i) {
    for (const char* c = names[i]; *c != '\0'; ++c) h = fnv_byte(h, static_cast<uint8_t>(*c));
    h = fnv_byte(h, 0);
    uint32_t bits = 0;
    std::memcpy(&bits, &values[i], sizeof bits);
    for (int k = 0; k < 4; ++k) h = fnv_byte(h, static_cast<uint8_t>(bits >> (8 * k)));
  }
  return h;
}

}  // namespace

VehicleState model_derivative(const IdentifiedModel& m, const VehicleState& s,
                              const ActuatorCommand& z) noexcept {
  if (m.vehicle == ModelVehicle::kQuad) return quad_derivative(m.quad, s, z);
  if (m.vehicle == ModelVehicle::kRover) return rover_derivative(m.rover, s, z);
  return VehicleState{};
}

VehicleState model_step(const IdentifiedModel& m, const VehicleState& s, const ActuatorCommand& z,
                        float dt_s) noexcept {
  if (m.vehicle == ModelVehicle::kQuad) return quad_step(m.quad, s, z, dt_s);
  if (m.vehicle == ModelVehicle::kRover) return rover_step(m.rover, s, z, dt_s);
  return s;
}

CommandLag model_command_lag(const IdentifiedModel& m, float dt_s) noexcept {
  if (m.vehicle == ModelVehicle::kRover) return rover_command_lag(m.rover, dt_s);
  return quad_command_lag(m.quad, dt_s);
}

uint64_t coefficient_digest(const IdentifiedModel& m) noexcept {
  if (m.vehicle == ModelVehicle::kQuad) return digest_of(QuadCoefficients::kNames, m.quad.to_array());
  if (m.vehicle == ModelVehicle::kRover) return digest_of(RoverCoefficients::kNames, m.rover.to_array());
  return 0;
}

bool model_uses_state(ModelVehicle v, int i) noexcept {
  if (v == ModelVehicle::kQuad) return i >= 0 && i < kModelStateCount;
  if (v == ModelVehicle::kRover) return i == 0 || i == 1 || i == 3 || i == 4 || i == 8 || i == 11;
  return false;
}

}  // namespace rvp::core::model
