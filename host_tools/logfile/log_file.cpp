#include "host_tools/logfile/log_file.hpp"

#include <algorithm>

#include "host_tools/logfile/file_image_device.hpp"
#include "host_tools/logfile/input_file.hpp"
#include "host_tools/logfile/memory_block_device.hpp"
#include "storage/log_reader.hpp"

namespace rvp::logfile {

uint64_t record_time_us(const rvp::proto::LogRecord& r) {
  switch (r.record_case()) {
    case rvp::proto::LogRecord::kBoot: return r.boot().t_us();
    case rvp::proto::LogRecord::kState: return r.state().t_us();
    case rvp::proto::LogRecord::kDisturbance: return r.disturbance().t_us();
    case rvp::proto::LogRecord::kRawSensors: return r.raw_sensors().t_us();
    case rvp::proto::LogRecord::kEvent: return r.event().t_us();
    case rvp::proto::LogRecord::kGap: return r.gap().t_first_us();
    case rvp::proto::LogRecord::RECORD_NOT_SET: break;
  }
  return 0;
}

const char* record_kind_name(const rvp::proto::LogRecord& r) {
  switch (r.record_case()) {
    case rvp::proto::LogRecord::kBoot: return "boot";
    case rvp::proto::LogRecord::kState: return "state";
    case rvp::proto::LogRecord::kDisturbance: return "disturbance";
    case rvp::proto::LogRecord::kRawSensors: return "raw_sensors";
    case rvp::proto::LogRecord::kEvent: return "event";
    case rvp::proto::LogRecord::kGap: return "gap";
    case rvp::proto::LogRecord::RECORD_NOT_SET: break;
  }
  return "none";
}

namespace {

bool is_arming(const rvp::proto::LogRecord& r) {
  return r.has_event() && r.event().has_arm() && r.event().arm().armed();
}

// LoadOptions' boot, else the last power-up that armed, else the last (log_file.hpp).
uint32_t select_boot(const std::vector<PowerUp>& ups, const LoadOptions& opt, const std::string& name) {
  if (opt.pick_boot) {
    for (const PowerUp& u : ups) {
      if (u.boot_id == opt.boot_id) return u.boot_id;
    }
    std::string have;
    for (const PowerUp& u : ups) have += (have.empty() ? "" : ", ") + std::to_string(u.boot_id);
    throw LogFileError(name + ": no power-up with boot id " + std::to_string(opt.boot_id) + " (the card has " +
                       (have.empty() ? std::string("none") : have) + ")");
  }
  for (auto it = ups.rbegin(); it != ups.rend(); ++it) {
    if (it->armed) return it->boot_id;
  }
  return ups.empty() ? 0 : ups.back().boot_id;
}

LogFile decode_medium(rvp::hal::BlockDevice& dev, uint64_t file_bytes, const std::string& name, const LoadOptions& opt) {
  LogFile log;
  log.path = name;
  log.stats.file_bytes = file_bytes;
  log.stats.sectors_total = dev.sector_count();
  rvp::storage::LogReader reader(dev);
  if (dev.sector_count() == 0 || reader.open() != rvp::Status::kOk) {
    throw LogFileError(name + ": not a log (no valid log sector found)");
  }
  rvp::storage::RecordView v{};
  rvp::Status st;
  uint64_t index = 0;
  std::vector<LogEntry> all;
  while ((st = reader.next(&v)) == rvp::Status::kOk) {
    LogEntry e;
    e.index = index++;
    e.boot_id = v.boot_id;
    e.encoded_bytes = v.len;
    if (!e.record.ParseFromArray(v.data, static_cast<int>(v.len)) ||
        e.record.record_case() == rvp::proto::LogRecord::RECORD_NOT_SET) {
      ++log.stats.undecodable;
      continue;
    }
    e.t_us = record_time_us(e.record);
    if (e.record.has_boot()) ++log.stats.boots;
    if (log.power_ups.empty() || log.power_ups.back().boot_id != e.boot_id) {
      log.power_ups.push_back(PowerUp{e.boot_id, 0, e.t_us, e.t_us, false});
    }
    PowerUp& u = log.power_ups.back();
    ++u.records;
    u.t_first_us = std::min(u.t_first_us, e.t_us);
    u.t_last_us = std::max(u.t_last_us, e.t_us);
    u.armed = u.armed || is_arming(e.record);
    all.push_back(std::move(e));
  }
  if (st != rvp::Status::kNotFound) {
    throw LogFileError(name + ": read error " + rvp::to_string(st));
  }
  const auto& d = reader.diagnostics();
  log.stats.sectors_read = d.sectors_read;
  log.stats.sectors_skipped = d.sectors_skipped;
  log.stats.sectors_cut = d.sectors_cut;
  log.stats.cut_damaged = d.cut_elsewhere;
  log.stats.records = index;
  if (d.sectors_read == 0) throw LogFileError(name + ": not a log (no valid log sector found)");
  log.boot_id = select_boot(log.power_ups, opt, name);
  bool have_boot = false;
  for (LogEntry& e : all) {
    if (e.boot_id != log.boot_id) continue;
    if (e.record.has_boot() && !have_boot) {
      log.boot = e.record.boot();
      have_boot = true;
    }
    log.records.push_back(std::move(e));
  }
  std::stable_sort(log.records.begin(), log.records.end(),
                   [](const LogEntry& a, const LogEntry& b) { return a.t_us < b.t_us; });
  return log;
}

}  // namespace

LogFile decode_log_image(const std::vector<uint8_t>& image, const std::string& name, const LoadOptions& opt) {
  MemoryBlockDevice dev(image);
  return decode_medium(dev, image.size(), name, opt);
}

LogFile load_log(const std::string& path, const LoadOptions& opt) {
  std::string error;
  if (!check_input_file(path, "an on-board log (onboard.rvlog or a card image)", &error)) throw LogFileError(error);
  // Read as the reader asks, not loaded: a card image can be the whole card (FileImageDevice).
  FileImageDevice dev;
  if (!dev.open(path, &error)) throw LogFileError(error);
  return decode_medium(dev, dev.file_bytes(), path, opt);
}

LogSilence longest_silence(const LogFile& log) {
  LogSilence worst;
  for (size_t i = 1; i < log.records.size(); ++i) {  // records are sorted by t_us
    const uint64_t gap_us = log.records[i].t_us - log.records[i - 1].t_us;
    if (gap_us > worst.length_us) worst = {gap_us, log.records[i - 1].t_us};
  }
  return worst;
}

}  // namespace rvp::logfile
