#include "host_tools/logfile/onboard_log_sink.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/hil/hil_lockstep.hpp"
#include "core/logger/gap_record_encoder.hpp"
#include "platform/hil/hil_log_setup.hpp"

namespace rvp::logfile {
namespace {
// The store buffer the M4 image has (core/hil/hil_config.hpp: one default, trade-off there).
constexpr uint32_t kStoreBufferSectors = core::hil::HilLogMedium{}.store_buffer_sectors;
}  // namespace

uint32_t OnboardLogSink::sectors_for_flight(double duration_s, double loop_rate_hz) {
  // Worst case per tick: Disturbance + two RawSensors + State + events, each < 112 B + 2 B item,
  // in 512 B sectors with 24 B header and commit items: 512 B per tick bounds it.
  const double ticks = std::ceil(std::max(0.0, duration_s) * loop_rate_hz) + 1.0;
  const double sectors = ticks + 4096.0;
  return sectors > 4.0e9 ? 4000000000u : static_cast<uint32_t>(sectors);
}

namespace {
core::hil::HilConfig hil_config_for(const core::LoggerModel& model, const core::AdaptiveLoggerConfig& cfg,
                                    uint32_t card_sectors) {
  core::hil::HilConfig h;
  h.model = model;
  h.logger = cfg;
  h.medium.sectors = card_sectors;
  h.medium.store_buffer_sectors = kStoreBufferSectors;
  if (cfg.firmware_build != nullptr) std::snprintf(h.firmware_build, sizeof h.firmware_build, "%s", cfg.firmware_build);
  return h;
}
}  // namespace

OnboardLogSink::OnboardLogSink(const core::LoggerModel& model, const core::AdaptiveLoggerConfig& cfg,
                               uint32_t card_sectors)
    : OnboardLogSink(hil_config_for(model, cfg, card_sectors)) {}

OnboardLogSink::OnboardLogSink(const core::hil::HilConfig& hil)
    : hil_(hil),
      dev_(hil_.medium.sectors, hil_.medium.preferred_write_sectors),
      store_buf_(size_t{hil_.medium.store_buffer_sectors} * rvp::hal::BlockDevice::kSectorBytes) {
  store_ = std::make_unique<storage::LogStore>(dev_, store_buf_.data(), hil_.medium.store_buffer_sectors,
                                               rvp::platform::hil::store_config(hil_.medium));
  if (store_->mount() != rvp::Status::kOk) throw std::runtime_error("on-board log: cannot mount the card");
  ring_ = std::make_unique<core::LoggerRing>();
  logger_ = std::make_unique<core::AdaptiveLogger>(
      *ring_, hil_.model, rvp::platform::hil::logger_config(hil_, store_->diagnostics().boot_id));
  writer_ = std::make_unique<storage::LogWriter<core::LoggerRing>>(*ring_, *store_, clock_, &core::encode_gap_record,
                                                                   nullptr, rvp::platform::hil::writer_config(hil_.medium));
}

void OnboardLogSink::on_tick(const rvp::fieldsim::TickRecord& r) {
  const uint64_t t_us = r.frame->t_us;
  if (timing_) {
    const auto a = std::chrono::steady_clock::now();
    logger_->tick(t_us, *r.frame, *r.estimate, *r.cmd);
    const auto b = std::chrono::steady_clock::now();
    tick_ns_.push_back(static_cast<uint32_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(b - a).count()));
  } else {
    logger_->tick(t_us, *r.frame, *r.estimate, *r.cmd);
  }
  clock_.set(t_us);
  (void)writer_->step();  // store errors are reported in the log's gap records
}

void OnboardLogSink::finish() {
  if (finished_) return;
  finished_ = true;
  (void)core::hil::hil_writer_finish(*writer_);  // the firmware images end the same way
}

void OnboardLogSink::write_file(const std::string& path) const {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out.write(reinterpret_cast<const char*>(image().data()), static_cast<std::streamsize>(image().size()));
    if (!out) throw std::runtime_error("write failed: " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace rvp::logfile
