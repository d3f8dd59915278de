// ControllerTrace: the instrumentation log a MAYDAY-style forensic tool (paper §II, ref. [25])
// needs from the vehicle: at every control tick, each controller's reference and the state it
// controls, reduced here to the tracking error of the controller. It is recorded by a tap on the
// simulated vehicle (it reads only the autopilot's targets and its own estimate), never from the
// truth plant. RVPlayer does not need it; it exists to measure the MAYDAY baseline against
// RVPlayer on the same flights (Table VIII), including what it costs to log.
// Host only.
#pragma once
#include <array>
#include <cstdint>

#include "host_tools/fieldsim/flight_runner.hpp"

namespace rvp::fieldsim {

// The controllers of the reference autopilot (core/control), ArduPilot's code regions:
// copter AC_PosControl position and velocity loops, AC_AttitudeControl angle and rate loops;
// rover AR_WPNav/L1 navigation, AR_AttitudeControl speed and steering-rate loops.
enum class Controller : uint8_t { kPosition, kVelocity, kAttitude, kRate, kNavigation, kSpeed, kSteering };
inline constexpr int kControllerCount = 7;

const char* controller_name(Controller c);

struct ControllerSample {
  double t_s = 0.0;
  bool active = false;  // the autopilot had a navigation target (armed, flying a leg or holding)
  std::array<float, kControllerCount> error{};  // |reference - state| (m, m/s, rad, rad/s)
};

// MAYDAY records each controller's reference and state vectors (3 floats each) every tick:
// copter 4 controllers, rover 3 (navigation: target position and position).
inline constexpr int kMaydayFloatsPerTickCopter = 4 * 6;
inline constexpr int kMaydayFloatsPerTickRover = 3 * 6;

// The tracking errors of one tick of the flight runner (r.nav_target and r.attitude_target set).
ControllerSample controller_sample_of(const TickRecord& r, bool rover);

}  // namespace rvp::fieldsim
