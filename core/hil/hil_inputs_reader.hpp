// HilInputsReader — parses hil_inputs.bin (format v1, host_tools/fieldsim/SPEC.md): the HIL
// configuration and the command stream of a `rvplayer fly` run, from any ByteSource.
// Outside bytes: every field is checked; kCorrupt for a bad or truncated stream, ticks must not
// decrease, a counted stream must end exactly after command_count records. An unfinished one
// (command_count 0) yields its whole records.
// Calling context: thread mode / a normal thread. RAM: ~100 B + HilConfig (~300 B) while open()
// runs a 1 KiB stack buffer. Complexity: open() O(config bytes), next() O(1). Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/byte_source.hpp"
#include "core/hil/hil_inputs_format.hpp"

namespace rvp::core::hil {

class HilInputsReader {
 public:
  explicit HilInputsReader(ByteSource& src) noexcept : src_(src) {}

  // Header + config section. kIoError, kCorrupt.
  [[nodiscard]] Status open() noexcept;
  const HilInputsHeader& header() const noexcept { return header_; }
  const HilConfig& config() const noexcept { return config_; }

  // Next command: kOk, kNotFound at the regular end, kCorrupt, kIoError (sticky).
  [[nodiscard]] Status next(HilCommand* out) noexcept;

 private:
  ByteSource& src_;
  HilInputsHeader header_{};
  HilConfig config_{};
  uint32_t read_{0};
  uint64_t last_tick_{0};
  Status sticky_{Status::kInvalidArgument};
};

}  // namespace rvp::core::hil
