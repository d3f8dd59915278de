// Flight modes, numbered as ArduCopter / ArduRover so logs compare with DataFlash MODE messages.
#pragma once

#include <cstdint>

namespace rvp::core {

enum class CopterMode : uint8_t {
  kStabilize = 0,  // not implemented (no pilot input): set_mode returns kUnsupported
  kAltHold = 2,    // not implemented
  kAuto = 3,
  kGuided = 4,
  kLoiter = 5,
  kRtl = 6,
  kLand = 9,
};

enum class RoverMode : uint8_t {
  kManual = 0,  // not implemented
  kHold = 4,
  kAuto = 10,
  kRtl = 11,
  kGuided = 15,
};

}  // namespace rvp::core
