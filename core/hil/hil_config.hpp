// HilConfig — everything besides the sensor frames and commands that decides the bytes of the
// on-board log: the logger's model and settings, the Boot record's firmware_build string, and
// the log medium / writer geometry. rvplayer fly writes it into hil_inputs.bin (SPEC.md of
// host_tools/fieldsim) so that HIL playback on the M4, the A7 and x86-64 configures itself from
// the same numbers instead of three copies of constants.
// Storage settings are plain integers here (core must not depend on storage/); the composition
// root converts them to LogStoreConfig / LogWriterConfig.
// Plain data, trivially copyable. Allocates no. Callable from any context.
#pragma once
#include <cstdint>
#include <type_traits>

#include "core/logger/adaptive_logger.hpp"
#include "core/logger/logger_model.hpp"

namespace rvp::core::hil {

struct HilLogMedium {
  uint32_t sectors = 4096;                 // medium size (2 MiB); unwritten sectors stay zero
  uint32_t preferred_write_sectors = 8;
  // LogStore sector buffer (RAM: x 512 B). 4 sectors (2 KiB), the ONE default of rvplayer fly and
  // the M4 image (hil_firmware_m4.cpp sizes its static buffer from it). Trade-off vs the card's
  // preferred write (8 sectors = 4 KiB above): the store batches min(buffer, preferred) sectors
  // per device write, so full-rate bursts go out as 2 KiB multi-block writes instead of 4 KiB —
  // twice the commands for the same bytes, which an SD card absorbs easily at the logger's worst
  // case (alpha = 1: ~60 KB/s, i.e. ~30 writes/s, against a card's MB/s), and no change at the
  // adaptive rates, where the writer's sync (every 64 records / 200 ms / event) flushes < 4
  // sectors anyway. The sector contents, hence the log bytes, do not depend on the batch size.
  // What it buys: 2 KiB of the M4's 16 KiB logger RAM budget (issue 5). A card whose controller
  // really needs 4 KiB-aligned programs would want 8 here and the RAM found elsewhere.
  uint32_t store_buffer_sectors = 4;
  uint8_t full_policy = 0;                 // storage::FullPolicy
  bool seal_on_sync = false;
  uint32_t writer_max_records_per_step = 64;
  uint32_t writer_sync_every_records = 64;
  uint64_t writer_sync_interval_us = 200000;
  bool writer_sync_after_event = true;
};

struct HilConfig {
  LoggerModel model{};
  AdaptiveLoggerConfig logger{};  // boot_id comes from the store, firmware_build from below
  char firmware_build[pb::kFirmwareBuildChars + 1] = {};  // "" = the target's own string
  HilLogMedium medium{};
};
static_assert(std::is_trivially_copyable_v<HilConfig>);

}  // namespace rvp::core::hil
