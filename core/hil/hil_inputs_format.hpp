// hil_inputs.bin (format v1, host_tools/fieldsim/SPEC.md): the commands and the logger/medium
// configuration of a `rvplayer fly` run, the companion of sensors.bin for HIL playback.
// Encoding and decoding of its pieces live here, in core, so the host writer and every target's
// reader share one definition. Little-endian, no padding. Complexity O(1) per call. Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/hil_command.hpp"
#include "core/hil/hil_config.hpp"
#include "hal/status.hpp"

namespace rvp::core::hil {

inline constexpr char kHilInputsMagic[8] = {'R', 'V', 'P', 'H', 'I', 'L', 'I', '1'};
inline constexpr uint16_t kHilInputsVersion = 1;
inline constexpr uint32_t kHilInputsHeaderBytes = 32;
inline constexpr uint32_t kHilCommandBytes = 40;
inline constexpr uint32_t kHilConfigMaxBytes = 1024;

// Config section entries (tag, u16 length, value); readers skip unknown tags.
enum class HilConfigTag : uint16_t { kLoggerModel = 1, kLoggerConfig = 2, kFirmwareBuild = 3, kLogMedium = 4 };

struct HilInputsHeader {
  uint16_t format_version;
  uint16_t command_bytes;
  uint16_t vehicle;
  uint16_t rate_hz;
  uint64_t seed;
  uint32_t config_bytes;
  uint32_t command_count;  // 0 = the writer did not finish
};

void encode_hil_inputs_header(const HilInputsHeader& h, uint8_t out[kHilInputsHeaderBytes]) noexcept;
[[nodiscard]] Status decode_hil_inputs_header(const uint8_t* in, HilInputsHeader* out) noexcept;

void encode_hil_command(const HilCommand& c, uint8_t out[kHilCommandBytes]) noexcept;
// kCorrupt on an unknown kind, an unterminated/unprintable name, or a bad mission command.
[[nodiscard]] Status decode_hil_command(const uint8_t* in, HilCommand* out) noexcept;

// Writes the config section into out (cap bytes); returns its length (0 if cap is too small).
uint32_t encode_hil_config(const HilConfig& c, uint8_t* out, uint32_t cap) noexcept;
// Parses a config section of `len` bytes; missing entries keep their defaults.
[[nodiscard]] Status decode_hil_config(const uint8_t* in, uint32_t len, HilConfig* out) noexcept;

}  // namespace rvp::core::hil
