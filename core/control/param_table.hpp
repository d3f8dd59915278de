// ParamTable: the autopilot's parameters, one flat table with ArduPilot names, units, per-vehicle
// defaults and enforced ranges (rows in param_list.hpp). The copter and the rover each own one
// table built for their vehicle; a name that does not apply to the vehicle is "not found".
//
// Values are float32 (as ArduPilot's AP_Float). Every successful set() bumps a revision counter so
// that controllers can re-read cached gains cheaply; setting does NOT emit events itself - the
// autopilot's set_param() does that (so every set the logger sees has a timestamp).
//
// Memory: kParamCount floats (~0.4 KB) per table; the metadata rows are constexpr in ROM.
// Not thread-safe: owned by the control context.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/control/param_list.hpp"
#include "hal/status.hpp"

namespace rvp::core {

enum class Vehicle : uint8_t { kCopter = 0, kRover = 1 };

#define RVP_PARAM_ENUM(name, units, dc, dr, lo, hi, veh) name,
enum class ParamId : uint16_t { RVP_PARAM_LIST(RVP_PARAM_ENUM) kCount };
#undef RVP_PARAM_ENUM

inline constexpr std::size_t kParamCount = static_cast<std::size_t>(ParamId::kCount);
inline constexpr std::size_t kParamNameMax = 16;  // ArduPilot's AP_MAX_NAME_SIZE

struct ParamInfo {
  const char* name;   // <= 16 characters, NUL-terminated
  const char* units;  // "" for dimensionless gains
  float default_copter;
  float default_rover;
  float min;
  float max;
  bool copter;  // applies to the copter
  bool rover;   // applies to the rover
};

class ParamTable {
 public:
  // A table with every parameter at its default for `vehicle`.
  // Complexity O(kParamCount) / Allocates no / Callable from init or control context.
  explicit ParamTable(Vehicle vehicle) noexcept;

  Vehicle vehicle() const noexcept { return vehicle_; }

  // Current value. Complexity O(1) / Allocates no.
  float get(ParamId id) const noexcept { return values_[index(id)]; }

  // Sets a value after the range check: NaN/inf or outside [min, max] -> kInvalidArgument
  // (value unchanged); parameter not used by this vehicle -> kNotFound. Complexity O(1).
  [[nodiscard]] Status set(ParamId id, float value) noexcept;

  // Name lookup (exact, case-sensitive, as ArduPilot). kNotFound if absent or not for this
  // vehicle. Complexity O(kParamCount * 16) / Allocates no.
  [[nodiscard]] Status find(const char* name, ParamId* id_out) const noexcept;
  [[nodiscard]] Status get(const char* name, float* value_out) const noexcept;
  [[nodiscard]] Status set(const char* name, float value) noexcept;

  bool applies(ParamId id) const noexcept;
  float default_value(ParamId id) const noexcept;
  void reset_to_defaults() noexcept;

  // Metadata row. Complexity O(1).
  static const ParamInfo& info(ParamId id) noexcept;
  // Incremented by every successful set / reset; never decreases.
  uint32_t revision() const noexcept { return revision_; }

 private:
  static constexpr std::size_t index(ParamId id) noexcept { return static_cast<std::size_t>(id); }

  Vehicle vehicle_;
  uint32_t revision_ = 0;
  float values_[kParamCount];
};

}  // namespace rvp::core
