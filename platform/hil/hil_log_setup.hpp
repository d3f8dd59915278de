// HIL log setup shared by the firmware images (platform/stm32/firmware, platform/linux
// firmware_main): turns the HilConfig read from hil_inputs.bin into the LogStore / LogWriter /
// AdaptiveLogger settings, so every target builds its log pipeline from the same numbers.
// Header-only; depends on core and storage only (no OS). Allocates no. Callable at init.
#pragma once
#include <cstdint>

#include "core/hil/hil_config.hpp"
#include "storage/log_store.hpp"
#include "storage/log_writer.hpp"

namespace rvp::platform::hil {

inline storage::LogStoreConfig store_config(const core::hil::HilLogMedium& m) noexcept {
  storage::LogStoreConfig c;
  c.full_policy = m.full_policy == 1u ? storage::FullPolicy::kOverwriteOldest : storage::FullPolicy::kStop;
  c.seal_on_sync = m.seal_on_sync;
  return c;
}

inline storage::LogWriterConfig writer_config(const core::hil::HilLogMedium& m) noexcept {
  storage::LogWriterConfig c;
  c.max_records_per_step = m.writer_max_records_per_step;
  c.sync_every_records = m.writer_sync_every_records;
  c.sync_interval_us = m.writer_sync_interval_us;
  c.sync_after_event = m.writer_sync_after_event;
  return c;
}

// The logger settings of the recorded run with the mounted store's boot id. firmware_build
// points into `cfg` (it must outlive the logger): a HIL replay reproduces the log of the run it
// replays, Boot record included, so it writes the recorded build string, not its own.
inline core::AdaptiveLoggerConfig logger_config(const core::hil::HilConfig& cfg, uint64_t boot_id) noexcept {
  core::AdaptiveLoggerConfig c = cfg.logger;
  c.boot_id = boot_id;
  c.firmware_build = cfg.firmware_build[0] != '\0' ? cfg.firmware_build : nullptr;
  return c;
}

}  // namespace rvp::platform::hil
