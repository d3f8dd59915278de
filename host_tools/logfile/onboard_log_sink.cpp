#include "host_tools/logfile/onboard_log_sink.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/logger/gap_record_encoder.hpp"

namespace rvp::logfile {
namespace {
constexpr uint32_t kStoreBufferSectors = 8;
}  // namespace

uint32_t OnboardLogSink::sectors_for_flight(double duration_s, double loop_rate_hz) {
  // Worst case per tick: Disturbance + two RawSensors + State + events, each < 112 B + 2 B item,
  // in 512 B sectors with 24 B header and commit items: 512 B per tick bounds it.
  const double ticks = std::ceil(std::max(0.0, duration_s) * loop_rate_hz) + 1.0;
  const double sectors = ticks + 4096.0;
  return sectors > 4.0e9 ? 4000000000u : static_cast<uint32_t>(sectors);
}

OnboardLogSink::OnboardLogSink(const core::LoggerModel& model, const core::AdaptiveLoggerConfig& cfg,
                               uint32_t card_sectors)
    : dev_(card_sectors), store_buf_(kStoreBufferSectors * rvp::hal::BlockDevice::kSectorBytes), model_(model) {
  store_ = std::make_unique<storage::LogStore>(dev_, store_buf_.data(), kStoreBufferSectors, storage::LogStoreConfig{});
  if (store_->mount() != rvp::Status::kOk) throw std::runtime_error("on-board log: cannot mount the card");
  core::AdaptiveLoggerConfig c = cfg;
  c.boot_id = store_->diagnostics().boot_id;
  ring_ = std::make_unique<core::LoggerRing>();
  logger_ = std::make_unique<core::AdaptiveLogger>(*ring_, model_, c);
  writer_ = std::make_unique<storage::LogWriter<core::LoggerRing>>(*ring_, *store_, clock_, &core::encode_gap_record,
                                                                   nullptr);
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
  uint32_t drained = 0;
  do {
    (void)writer_->step(&drained);
  } while (drained != 0);
  (void)writer_->flush();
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
