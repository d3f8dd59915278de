// LogFile: an on-board log (onboard.rvlog: a LogStore medium image, storage/SPEC.md) read back on
// the host and decoded with libprotobuf (proto/log.proto). Host only; the reading half used by
// `rvplayer log dump|stats`, the replayer and the forensics tools.
//
//   LogFile log = load_log("out/mot/onboard.rvlog");   // throws LogFileError on I/O / no log
//   for (const LogEntry& e : log.records) { if (e.record.has_event()) ... }
//
// records: every record the store recovered (storage's LogReader: committed and CRC-checked;
// damaged or stale sectors are skipped and counted in stats) of ONE power-up, decoded, sorted by
// time (stable: records with equal t_us keep their log order, e.g. an event before the tick it
// caused).
// Power-ups: a card keeps appending across power cycles, each with a new boot id and a clock that
// restarts at 0 (storage/SPEC.md), so two power-ups' records cannot share one timeline. The
// records are those of LoadOptions::boot_id if given, else of the last power-up that armed (a
// wreck powered up again on the ground, or a battery swap after the flight, adds a power-up that
// never armed: the flight is the one before), else of the last one. power_ups lists them all.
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
  uint32_t boot_id = 0;        // the power-up that wrote it (its sector's boot id)
  uint64_t index = 0;          // position in the log (0 = first record stored)
  uint32_t encoded_bytes = 0;  // bytes of the LogRecord in the store (without the length prefix)
  rvp::proto::LogRecord record;
};

struct LogLoadStats {
  uint64_t file_bytes = 0;
  uint32_t sectors_total = 0;
  uint32_t sectors_read = 0;     // sectors read in the log window (sectors_skipped included)
  uint32_t sectors_skipped = 0;  // corrupt or stale sectors rejected by the store's recovery
  // Valid sectors whose tail after the last valid commit is not padding (records there lost):
  // cut_damaged of them inside a power-up (damage), the rest a power-up's last sector (a write
  // cut by power loss, which the store's recovery expects).
  uint32_t sectors_cut = 0;
  uint32_t cut_damaged = 0;
  uint64_t records = 0;          // records recovered
  uint64_t undecodable = 0;      // recovered records libprotobuf could not parse
  uint32_t boots = 0;            // Boot records (one per power-up)
};

// One power-up's share of the card, in the order the card holds them.
struct PowerUp {
  uint32_t boot_id = 0;
  uint64_t records = 0;            // decoded records
  uint64_t t_first_us = 0, t_last_us = 0;
  bool armed = false;              // it logged an arming
};

struct LoadOptions {
  bool pick_boot = false;  // true: the records of boot_id (LogFileError if the card has none)
  uint32_t boot_id = 0;
};

struct LogFile {
  std::string path;
  std::vector<LogEntry> records;  // of the selected power-up, sorted by t_us, stable
  LogLoadStats stats;             // of the whole card
  // The selected power-up's first Boot record (vehicle, model id/digest, rates); default if it
  // has none.
  rvp::proto::Boot boot;
  std::vector<PowerUp> power_ups;  // every power-up on the card, in card order
  uint32_t boot_id = 0;            // the selected one
};

// Reads and decodes a log file. Throws LogFileError if the file cannot be read, holds no valid
// log sector at all, or lacks the power-up asked for.
LogFile load_log(const std::string& path, const LoadOptions& opt = {});
// The same over a medium image in memory (tests, rvplayer fly).
LogFile decode_log_image(const std::vector<uint8_t>& image, const std::string& name = "<memory>",
                         const LoadOptions& opt = {});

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
