// DataFlash reader: the binary log ArduPilot writes to its SD card (.bin), decoded message by
// message. Host only; errors throw DataflashError ("FILE: offset N: ...").
//
// The format, as ArduPilot's AP_Logger writes it: every message is 0xA3 0x95 <type> + payload,
// little-endian, packed. Type 128 (FMT, 89 bytes) defines a type: its total length (header
// included), a 4-char name, a format string of up to 16 chars, one per field, and the fields'
// comma-separated labels (64 chars). Field chars: b/B int8/uint8, h/H int16/uint16, i/I
// int32/uint32, q/Q int64/uint64, f float, d double, g float16, n/N/Z char[4]/[16]/[64],
// c/C int16/uint16 x100, e/E int32/uint32 x100, L int32 lat/lng x1e7 deg, M uint8 flight mode,
// a int16[32]. number() applies the scales (c/C/e/E * 0.01, L * 1e-7).
//
// Damage a real card shows, and what the reader does about it (counted in ReadStats):
//   - garbage between messages (a half-written sector, a reused card): bytes are skipped up to
//     the next header whose type has a FMT and whose message fits, followed by another header or
//     the end of the file (two consistent headers in a row make a false sync unlikely). The
//     message right before garbage is skipped with it: DataFlash has no checksum, and the damage
//     that wrote the garbage may have begun inside it (messages_before_garbage);
//   - a header of a type no FMT defined: skipped like garbage (its length is unknown);
//   - a FMT whose length disagrees with its format string: its messages are framed by the
//     declared length but not decoded (bad_length_messages);
//   - a torn last message (power cut mid-write): its bytes are counted, the rest is kept.
// A file with no FMT message at all is not DataFlash: DataflashError naming what was found.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rvp::importers::dataflash {

struct DataflashError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr uint8_t kHead1 = 0xA3;
inline constexpr uint8_t kHead2 = 0x95;
inline constexpr uint8_t kFmtType = 128;
inline constexpr size_t kHeaderBytes = 3;
inline constexpr size_t kFmtBytes = 89;

// Bytes a field of format char c occupies; 0 for a char that is not a DataFlash field type.
size_t field_bytes(char c);

struct MessageFormat {
  uint8_t type = 0;
  uint8_t length = 0;  // whole message, header included
  std::string name;
  std::string format;
  std::vector<std::string> labels;
  std::vector<size_t> offsets;  // of each field, from the start of the payload
  bool decodable = false;       // format chars valid, one label per field, sizes == length - 3

  // Index of the field labelled `label`, or -1.
  int index_of(const std::string& label) const;
};

// One message, decoded on demand from the file's bytes (valid during the visitor's call).
class MessageView {
 public:
  MessageView(const MessageFormat& fmt, const uint8_t* payload, uint64_t offset)
      : fmt_(fmt), payload_(payload), offset_(offset) {}
  const MessageFormat& format() const { return fmt_; }
  const std::string& name() const { return fmt_.name; }
  uint64_t offset() const { return offset_; }  // of the header in the file
  size_t field_count() const { return fmt_.format.size(); }
  char type_char(size_t field) const { return fmt_.format[field]; }

  // Numeric value with the format's scale; NaN for text and array fields.
  double number(size_t field) const;
  // Text of n/N/Z fields up to the first NUL; "" for other fields.
  std::string text(size_t field) const;
  // The 32 values of an 'a' field; empty for other fields.
  std::vector<int16_t> array(size_t field) const;

  bool has(const std::string& label) const { return fmt_.index_of(label) >= 0; }
  // number() of the field labelled `label`, or `fallback` if the message has none.
  double get(const std::string& label, double fallback = 0.0) const;

 private:
  const MessageFormat& fmt_;
  const uint8_t* payload_;
  uint64_t offset_;
};

struct ReadStats {
  uint64_t file_bytes = 0;
  uint64_t messages = 0;              // decoded and handed to the visitor (FMT included)
  uint64_t garbage_bytes = 0;         // skipped between messages (unknown types included)
  uint64_t garbage_runs = 0;          // separate stretches of skipped bytes
  uint64_t unknown_type_headers = 0;  // headers of a type no FMT defined, met where a message began
  uint64_t bad_length_messages = 0;   // messages of a FMT whose length disagrees with its format
  uint64_t torn_tail_bytes = 0;       // an incomplete last message
  uint64_t first_garbage_offset = 0;  // where the first skipped run began (if garbage_runs > 0)
  // Messages of a defined type skipped with the garbage right after them (counted in garbage_bytes,
  // not in unknown_type_headers); the first one's offset and type name.
  uint64_t messages_before_garbage = 0;
  uint64_t first_message_before_garbage_offset = 0;
  std::string first_message_before_garbage_name;
  std::map<std::string, uint64_t> per_name;  // decoded messages per type name
};

using Visitor = std::function<void(const MessageView&)>;

// Decodes every message in time-of-writing order, calling `visit` for each (FMT included).
// `name` is the file name used in errors. Throws DataflashError if no FMT message is found.
ReadStats read_dataflash(const std::vector<uint8_t>& bytes, const std::string& name, const Visitor& visit);
// The same over a file. Throws DataflashError also if it cannot be read.
ReadStats read_dataflash_file(const std::string& path, const Visitor& visit);

}  // namespace rvp::importers::dataflash
