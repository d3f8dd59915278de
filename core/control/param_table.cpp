// ParamTable implementation: the metadata rows are generated from param_list.hpp.
#include "core/control/param_table.hpp"

#include "core/control/math_shim.hpp"

namespace rvp::core {
namespace {

constexpr bool kC = true;
#define RVP_VEH_C true, false
#define RVP_VEH_R false, true
#define RVP_VEH_B true, true
#define RVP_PARAM_ROW(name, units, dc, dr, lo, hi, veh) \
  ParamInfo{#name, units, dc, dr, lo, hi, RVP_VEH_##veh},
constexpr ParamInfo kInfo[kParamCount] = {RVP_PARAM_LIST(RVP_PARAM_ROW)};
#undef RVP_PARAM_ROW

constexpr std::size_t const_strlen(const char* s) {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}
constexpr bool names_fit() {
  for (const ParamInfo& p : kInfo) {
    if (const_strlen(p.name) > kParamNameMax) return false;
  }
  return kC;
}
static_assert(names_fit(), "a parameter name is longer than 16 characters");

constexpr bool defaults_in_range() {
  for (const ParamInfo& p : kInfo) {
    if (p.copter && (p.default_copter < p.min || p.default_copter > p.max)) return false;
    if (p.rover && (p.default_rover < p.min || p.default_rover > p.max)) return false;
  }
  return true;
}
static_assert(defaults_in_range(), "a parameter default is outside its range");

bool name_equal(const char* a, const char* b) noexcept {
  for (std::size_t i = 0; i <= kParamNameMax; ++i) {
    if (a[i] != b[i]) return false;
    if (a[i] == '\0') return true;
  }
  return false;
}

}  // namespace

ParamTable::ParamTable(Vehicle vehicle) noexcept : vehicle_(vehicle), values_{} { reset_to_defaults(); }

const ParamInfo& ParamTable::info(ParamId id) noexcept { return kInfo[index(id)]; }

bool ParamTable::applies(ParamId id) const noexcept {
  const ParamInfo& p = info(id);
  return vehicle_ == Vehicle::kCopter ? p.copter : p.rover;
}

float ParamTable::default_value(ParamId id) const noexcept {
  const ParamInfo& p = info(id);
  return vehicle_ == Vehicle::kCopter ? p.default_copter : p.default_rover;
}

void ParamTable::reset_to_defaults() noexcept {
  for (std::size_t i = 0; i < kParamCount; ++i) values_[i] = default_value(static_cast<ParamId>(i));
  ++revision_;
}

Status ParamTable::set(ParamId id, float value) noexcept {
  if (index(id) >= kParamCount || !applies(id)) return Status::kNotFound;
  const ParamInfo& p = info(id);
  if (!cm::is_finite(value) || value < p.min || value > p.max) return Status::kInvalidArgument;
  values_[index(id)] = value;
  ++revision_;
  return Status::kOk;
}

Status ParamTable::find(const char* name, ParamId* id_out) const noexcept {
  if (name == nullptr) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < kParamCount; ++i) {
    if (name_equal(kInfo[i].name, name)) {
      const ParamId id = static_cast<ParamId>(i);
      if (!applies(id)) return Status::kNotFound;
      if (id_out != nullptr) *id_out = id;
      return Status::kOk;
    }
  }
  return Status::kNotFound;
}

Status ParamTable::get(const char* name, float* value_out) const noexcept {
  ParamId id{};
  const Status s = find(name, &id);
  if (ok(s) && value_out != nullptr) *value_out = get(id);
  return s;
}

Status ParamTable::set(const char* name, float value) noexcept {
  ParamId id{};
  const Status s = find(name, &id);
  if (!ok(s)) return s;
  return set(id, value);
}

}  // namespace rvp::core
