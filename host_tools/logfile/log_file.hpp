// LogFile: an on-board log (onboard.rvlog: a LogStore medium image, storage/SPEC.md) read back on
// the host and decoded with libprotobuf (proto/log.proto). Host only; the reading half used by
// `rvplayer log dump|stats`, the replayer and the forensics tools.
//
//   LogFile log = load_log("out/mot/onboard.rvlog");   // throws LogFileError on I/O / no log
//   for (const LogEntry& e : log.records) { if (e.record.has_event()) ... }
//
// records: every record the store recovered (storage's LogReader: committed and CRC-checked;
// damaged or stale sectors are skipped and counted in stats), decoded, sorted by time (stable:
// records with equal t_us keep their log order, e.g. an event before the tick it caused).
// Time of a record: its t_us (Gap: t_first_us). A record libprotobuf cannot parse is counted in
// stats.undecodable and left out.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "log.pb.h"

namespace rvp::logfile {

struct LogFileError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LogEntry {
  uint64_t t_us = 0;
  uint64_t index = 0;          // position in the log (0 = first record stored)
  uint32_t encoded_bytes = 0;  // bytes of the LogRecord in the store (without the length prefix)
  rvp::proto::LogRecord record;
};

struct LogLoadStats {
  uint64_t file_bytes = 0;
  uint32_t sectors_total = 0;
  uint32_t sectors_read = 0;     // valid sectors in the log window
  uint32_t sectors_skipped = 0;  // corrupt or stale sectors rejected by the store's recovery
  uint64_t records = 0;          // records recovered
  uint64_t undecodable = 0;      // recovered records libprotobuf could not parse
  uint32_t boots = 0;            // Boot records (one per power-up)
};

struct LogFile {
  std::string path;
  std::vector<LogEntry> records;  // sorted by t_us, stable
  LogLoadStats stats;
  // The first Boot record (vehicle, model id/digest, rates); default if the log has none.
  rvp::proto::Boot boot;
};

// Reads and decodes a log file. Throws LogFileError if the file cannot be read or holds no valid
// log sector at all.
LogFile load_log(const std::string& path);
// The same over a medium image in memory (tests, rvplayer fly).
LogFile decode_log_image(const std::vector<uint8_t>& image, const std::string& name = "<memory>");

// The longest stretch of the log without any record, and the time of the record before it. A
// vehicle writes a State record every 0.5 s, so more is a hole (logging stopped, a card dropout,
// two flights in one file) that a replay would tick through. {0, 0} for fewer than two records.
struct LogSilence {
  uint64_t length_us = 0;
  uint64_t after_us = 0;
};
LogSilence longest_silence(const LogFile& log);

// Time of a record (t_us of its message; Gap: t_first_us; 0 for an empty record).
uint64_t record_time_us(const rvp::proto::LogRecord& r);
// "boot", "state", "disturbance", "raw_sensors", "event", "gap" or "none".
const char* record_kind_name(const rvp::proto::LogRecord& r);

}  // namespace rvp::logfile
