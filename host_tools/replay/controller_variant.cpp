#include "host_tools/replay/controller_variant.hpp"

#include <stdexcept>

namespace rvp::replay {
namespace {

class NoCrashCheck final : public ControllerVariant {
 public:
  void start(rvp::fieldsim::AutopilotPort& ap, float, float) override {
    (void)ap.set_param("FS_CRASH_CHECK", 0.0f, 0);
  }
  void after_tick(rvp::fieldsim::AutopilotPort&, float, uint64_t) override {}
};

class CrashCheckAngleOnly final : public ControllerVariant {
 public:
  void start(rvp::fieldsim::AutopilotPort& ap, float crash_angle_deg, float crash_time_s) override {
    (void)ap.set_param("FS_CRASH_CHECK", 0.0f, 0);
    angle_rad_ = crash_angle_deg * 3.14159265f / 180.0f;
    time_s_ = crash_time_s;
  }
  void after_tick(rvp::fieldsim::AutopilotPort& ap, float dt_s, uint64_t t_us) override {
    const rvp::core::SafetyStatus& s = ap.safety();
    if (!ap.armed() || s.landed) {
      timer_s_ = 0.0f;
      return;
    }
    timer_s_ = s.att_error_rad > angle_rad_ ? timer_s_ + dt_s : 0.0f;
    if (timer_s_ >= time_s_) {
      (void)ap.arm(false, t_us);
      timer_s_ = 0.0f;
    }
  }

 private:
  float angle_rad_ = 0.5236f;
  float time_s_ = 2.0f;
  float timer_s_ = 0.0f;
};

}  // namespace

const std::vector<std::string>& controller_variant_names() {
  static const std::vector<std::string> names = {"no_crash_check", "crash_check_angle_only"};
  return names;
}

std::unique_ptr<ControllerVariant> make_controller_variant(const std::string& name) {
  if (name.empty()) return nullptr;
  if (name == "no_crash_check") return std::make_unique<NoCrashCheck>();
  if (name == "crash_check_angle_only") return std::make_unique<CrashCheckAngleOnly>();
  throw std::invalid_argument("controller variant '" + name + "' (known: no_crash_check, crash_check_angle_only)");
}

}  // namespace rvp::replay
