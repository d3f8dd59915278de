// DataFlash reader (see dataflash_reader.hpp).
#include "host_tools/importers/dataflash_reader.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace rvp::importers::dataflash {

size_t field_bytes(char c) {
  switch (c) {
    case 'b': case 'B': case 'M': return 1;
    case 'h': case 'H': case 'c': case 'C': case 'g': return 2;
    case 'i': case 'I': case 'e': case 'E': case 'L': case 'f': case 'n': return 4;
    case 'q': case 'Q': case 'd': return 8;
    case 'N': return 16;
    case 'Z': case 'a': return 64;
    default: return 0;
  }
}

int MessageFormat::index_of(const std::string& label) const {
  for (size_t i = 0; i < labels.size(); ++i) {
    if (labels[i] == label) return static_cast<int>(i);
  }
  return -1;
}

namespace {

template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // the log is little-endian, as every host we build for
  return v;
}

// IEEE 754 binary16 -> float, exactly (subnormals included).
float half_to_float(uint16_t h) {
  const int sign = (h >> 15) != 0 ? -1 : 1;
  const int exponent = (h >> 10) & 0x1f;
  const int mantissa = h & 0x3ff;
  if (exponent == 0) return static_cast<float>(sign * std::ldexp(mantissa, -24));
  const float inf = std::numeric_limits<float>::infinity();
  if (exponent == 31) return mantissa != 0 ? NAN : sign < 0 ? -inf : inf;
  return static_cast<float>(sign * std::ldexp(mantissa + 1024, exponent - 25));
}

std::string fixed_text(const uint8_t* p, size_t n) {
  size_t len = 0;
  while (len < n && p[len] != 0) ++len;
  return std::string(reinterpret_cast<const char*>(p), len);
}

}  // namespace

double MessageView::number(size_t field) const {
  const uint8_t* p = payload_ + fmt_.offsets[field];
  switch (fmt_.format[field]) {
    case 'b': return load<int8_t>(p);
    case 'B': case 'M': return load<uint8_t>(p);
    case 'h': return load<int16_t>(p);
    case 'H': return load<uint16_t>(p);
    case 'i': return load<int32_t>(p);
    case 'I': return load<uint32_t>(p);
    case 'q': return static_cast<double>(load<int64_t>(p));
    case 'Q': return static_cast<double>(load<uint64_t>(p));
    case 'f': return load<float>(p);
    case 'd': return load<double>(p);
    case 'g': return half_to_float(load<uint16_t>(p));
    case 'c': return load<int16_t>(p) * 0.01;
    case 'C': return load<uint16_t>(p) * 0.01;
    case 'e': return load<int32_t>(p) * 0.01;
    case 'E': return load<uint32_t>(p) * 0.01;
    case 'L': return load<int32_t>(p) * 1e-7;
    default: return std::nan("");
  }
}

std::string MessageView::text(size_t field) const {
  const char c = fmt_.format[field];
  if (c != 'n' && c != 'N' && c != 'Z') return "";
  return fixed_text(payload_ + fmt_.offsets[field], field_bytes(c));
}

std::vector<int16_t> MessageView::array(size_t field) const {
  if (fmt_.format[field] != 'a') return {};
  std::vector<int16_t> out(32);
  for (size_t i = 0; i < out.size(); ++i) out[i] = load<int16_t>(payload_ + fmt_.offsets[field] + 2 * i);
  return out;
}

double MessageView::get(const std::string& label, double fallback) const {
  const int i = fmt_.index_of(label);
  return i < 0 ? fallback : number(static_cast<size_t>(i));
}

