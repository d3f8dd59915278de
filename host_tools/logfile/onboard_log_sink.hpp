// OnboardLogSink: the vehicle's on-board logging stack riding along a field-simulator flight —
// exactly the firmware's code: core::AdaptiveLogger -> core::LoggerRing -> storage::LogWriter ->
// storage::LogStore, on a MemoryBlockDevice "card". Plugged into the runner as FlyOptions::tap
// (host_tools/fieldsim/flight_tap.hpp) by `rvplayer fly --model` and `rvplayer eval log-size`.
//
// Schedule (deterministic; the firmware's HIL playback must use the same to match bytes): events
// go to the logger as the autopilot emits them; per tick logger.tick(frame.t_us, frame, estimate,
// command), then one writer.step() with the writer's clock at the tick's t_us; finish() flushes.
// The medium image (image(), write_file()) is then byte-identical for the same scenario + seed.
// Host only. Not thread-safe (the runner is single-threaded).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/hil/hil_config.hpp"
#include "core/logger/adaptive_logger.hpp"
#include "core/logger/priority_ring.hpp"
#include "hal/clock.hpp"
#include "host_tools/fieldsim/flight_tap.hpp"
#include "host_tools/logfile/memory_block_device.hpp"
#include "storage/log_store.hpp"
#include "storage/log_writer.hpp"

namespace rvp::logfile {

class SimClock final : public rvp::hal::Clock {
 public:
  uint64_t now_us() const noexcept override { return t_us_; }
  void set(uint64_t t_us) noexcept { t_us_ = t_us; }

 private:
  uint64_t t_us_ = 0;
};

class OnboardLogSink final : public rvp::fieldsim::FlightTap {
 public:
  // cfg.boot_id is replaced by the store's boot id. card_sectors: size of the simulated card
  // (sectors_for_flight() gives one that a flight of that length cannot fill).
  OnboardLogSink(const core::LoggerModel& model, const core::AdaptiveLoggerConfig& cfg, uint32_t card_sectors);
  // Everything from a HIL configuration (the one `rvplayer fly` records in hil_inputs.bin): card
  // size and write geometry, store buffer, store / writer settings and the Boot firmware_build,
  // converted exactly as the firmware images do (platform/hil/hil_log_setup.hpp).
  explicit OnboardLogSink(const core::hil::HilConfig& hil);
  ~OnboardLogSink() override = default;

  void on_event(const rvp::core::Event& e) noexcept override { logger_->on_event(e); }
  void on_tick(const rvp::fieldsim::TickRecord& r) override;

  // Drains the ring and commits (call once after the flight). Idempotent.
  void finish();
  const std::vector<uint8_t>& image() const { return dev_.image(); }
  // Writes the medium image to `path` (via path.partial + rename). Throws std::runtime_error.
  void write_file(const std::string& path) const;

  core::AdaptiveLoggerDiagnostics logger_diagnostics() const { return logger_->diagnostics(); }
  const storage::LogWriterDiagnostics& writer_diagnostics() const { return writer_->diagnostics(); }
  storage::LogStoreDiagnostics store_diagnostics() const { return store_->diagnostics(); }

  // Wall-clock cost of every logger.tick() call (ns), recorded when enabled (benchmarks only).
  void enable_tick_timing(bool on) { timing_ = on; }
  const std::vector<uint32_t>& tick_ns() const { return tick_ns_; }

  // A card large enough for duration_s at loop_rate_hz even at alpha = 1 all the time.
  static uint32_t sectors_for_flight(double duration_s, double loop_rate_hz);

 private:
  core::hil::HilConfig hil_;  // the logger keeps references into it (model, firmware_build)
  MemoryBlockDevice dev_;
  std::vector<uint8_t> store_buf_;
  std::unique_ptr<storage::LogStore> store_;
  std::unique_ptr<core::LoggerRing> ring_;
  std::unique_ptr<core::AdaptiveLogger> logger_;
  SimClock clock_;
  std::unique_ptr<storage::LogWriter<core::LoggerRing>> writer_;
  bool finished_ = false;
  bool timing_ = false;
  std::vector<uint32_t> tick_ns_;
};

}  // namespace rvp::logfile
