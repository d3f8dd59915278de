#include "host_tools/logfile/log_file.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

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

LogFile decode_log_image(const std::vector<uint8_t>& image, const std::string& name) {
  LogFile log;
  log.path = name;
  log.stats.file_bytes = image.size();
  MemoryBlockDevice dev(image);
  log.stats.sectors_total = dev.sector_count();
  rvp::storage::LogReader reader(dev);
  if (dev.sector_count() == 0 || reader.open() != rvp::Status::kOk) {
    throw LogFileError(name + ": not a log (no valid log sector found)");
  }
  bool have_boot = false;
  rvp::storage::RecordView v{};
  rvp::Status st;
  uint64_t index = 0;
  while ((st = reader.next(&v)) == rvp::Status::kOk) {
    LogEntry e;
    e.index = index++;
    e.encoded_bytes = v.len;
    if (!e.record.ParseFromArray(v.data, static_cast<int>(v.len)) ||
        e.record.record_case() == rvp::proto::LogRecord::RECORD_NOT_SET) {
      ++log.stats.undecodable;
      continue;
    }
    e.t_us = record_time_us(e.record);
    if (e.record.has_boot()) {
      ++log.stats.boots;
      if (!have_boot) log.boot = e.record.boot();
      have_boot = true;
    }
    log.records.push_back(std::move(e));
  }
  if (st != rvp::Status::kNotFound) {
    throw LogFileError(name + ": read error " + rvp::to_string(st));
  }
  const auto& d = reader.diagnostics();
  log.stats.sectors_read = d.sectors_read;
  log.stats.sectors_skipped = d.sectors_skipped;
  log.stats.records = index;
  if (d.sectors_read == 0) throw LogFileError(name + ": not a log (no valid log sector found)");
  std::stable_sort(log.records.begin(), log.records.end(),
                   [](const LogEntry& a, const LogEntry& b) { return a.t_us < b.t_us; });
  return log;
}

LogFile load_log(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw LogFileError(path + ": cannot open");
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw LogFileError(path + ": read failed");
  return decode_log_image(bytes, path);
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
