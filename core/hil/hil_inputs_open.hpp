// open_hil_inputs — opens both HIL input streams (sensors.bin, hil_inputs.bin) and checks that
// they are a run the firmware images can play: a 400 Hz quad stream (HilVehicle is copter only).
// On failure *what names the stream at fault. Shared by the M4 image and the Linux firmware.
// Calling context: init, thread mode. Complexity: the two open()s. Allocates no.
#pragma once
#include "core/hil/hil_inputs_reader.hpp"
#include "core/hil/sensor_stream_reader.hpp"

namespace rvp::core::hil {

inline constexpr uint16_t kHilPlaybackRateHz = 400;

inline Status open_hil_inputs(SensorStreamReader& sensors, HilInputsReader& inputs, const char** what) noexcept {
  *what = "sensors.bin";
  Status st = sensors.open();
  if (!ok(st)) return st;
  if (sensors.header().vehicle != 1u || sensors.header().rate_hz != kHilPlaybackRateHz) {
    *what = "sensors.bin: not a 400 Hz quad stream";
    return Status::kUnsupported;
  }
  *what = "hil_inputs.bin";
  return inputs.open();
}

}  // namespace rvp::core::hil
