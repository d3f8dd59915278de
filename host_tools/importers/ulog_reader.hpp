// UlogReader: reads a PX4 ULog file (.ulg) into memory: the header, the format definitions, the
// info and parameter messages, and every logged topic's samples decoded into named numeric
// columns. Host only; allocation is fine.
//
// Format (PX4 "ULog File Format", version 1; little endian): a 16-byte header ("ULog" 01 12 35,
// version, uint64 start time), then messages of a 3-byte header (uint16 payload size, uint8
// type) and a payload. Types read: B flag bits, F formats, I info, M multi-info, P parameters
// (before the first A: initial values; after: changes), Q default parameters, A add-logged,
// R remove-logged, D data, L logged string, C tagged string, S sync, O dropout.
//
// Columns: a topic's format is flattened into leaves named as pyulog does: "x", "q[0]",
// "a.b", "a[1].b[2]"; every leaf is a double (bool/char as 0/1 or the byte value). `_padding`
// fields are skipped. A data message shorter than its format by at most 8 bytes (PX4 leaves out the
// trailing padding) leaves the missing leaves NaN; one shorter still is damage (PX4 writes every
// data message at its format's size): counted in data_truncated and not decoded, so a sample
// stored holds at most one double per byte of its message's body, plus 8 (a leaf is >= 1 byte).
//
// Robustness (a log from a crashed vehicle is the normal case here):
//   - a last message cut off by the end of the file: dropped, `truncated_at` set;
//   - a message that cannot be valid (a type byte that is no letter, a size running past the end
//     of the file while data follows, a payload too short for its type, a data message more than
//     8 bytes longer than its format): reading resumes after
//     the next sync message (S) if there is one, else at the next data message of a logged topic
//     whose size fits its format and which a valid message header follows (`resyncs_by_scan`);
//     resyncs are counted with their offsets; with neither the rest of the file is unread;
//   - a letter type this reader does not know: skipped by its size, counted per type;
//   - data of a msg_id never added: counted and skipped;
//   - an add-logged message (A) naming no format defined before it: counted (adds_without_format),
//     no topic; its msg_id is unsubscribed (PX4 defines every format before the data section);
//   - a format with a name (topic, field or type) longer than 255 bytes: no PX4 format (its names
//     are identifiers of tens of bytes; 255 is the longest "type name" key an I message can carry),
//     counted in bad_formats, its topics not decoded. The column names a file builds total at most
//     8 MiB (a real log's, well under 1 MB), later topics past that are counted in bad_formats too.
// Not a ULog at all (short, wrong magic, unknown incompatible flag bits): UlogError with the file
// offset and what was expected there.
#pragma once
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace rvp::importers {

struct UlogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct UlogField {
  std::string type;  // "float", "uint8_t", or a nested format's name
  std::string name;
  int array_len = 0;  // 0: a scalar
};

struct UlogFormat {
  std::string name;
  std::vector<UlogField> fields;
};

struct UlogSample {
  uint64_t t_us = 0;           // the "timestamp" leaf (0 if the format has none)
  std::vector<double> values;  // one per UlogTopic::columns
};

struct UlogTopic {
  std::string name;
  uint8_t multi_id = 0;
  std::vector<std::string> columns;  // flattened leaf names
  std::vector<UlogSample> samples;   // in file order
  uint64_t messages = 0;             // data messages seen (also when not decoded)
  bool decoded = true;               // false: only counted (UlogReadOptions::topics)

  // Index of a column, -1 if absent.
  int column(const std::string& leaf) const;
};

struct UlogParamChange {
  uint64_t t_us;  // the last data timestamp before it (P messages carry no time)
  std::string name;
  double value;
};

struct UlogString {
  uint64_t t_us;
  uint8_t level;  // '0'..'7' as in syslog (ASCII digit, as PX4 writes it)
  int tag;        // -1 for L
  std::string text;
};

struct UlogDropout {
  uint64_t file_offset;
  uint64_t t_us;  // last data timestamp before it
  uint16_t duration_ms;
};

struct UlogStats {
  std::map<char, uint64_t> messages;   // per known type
  std::map<int, uint64_t> unknown_types;  // letter types this reader does not know
  uint64_t data_unknown_msg_id = 0;
  uint64_t adds_without_format = 0;  // A messages of a topic no F defined (no topic made)
  uint64_t data_short = 0;  // shorter than the format by <= 8 bytes (missing leaves NaN)
  uint64_t data_truncated = 0;  // shorter than the format by more: damaged, not decoded
  uint64_t data_long = 0;   // longer than the format by <= 8 bytes (extra bytes ignored)
  uint64_t bad_formats = 0;  // F messages that do not parse
  std::vector<uint64_t> resync_offsets;  // where a corrupt message was found
  uint64_t skipped_bytes = 0;            // between a corrupt message and where reading resumed
  uint64_t resyncs_by_scan = 0;          // resumed without a sync message (plausible data found)
  int64_t truncated_at = -1;             // offset of a last message cut off by the end of file
  int64_t unread_from = -1;              // corrupt with no sync after: the rest is unread
};

struct UlogFile {
  std::string path;
  uint8_t version = 0;
  uint64_t start_us = 0;
  bool data_appended = false;
  std::map<std::string, UlogFormat> formats;
  std::map<std::string, std::string> info;  // I and M (continued values concatenated)
  std::map<std::string, double> initial_params;
  std::map<std::string, double> default_params;  // Q (the last one per name)
  std::vector<UlogParamChange> param_changes;
  std::vector<UlogTopic> topics;  // in order of their first A message
  std::vector<UlogString> strings;
  std::vector<UlogDropout> dropouts;
  UlogStats stats;

  // The topic of that name and instance, nullptr if not logged.
  const UlogTopic* topic(const std::string& name, uint8_t multi_id = 0) const;
};

struct UlogReadOptions {
  std::set<std::string> topics;  // decode only these (others counted); empty: decode all
};

// Parses a ULog image. `name` names it in errors. Throws UlogError.
UlogFile parse_ulog(const std::vector<uint8_t>& bytes, const std::string& name, const UlogReadOptions& opt = {});
// Reads and parses a file. Throws UlogError (also for I/O).
UlogFile read_ulog(const std::string& path, const UlogReadOptions& opt = {});

}  // namespace rvp::importers