namespace {

std::vector<std::string> split_labels(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

// Fills offsets and decides whether messages of this format can be decoded.
void finish_format(MessageFormat& f) {
  size_t at = 0;
  f.offsets.clear();
  bool chars_ok = true;
  for (char c : f.format) {
    f.offsets.push_back(at);
    chars_ok = chars_ok && field_bytes(c) != 0;
    at += field_bytes(c);
  }
  f.decodable = chars_ok && f.labels.size() == f.format.size() && at + kHeaderBytes == f.length;
}

MessageFormat fmt_of_fmt() {
  MessageFormat f;
  f.type = kFmtType;
  f.length = kFmtBytes;
  f.name = "FMT";
  f.format = "BBnNZ";
  f.labels = {"Type", "Length", "Name", "Format", "Columns"};
  finish_format(f);
  return f;
}

std::string hex_bytes(const std::vector<uint8_t>& b, size_t at, size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (size_t i = at; i < b.size() && i < at + n; ++i) {
    if (!s.empty()) s += ' ';
    s += digits[b[i] >> 4];
    s += digits[b[i] & 15];
  }
  return s.empty() ? "nothing (end of file)" : s;
}

class Parser {
 public:
  Parser(const std::vector<uint8_t>& bytes, const Visitor& visit) : b_(bytes), visit_(visit) {
    formats_[kFmtType] = fmt_of_fmt();
    defined_[kFmtType] = true;
  }

  ReadStats run() {
    stats_.file_bytes = b_.size();
    size_t pos = 0;
    while (pos < b_.size()) {
      if (known_header(pos)) {
        const size_t len = formats_[b_[pos + 2]].length;
        if (pos + len > b_.size()) {
          stats_.torn_tail_bytes = b_.size() - pos;
          break;
        }
        if (followed_by_message(pos + len)) {
          handle(pos);
          pos += len;
          continue;
        }
        // Bytes that are no message follow: whatever overwrote them may have torn this one too
        // (DataFlash has no checksum), so it goes with the garbage rather than into the flight.
        if (stats_.messages_before_garbage++ == 0) {
          stats_.first_message_before_garbage_offset = pos;
          stats_.first_message_before_garbage_name = formats_[b_[pos + 2]].name;
        }
      } else if (header_bytes(pos)) {
        ++stats_.unknown_type_headers;
      }
      const size_t next = resync(pos + 1);
      skip(pos, next);
      pos = next;
    }
    return stats_;
  }

  uint64_t fmt_count() const { return fmt_count_; }

 private:
  bool header_bytes(size_t p) const { return p + kHeaderBytes <= b_.size() && b_[p] == kHead1 && b_[p + 1] == kHead2; }
  bool known_header(size_t p) const { return header_bytes(p) && defined_[b_[p + 2]]; }
  // A header (of any type, or its first bytes at the very end) or the end of the file at p.
  bool followed_by_message(size_t p) const {
    if (p >= b_.size()) return true;
    return b_[p] == kHead1 && (p + 1 == b_.size() || b_[p + 1] == kHead2);
  }

  // The next position where a plausible message starts: a known header whose message ends at the
  // end of the file or right before another header (or is the torn last one).
  size_t resync(size_t from) const {
    for (size_t q = from; q + kHeaderBytes <= b_.size(); ++q) {
      if (!known_header(q)) continue;
      if (followed_by_message(q + formats_[b_[q + 2]].length)) return q;
    }
    return b_.size();
  }

  void skip(size_t from, size_t to) {
    if (stats_.garbage_runs == 0) stats_.first_garbage_offset = from;
    stats_.garbage_bytes += to - from;
    ++stats_.garbage_runs;
  }

  void handle(size_t pos) {
    const MessageFormat& f = formats_[b_[pos + 2]];
    if (!f.decodable) {
      ++stats_.bad_length_messages;
      return;
    }
    const MessageView m(f, b_.data() + pos + kHeaderBytes, pos);
    if (f.type == kFmtType) define(m);
    ++stats_.messages;
    ++stats_.per_name[f.name];
    visit_(m);
  }

  void define(const MessageView& m) {
    ++fmt_count_;
    MessageFormat f;
    f.type = static_cast<uint8_t>(m.number(0));
    f.length = static_cast<uint8_t>(m.number(1));
    f.name = m.text(2);
    f.format = m.text(3);
    f.labels = split_labels(m.text(4));
    finish_format(f);
    // FMT's own layout is fixed by the format; a message that redefines it is damage. A length
    // below the header cannot frame anything.
    if (f.type == kFmtType || f.length < kHeaderBytes) return;
    formats_[f.type] = f;
    defined_[f.type] = true;
  }

  const std::vector<uint8_t>& b_;
  const Visitor& visit_;
  std::array<MessageFormat, 256> formats_{};
  std::array<bool, 256> defined_{};
  ReadStats stats_;
  uint64_t fmt_count_ = 0;
};

}  // namespace

ReadStats read_dataflash(const std::vector<uint8_t>& bytes, const std::string& name, const Visitor& visit) {
  if (bytes.empty()) {
    throw DataflashError(name + ": offset 0: empty file, expected a DataFlash message (0xA3 0x95 <type>)");
  }
  Parser p(bytes, visit);
  ReadStats s = p.run();
  if (p.fmt_count() == 0) {
    throw DataflashError(name + ": offset 0: not a DataFlash log: expected a FMT message (a3 95 80), found " +
                         hex_bytes(bytes, 0, 8) + ", and no FMT message anywhere in its " +
                         std::to_string(bytes.size()) + " bytes");
  }
  return s;
}

ReadStats read_dataflash_file(const std::string& path, const Visitor& visit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataflashError(path + ": cannot open for reading");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw DataflashError(path + ": read error");
  return read_dataflash(bytes, path, visit);
}

}  // namespace rvp::importers::dataflash
