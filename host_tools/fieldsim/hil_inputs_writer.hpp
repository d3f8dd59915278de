// HilInputsWriter: writes hil_inputs.bin (format: SPEC.md next to this file), the companion of
// sensors.bin for hardware-in-the-loop playback: the HIL configuration (logger model and
// settings, Boot firmware_build, log medium and writer geometry) and every command the
// autopilot received, with the tick it preceded. Commands are captured by wrapping the flight's
// AutopilotPort (FlyOptions::wrap_autopilot = writer.wrapper()): the recording port forwards
// every call unchanged and counts update() calls to know the tick. Host only; throws
// std::runtime_error on I/O errors.
#pragma once
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "core/hil/hil_command.hpp"
#include "core/hil/hil_config.hpp"
#include "host_tools/fieldsim/autopilot_port.hpp"

namespace rvp::fieldsim {

class HilInputsWriter {
 public:
  HilInputsWriter(const std::string& path, uint16_t vehicle, uint16_t rate_hz, uint64_t seed,
                  const rvp::core::hil::HilConfig& config);
  ~HilInputsWriter();
  HilInputsWriter(const HilInputsWriter&) = delete;
  HilInputsWriter& operator=(const HilInputsWriter&) = delete;

  // The FlyOptions::wrap_autopilot hook: returns a port that records into this writer.
  std::function<std::unique_ptr<AutopilotPort>(std::unique_ptr<AutopilotPort>)> wrapper();

  void record(const rvp::core::hil::HilCommand& c);
  void close();  // patches command_count; throws on a write error
  uint32_t commands() const { return count_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  uint32_t count_ = 0;
  uint32_t config_bytes_ = 0;
  uint16_t vehicle_ = 0;
  uint16_t rate_hz_ = 0;
  uint64_t seed_ = 0;
};

}  // namespace rvp::fieldsim
