// HilLogPipeline — the vehicle side of HIL playback as one object, shared by the M4 image and
// the Linux firmware build so both assemble it identically from the recorded HilConfig:
// LogStore (on the caller's card, sector buffer inside) mounted first, because the logger's Boot
// record needs the store's boot id; then the reference autopilot, the AdaptiveLogger on the
// caller's ring, the HilVehicle tying them, the writer's lockstep clock and the LogWriter.
// Construct it once as a static (no heap); check mount_status() before using anything else.
// `ring` and `card` must outlive it; `cfg` is copied (the logger keeps pointers into it).
// Calling context: composition root (init); afterwards vehicle() belongs to the control
// context and writer()/clock() to the writer. RAM: sizeof(*this) ≈ autopilot (~7 KiB) + logger
// + writer + store + kMaxBufferSectors x 512 B. Allocates no.
#pragma once
#include <cstdint>

#include "core/control/copter_autopilot.hpp"
#include "core/hil/hil_config.hpp"
#include "core/hil/hil_lockstep.hpp"
#include "core/hil/hil_vehicle.hpp"
#include "core/logger/adaptive_logger.hpp"
#include "core/logger/gap_record_encoder.hpp"
#include "core/logger/priority_ring.hpp"
#include "hal/block_device.hpp"
#include "platform/hil/hil_log_setup.hpp"
#include "storage/log_store.hpp"
#include "storage/log_writer.hpp"

namespace rvp::platform::hil {

template <uint32_t kMaxBufferSectors>
class HilLogPipeline {
 public:
  HilLogPipeline(hal::BlockDevice& card, core::LoggerRing& ring, const core::hil::HilConfig& cfg) noexcept
      : cfg_(cfg),
        buffer_sectors_(cfg_.medium.store_buffer_sectors <= kMaxBufferSectors ? cfg_.medium.store_buffer_sectors
                                                                             : kMaxBufferSectors),
        store_(card, buffer_, buffer_sectors_, store_config(cfg_.medium)),
        mount_status_(cfg_.medium.store_buffer_sectors <= kMaxBufferSectors ? store_.mount() : Status::kNoSpace),
        logger_(ring, cfg_.model, logger_config(cfg_, store_.diagnostics().boot_id)),
        vehicle_(autopilot_, logger_),
        writer_(ring, store_, clock_, &core::encode_gap_record, nullptr, writer_config(cfg_.medium)) {}

  // kOk, kNoSpace (the recorded store buffer exceeds kMaxBufferSectors) or the mount error.
  Status mount_status() const noexcept { return mount_status_; }

  core::hil::HilVehicle& vehicle() noexcept { return vehicle_; }
  core::hil::HilWriterClock& clock() noexcept { return clock_; }
  storage::LogWriter<core::LoggerRing>& writer() noexcept { return writer_; }
  const core::AdaptiveLogger& logger() const noexcept { return logger_; }

  // Static RAM of the logger's own parts (benchmarks): logger, writer, store, sector buffer.
  static constexpr uint32_t kLoggerBytes = sizeof(core::AdaptiveLogger);
  static constexpr uint32_t kWriterBytes = sizeof(storage::LogWriter<core::LoggerRing>);
  static constexpr uint32_t kStoreBytes = sizeof(storage::LogStore);
  static constexpr uint32_t kBufferBytes = kMaxBufferSectors * hal::BlockDevice::kSectorBytes;

 private:
  core::hil::HilConfig cfg_;
  uint32_t buffer_sectors_;
  uint8_t buffer_[kMaxBufferSectors * hal::BlockDevice::kSectorBytes];
  storage::LogStore store_;
  Status mount_status_;
  core::CopterAutopilot autopilot_;
  core::AdaptiveLogger logger_;
  core::hil::HilVehicle vehicle_;
  core::hil::HilWriterClock clock_;
  storage::LogWriter<core::LoggerRing> writer_;
};

}  // namespace rvp::platform::hil
