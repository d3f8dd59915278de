#include "host_tools/fieldsim/autopilot_port.hpp"

#include <stdexcept>

#include "core/control/copter_autopilot.hpp"
#include "core/control/rover_autopilot.hpp"

namespace rvp::fieldsim {
namespace {

using rvp::core::CopterMode;
using rvp::core::RoverMode;

class CopterPort final : public AutopilotPort {
 public:
  double rate_hz() const override { return static_cast<double>(rvp::core::CopterAutopilot::kLoopRate_hz); }
  void set_event_sink(rvp::core::EventSink* sink) override { ap_.set_event_sink(sink); }
  rvp::Status set_param(const std::string& name, float value, uint64_t t_us) override {
    return ap_.set_param(name.c_str(), value, t_us);
  }
  rvp::Status set_mode(const std::string& mode, uint64_t t_us) override {
    CopterMode m;
    if (mode == "AUTO") m = CopterMode::kAuto;
    else if (mode == "LOITER" || mode == "HOLD") m = CopterMode::kLoiter;
    else if (mode == "LAND") m = CopterMode::kLand;
    else if (mode == "RTL") m = CopterMode::kRtl;
    else if (mode == "GUIDED") m = CopterMode::kGuided;
    else return rvp::Status::kInvalidArgument;
    return ap_.set_mode(m, t_us);
  }
  rvp::Status arm(bool a, uint64_t t_us) override { return a ? ap_.arm(t_us) : ap_.disarm(t_us); }
  void load_mission(const rvp::core::Mission& m, uint64_t t_us) override { ap_.load_mission(m, t_us); }
  rvp::core::ActuatorCommand update(const rvp::core::SensorFrame& f) override { return ap_.update(f); }
  const rvp::core::VehicleState& estimate() const override { return ap_.estimate(); }
  bool armed() const override { return ap_.armed(); }
  rvp::core::MissionProgress progress() const override { return ap_.mission_progress(); }
  const rvp::core::SafetyStatus& safety() const override { return ap_.safety(); }
  const rvp::core::NavTarget& nav_target() const override { return ap_.target(); }
  const rvp::core::AttitudeTarget& attitude_target() const override { return ap_.attitude_target(); }
  std::string mode_name() const override {
    switch (ap_.mode()) {
      case CopterMode::kAuto: return "AUTO";
      case CopterMode::kLoiter: return "LOITER";
      case CopterMode::kLand: return "LAND";
      case CopterMode::kRtl: return "RTL";
      case CopterMode::kGuided: return "GUIDED";
      case CopterMode::kStabilize: return "STABILIZE";
      case CopterMode::kAltHold: return "ALT_HOLD";
    }
    return "?";
  }

 private:
  rvp::core::CopterAutopilot ap_;
};

class RoverPort final : public AutopilotPort {
 public:
  double rate_hz() const override { return static_cast<double>(rvp::core::RoverAutopilot::kLoopRate_hz); }
  void set_event_sink(rvp::core::EventSink* sink) override { ap_.set_event_sink(sink); }
  rvp::Status set_param(const std::string& name, float value, uint64_t t_us) override {
    return ap_.set_param(name.c_str(), value, t_us);
  }
  rvp::Status set_mode(const std::string& mode, uint64_t t_us) override {
    RoverMode m;
    if (mode == "AUTO") m = RoverMode::kAuto;
    else if (mode == "HOLD" || mode == "LOITER") m = RoverMode::kHold;
    else if (mode == "RTL") m = RoverMode::kRtl;
    else if (mode == "GUIDED") m = RoverMode::kGuided;
    else return rvp::Status::kInvalidArgument;
    return ap_.set_mode(m, t_us);
  }
  rvp::Status arm(bool a, uint64_t t_us) override { return a ? ap_.arm(t_us) : ap_.disarm(t_us); }
  void load_mission(const rvp::core::Mission& m, uint64_t t_us) override { ap_.load_mission(m, t_us); }
  rvp::core::ActuatorCommand update(const rvp::core::SensorFrame& f) override { return ap_.update(f); }
  const rvp::core::VehicleState& estimate() const override { return ap_.estimate(); }
  bool armed() const override { return ap_.armed(); }
  rvp::core::MissionProgress progress() const override { return ap_.mission_progress(); }
  const rvp::core::SafetyStatus& safety() const override { return ap_.safety(); }
  const rvp::core::NavTarget& nav_target() const override { return ap_.target(); }
  const rvp::core::AttitudeTarget& attitude_target() const override { return ap_.attitude_target(); }
  std::string mode_name() const override {
    switch (ap_.mode()) {
      case RoverMode::kAuto: return "AUTO";
      case RoverMode::kHold: return "HOLD";
      case RoverMode::kRtl: return "RTL";
      case RoverMode::kGuided: return "GUIDED";
      case RoverMode::kManual: return "MANUAL";
    }
    return "?";
  }

 private:
  rvp::core::RoverAutopilot ap_;
};

}  // namespace

std::unique_ptr<AutopilotPort> make_autopilot_port(rvp::proto::VehicleType vehicle) {
  if (vehicle == rvp::proto::VEHICLE_QUAD) return std::make_unique<CopterPort>();
  if (vehicle == rvp::proto::VEHICLE_ROVER) return std::make_unique<RoverPort>();
  throw std::invalid_argument("no autopilot for this vehicle type");
}

rvp::core::Mission build_mission(const rvp::proto::Scenario& s) {
  using rvp::core::Mission;
  Mission m;
  const auto& mi = s.mission();
  const bool quad = s.vehicle() == rvp::proto::VEHICLE_QUAD;
  if (quad) {
    const double alt = mi.takeoff_alt_m() > 0.0 ? mi.takeoff_alt_m() : mi.waypoint(0).alt_m();
    (void)m.add(Mission::takeoff(static_cast<float>(alt)));
  }
  for (const auto& w : mi.waypoint()) {
    (void)m.add(Mission::waypoint(static_cast<float>(w.north_m()), static_cast<float>(w.east_m()),
                                  static_cast<float>(w.alt_m()), static_cast<float>(w.hold_s())));
  }
  if (quad && mi.land_at_end()) (void)m.add(Mission::land_here());
  return m;
}

}  // namespace rvp::fieldsim
