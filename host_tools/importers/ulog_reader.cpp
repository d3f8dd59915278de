// parse_ulog / read_ulog (see ulog_reader.hpp).
#include "host_tools/importers/ulog_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <utility>

namespace rvp::importers {
namespace {

constexpr uint8_t kMagic[7] = {'U', 'L', 'o', 'g', 0x01, 0x12, 0x35};
constexpr uint8_t kSyncMagic[8] = {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12};
constexpr size_t kHeaderBytes = 16;
constexpr size_t kMsgHeaderBytes = 3;
constexpr const char* kKnownTypes = "BFIMPQARDLCSO";
// A format can never describe more than one message payload; deeper nesting than this is a
// corrupt (or cyclic) definition, not a real uORB topic.
constexpr size_t kMaxPayloadBytes = 65535;
constexpr int kMaxNesting = 16;
// The largest uORB topics have a few hundred leaves; far more is a corrupt definition, and a
// hostile file must not make the reader build millions of column names.
constexpr size_t kMaxLeavesPerTopic = 4096;
constexpr size_t kMaxLeavesPerFile = 1u << 20;
// Fields (array elements, nested structs) the reader expands over a whole file, far beyond a real
// log (PX4 logs some hundred topics of tens to hundreds of fields). The leaf caps alone do not
// bound the work: every topic added is expanded anew, and one of nested structs of padding only
// costs thousands of expansions without a leaf.
constexpr size_t kMaxExpandedFieldsPerFile = 1u << 21;
// A name in a format (the topic's, a field's, a type's) is a C identifier in PX4, a few tens of
// bytes. The ULog spec states no limit, but it gives the key of an I/M/P message ("type name") a
// one-byte length, so no name longer than 255 bytes fits there: a longer one is no PX4 format.
constexpr size_t kMaxNameBytes = 255;
// Bytes of column names a file may build, over all its topics (an instance counts anew). A real
// log's total well under 1 MB (some hundred topic instances of tens of leaves of tens of bytes);
// the leaf caps alone allow 2^20 leaves of names nested 16 deep, gigabytes from a 64 KB file.
constexpr size_t kMaxColumnNameBytesPerFile = 8u << 20;
// A data message may be this much longer than its format (alignment a future logger might add)
// before its size field is taken for corrupt.
constexpr size_t kDataSlackBytes = 8;

enum class Basic : uint8_t { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kInt64, kUint64, kFloat, kDouble, kBool, kChar };

bool basic_of(const std::string& t, Basic* b, size_t* size) {
  static const struct { const char* name; Basic b; size_t size; } kTypes[] = {
      {"int8_t", Basic::kInt8, 1},   {"uint8_t", Basic::kUint8, 1},   {"int16_t", Basic::kInt16, 2},
      {"uint16_t", Basic::kUint16, 2}, {"int32_t", Basic::kInt32, 4}, {"uint32_t", Basic::kUint32, 4},
      {"int64_t", Basic::kInt64, 8}, {"uint64_t", Basic::kUint64, 8}, {"float", Basic::kFloat, 4},
      {"double", Basic::kDouble, 8}, {"bool", Basic::kBool, 1},       {"char", Basic::kChar, 1}};
  for (const auto& k : kTypes) {
    if (t == k.name) {
      *b = k.b;
      *size = k.size;
      return true;
    }
  }
  return false;
}

template <typename T>
T load_le(const uint8_t* p) {
  // Little endian on the wire and on every host this tool runs on (x86-64, AArch64).
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

double decode_basic(Basic b, const uint8_t* p) {
  switch (b) {
    case Basic::kInt8: return load_le<int8_t>(p);
    case Basic::kUint8: return load_le<uint8_t>(p);
    case Basic::kInt16: return load_le<int16_t>(p);
    case Basic::kUint16: return load_le<uint16_t>(p);
    case Basic::kInt32: return load_le<int32_t>(p);
    case Basic::kUint32: return load_le<uint32_t>(p);
    case Basic::kInt64: return static_cast<double>(load_le<int64_t>(p));
    case Basic::kUint64: return static_cast<double>(load_le<uint64_t>(p));
    case Basic::kFloat: return load_le<float>(p);
    case Basic::kDouble: return load_le<double>(p);
    case Basic::kBool: return p[0] != 0 ? 1.0 : 0.0;
    case Basic::kChar: return p[0];
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string hex_bytes(const uint8_t* p, size_t n) {
  std::string s;
  char buf[4];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, "%s%02x", i == 0 ? "" : " ", p[i]);
    s += buf;
  }
  return s;
}

// "float[3]" -> ("float", 3); "uint8_t" -> ("uint8_t", 0). false if malformed.
bool split_array(const std::string& t, std::string* base, int* len) {
  const size_t open = t.find('[');
  if (open == std::string::npos) {
    *base = t;
    *len = 0;
    return !t.empty();
  }
  if (t.back() != ']' || open == 0 || t.size() < open + 3) return false;
  const std::string digits = t.substr(open + 1, t.size() - open - 2);
  if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
  *base = t.substr(0, open);
  *len = std::stoi(digits);
  return *len > 0;
}

// "type name" (also the key of I/M/P/Q messages).
bool parse_typed_name(const std::string& s, UlogField* f) {
  const size_t sp = s.find(' ');
  if (sp == std::string::npos || sp == 0 || sp + 1 >= s.size()) return false;
  f->name = s.substr(sp + 1);
  return split_array(s.substr(0, sp), &f->type, &f->array_len);
}

// "name:type field;type field;..." false if malformed or a name is longer than kMaxNameBytes.
bool parse_format(const std::string& text, UlogFormat* out) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos || colon == 0 || colon > kMaxNameBytes) return false;
  out->name = text.substr(0, colon);
  size_t start = colon + 1;
  while (start < text.size()) {
    size_t semi = text.find(';', start);
    if (semi == std::string::npos) semi = text.size();
    if (semi > start) {
      UlogField f;
      if (!parse_typed_name(text.substr(start, semi - start), &f)) return false;
      if (f.name.size() > kMaxNameBytes || f.type.size() > kMaxNameBytes) return false;
      out->fields.push_back(f);
    }
    start = semi + 1;
  }
  return true;
}

struct Leaf {
  uint32_t offset;
  Basic type;
};

// A topic's flattened format: one leaf per column, the payload size the format describes.
struct Layout {
  std::vector<Leaf> leaves;
  size_t size = 0;
  int timestamp_leaf = -1;
  bool ok = true;
};

class Flattener {
 public:
  // What the file may still spend, shared by its topics: `budget` fields to expand
  // (kMaxExpandedFieldsPerFile), `name_budget` bytes of column names (kMaxColumnNameBytesPerFile).
  Flattener(const std::map<std::string, UlogFormat>& formats, Layout* layout, std::vector<std::string>* names,
            size_t* budget, size_t* name_budget)
      : formats_(formats), layout_(layout), names_(names), budget_(budget), name_budget_(name_budget) {}

  void add_format(const UlogFormat& f, const std::string& prefix, int depth) {
    if (depth > kMaxNesting) {
      layout_->ok = false;
      return;
    }
    for (const UlogField& field : f.fields) {
      if (!layout_->ok) return;
      add_field(field, prefix, depth);
    }
  }

 private:
  void add_field(const UlogField& field, const std::string& prefix, int depth) {
    const bool padding = field.name.rfind("_padding", 0) == 0;
    const int count = field.array_len == 0 ? 1 : field.array_len;
    Basic b = Basic::kUint8;
    size_t bsize = 0;
    const bool basic = basic_of(field.type, &b, &bsize);
    const UlogFormat* nested = nullptr;
    if (!basic) {
      const auto it = formats_.find(field.type);
      if (it == formats_.end()) {
        layout_->ok = false;
        return;
      }
      nested = &it->second;
    }
    if (basic && padding) {  // no columns: all its bytes at once, whatever the array's length
      layout_->size += bsize * static_cast<size_t>(count);
      if (layout_->size > kMaxPayloadBytes) layout_->ok = false;
      return;
    }
    for (int i = 0; i < count && layout_->ok; ++i) {
      if (*budget_ == 0) {
        layout_->ok = false;
        return;
      }
      --*budget_;
      std::string name = prefix + field.name;
      if (field.array_len != 0) name += "[" + std::to_string(i) + "]";
      if (basic) {
        if (prefix.empty() && field.name == "timestamp" && b == Basic::kUint64) {
          layout_->timestamp_leaf = static_cast<int>(layout_->leaves.size());
        }
        if (name.size() > *name_budget_) {
          layout_->ok = false;
          return;
        }
        *name_budget_ -= name.size();
        layout_->leaves.push_back({static_cast<uint32_t>(layout_->size), b});
        names_->push_back(std::move(name));
        layout_->size += bsize;
      } else {
        // A nested format of no bytes is no uORB struct; an array of it, nested in another, would
        // cost the product of the array lengths in work and add nothing.
        const size_t before = layout_->size;
        add_format(*nested, name + ".", depth + 1);
        if (layout_->size == before) layout_->ok = false;
      }
      if (layout_->size > kMaxPayloadBytes || layout_->leaves.size() > kMaxLeavesPerTopic) layout_->ok = false;
    }
  }

  const std::map<std::string, UlogFormat>& formats_;
  Layout* layout_;
  std::vector<std::string>* names_;
  size_t* budget_;
  size_t* name_budget_;
};

class Parser {
 public:
  Parser(const std::vector<uint8_t>& b, const std::string& name, const UlogReadOptions& opt)
      : b_(b), name_(name), opt_(opt) {
    f_.path = name;
  }

  UlogFile run() {
    read_header();
    find_syncs();
    size_t pos = kHeaderBytes;
    while (pos < b_.size()) {
      if (!step(&pos)) break;
    }
    return std::move(f_);
  }

 private:
  [[noreturn]] void fail(size_t offset, const std::string& what) const {
    throw UlogError(name_ + ": byte offset " + std::to_string(offset) + ": " + what);
  }

  void read_header() {
    if (b_.size() < kHeaderBytes) {
      fail(0, "expected a 16-byte ULog header, the file has " + std::to_string(b_.size()) + " bytes");
    }
    if (std::memcmp(b_.data(), kMagic, sizeof kMagic) != 0) {
      fail(0, "expected the ULog magic 55 4c 6f 67 01 12 35 (\"ULog\"), found " + hex_bytes(b_.data(), 7) +
                  " - not a PX4 ULog file");
    }
    f_.version = b_[7];
    f_.start_us = load_le<uint64_t>(&b_[8]);
  }

  void find_syncs() {
    auto it = b_.begin();
    while (true) {
      it = std::search(it, b_.end(), std::begin(kSyncMagic), std::end(kSyncMagic));
      if (it == b_.end()) break;
      syncs_.push_back(static_cast<size_t>(it - b_.begin()));
      ++it;
    }
  }

  // One message at *pos. false: stop reading.
  bool step(size_t* pos) {
    const size_t p = *pos;
    if (p + kMsgHeaderBytes > b_.size()) {
      f_.stats.truncated_at = static_cast<int64_t>(p);
      return false;
    }
    const size_t size = load_le<uint16_t>(&b_[p]);
    const char type = static_cast<char>(b_[p + 2]);
    const size_t end = p + kMsgHeaderBytes + size;
    if (p < data_appended_at_ && data_appended_at_ <= b_.size() && end > data_appended_at_) {
      *pos = data_appended_at_;  // the logger's last message before the appended data was torn
      return true;
    }
    const bool letter = (type >= 'A' && type <= 'Z') || (type >= 'a' && type <= 'z');
    if (!letter) return resync(pos);
    if (end > b_.size()) {
      if (next_sync(p + 1) != SIZE_MAX) return resync(pos);
      f_.stats.truncated_at = static_cast<int64_t>(p);
      return false;
    }
    if (std::strchr(kKnownTypes, type) == nullptr) {
      ++f_.stats.unknown_types[static_cast<unsigned char>(type)];
      *pos = end;
      return true;
    }
    if (!handle(type, p, &b_[p + kMsgHeaderBytes], size)) return resync(pos);
    ++f_.stats.messages[type];
    *pos = end;
    return true;
  }

  size_t next_sync(size_t from) const {
    const auto it = std::lower_bound(syncs_.begin(), syncs_.end(), from);
    return it == syncs_.end() ? SIZE_MAX : *it;
  }

  // Could a data message of a logged topic start at q, with a valid message header after it? Two
  // such messages in a row are what a scan through garbage takes for the stream again.
  bool plausible_data_at(size_t q) const {
    if (q + kMsgHeaderBytes + 2 > b_.size() || b_[q + 2] != 'D') return false;
    const size_t size = load_le<uint16_t>(&b_[q]);
    const size_t end = q + kMsgHeaderBytes + size;
    if (size < 2 || end > b_.size()) return false;
    const auto it = subscriptions_.find(load_le<uint16_t>(&b_[q + kMsgHeaderBytes]));
    if (it == subscriptions_.end()) return false;
    const Layout& layout = layouts_[it->second];
    const size_t body_n = size - 2;
    // PX4 leaves out at most the format's trailing padding (< 8 bytes in practice).
    if (!layout.ok || body_n > layout.size || body_n + kDataSlackBytes < layout.size) return false;
    if (end == b_.size()) return true;
    if (end + kMsgHeaderBytes > b_.size()) return false;
    const char next = static_cast<char>(b_[end + 2]);
    return next != '\0' && std::strchr(kKnownTypes, next) != nullptr &&
           end + kMsgHeaderBytes + load_le<uint16_t>(&b_[end]) <= b_.size();
  }

  // A corrupt message at *pos: continue after the next sync magic; without one, at the next
  // plausible data message (plausible_data_at); else stop.
  bool resync(size_t* pos) {
    f_.stats.resync_offsets.push_back(*pos);
    const size_t s = next_sync(*pos + 1);
    if (s == SIZE_MAX) {
      for (size_t q = *pos + 1; q + kMsgHeaderBytes <= b_.size(); ++q) {
        if (!plausible_data_at(q)) continue;
        f_.stats.skipped_bytes += q - *pos;
        ++f_.stats.resyncs_by_scan;
        *pos = q;
        return true;
      }
      f_.stats.unread_from = static_cast<int64_t>(*pos);
      return false;
    }
    const size_t resume = s + sizeof kSyncMagic;
    f_.stats.skipped_bytes += resume - *pos;
    ++f_.stats.messages['S'];
    *pos = resume;
    return true;
  }

  bool handle(char type, size_t offset, const uint8_t* p, size_t n) {
    switch (type) {
      case 'B': return on_flags(offset, p, n);
      case 'F': return on_format(p, n);
      case 'I': return on_info(p, n, false);
      case 'M': return n >= 1 && on_info(p + 1, n - 1, p[0] != 0);
      case 'P': return on_param(p, n);
      case 'Q': return n >= 1 && on_default_param(p + 1, n - 1);
      case 'A': return on_add(p, n);
      case 'R': return on_remove(p, n);
      case 'D': return on_data(p, n);
      case 'L': return on_string(p, n, false);
      case 'C': return on_string(p, n, true);
      case 'S': return n >= sizeof kSyncMagic;
      case 'O': return on_dropout(offset, p, n);
      default: return false;
    }
  }

  bool on_flags(size_t offset, const uint8_t* p, size_t n) {
    if (n < 40) return false;
    // Only the flag message right after the header is the log's own; one further on is garbage.
    if (offset != kHeaderBytes) return true;
    const bool appended = (p[8] & 0x01) != 0;
    bool unknown = (p[8] & 0xFE) != 0;
    for (int i = 9; i < 16; ++i) unknown = unknown || p[i] != 0;
    if (unknown) {
      fail(offset + kMsgHeaderBytes + 8, "incompatible flag bits " + hex_bytes(p + 8, 8) +
                                             " this reader does not know (the ULog spec forbids reading on)");
    }
    f_.data_appended = appended;
    const uint64_t first = load_le<uint64_t>(p + 16);
    if (appended && first > 0) data_appended_at_ = static_cast<size_t>(std::min<uint64_t>(first, SIZE_MAX));
    return true;
  }

  bool on_format(const uint8_t* p, size_t n) {
    UlogFormat fmt;
    if (!parse_format(std::string(reinterpret_cast<const char*>(p), n), &fmt)) {
      ++f_.stats.bad_formats;
      return true;
    }
    f_.formats[fmt.name] = fmt;
    return true;
  }

  // key_len, key ("type name"), value. Splits I/M/P/Q payloads.
  static bool split_kv(const uint8_t* p, size_t n, UlogField* key, const uint8_t** value, size_t* value_n) {
    if (n < 1) return false;
    const size_t klen = p[0];
    if (klen == 0 || klen > n - 1) return false;
    if (!parse_typed_name(std::string(reinterpret_cast<const char*>(p + 1), klen), key)) return false;
    *value = p + 1 + klen;
    *value_n = n - 1 - klen;
    return true;
  }

  static std::string value_text(const UlogField& key, const uint8_t* v, size_t vn) {
    if (key.type == "char") return std::string(reinterpret_cast<const char*>(v), vn);
    Basic b = Basic::kUint8;
    size_t bs = 0;
    if (!basic_of(key.type, &b, &bs) || vn < bs) return hex_bytes(v, std::min<size_t>(vn, 32));
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.10g", decode_basic(b, v));
    return buf;
  }

  bool on_info(const uint8_t* p, size_t n, bool continued) {
    UlogField key;
    const uint8_t* v = nullptr;
    size_t vn = 0;
    if (!split_kv(p, n, &key, &v, &vn)) return false;
    std::string& slot = f_.info[key.name];
    // Appended in place: rebuilding the value for each continuation was quadratic in its length.
    if (continued) {
      slot += value_text(key, v, vn);
    } else {
      slot = value_text(key, v, vn);
    }
    return true;
  }

  // A parameter's value: int32_t or float as PX4 writes them. false if neither fits.
  static bool param_value(const UlogField& key, const uint8_t* v, size_t vn, double* out) {
    Basic b = Basic::kUint8;
    size_t bs = 0;
    if (key.array_len != 0 || !basic_of(key.type, &b, &bs) || vn < bs) return false;
    *out = decode_basic(b, v);
    return true;
  }

  // A P or Q payload (after Q's default_types byte): name and value.
  static bool read_param(const uint8_t* p, size_t n, std::string* name, double* value) {
    UlogField key;
    const uint8_t* v = nullptr;
    size_t vn = 0;
    if (!split_kv(p, n, &key, &v, &vn) || !param_value(key, v, vn, value)) return false;
    *name = key.name;
    return true;
  }

  bool on_param(const uint8_t* p, size_t n) {
    std::string name;
    double value = 0.0;
    if (!read_param(p, n, &name, &value)) return false;
    if (in_data_) {
      f_.param_changes.push_back({last_t_us_, name, value});
    } else {
      f_.initial_params[name] = value;
    }
    return true;
  }

  bool on_default_param(const uint8_t* p, size_t n) {
    std::string name;
    double value = 0.0;
    if (!read_param(p, n, &name, &value)) return false;
    f_.default_params[name] = value;
    return true;
  }

  bool on_add(const uint8_t* p, size_t n) {
    if (n < 4) return false;
    in_data_ = true;
    const uint8_t multi_id = p[0];
    const uint16_t msg_id = load_le<uint16_t>(p + 1);
    const std::string name(reinterpret_cast<const char*>(p + 3), n - 3);
    // PX4 defines every format before the data section: a topic without one cannot be decoded,
    // and keeping it would let a file of such names make a topic each. Its msg_id now means
    // nothing known, so its data count as data of a msg_id never added.
    if (f_.formats.count(name) == 0) {
      ++f_.stats.adds_without_format;
      subscriptions_.erase(msg_id);
      return true;
    }
    const auto [it, added] = topic_index_.try_emplace({name, multi_id}, f_.topics.size());
    if (added) add_topic(name, multi_id);
    subscriptions_[msg_id] = it->second;
    return true;
  }

  void add_topic(const std::string& name, uint8_t multi_id) {
    UlogTopic t;
    t.name = name;
    t.multi_id = multi_id;
    t.decoded = opt_.topics.empty() || opt_.topics.count(name) != 0;
    Layout layout;
    const auto it = f_.formats.find(name);
    if (it == f_.formats.end()) {
      layout.ok = false;
    } else {
      Flattener(f_.formats, &layout, &t.columns, &expand_budget_, &name_budget_).add_format(it->second, "", 0);
    }
    if (total_leaves_ + layout.leaves.size() > kMaxLeavesPerFile) layout.ok = false;
    if (layout.ok) total_leaves_ += layout.leaves.size();
    if (!layout.ok) {
      t.columns.clear();
      layout = Layout{};
      layout.ok = false;
      ++f_.stats.bad_formats;
    }
    f_.topics.push_back(std::move(t));
    layouts_.push_back(std::move(layout));
  }

  bool on_remove(const uint8_t* p, size_t n) {
    if (n < 2) return false;
    subscriptions_.erase(load_le<uint16_t>(p));
    return true;
  }

  bool on_data(const uint8_t* p, size_t n) {
    if (n < 2) return false;
    in_data_ = true;
    const auto it = subscriptions_.find(load_le<uint16_t>(p));
    if (it == subscriptions_.end()) {
      ++f_.stats.data_unknown_msg_id;
      return true;
    }
    UlogTopic& t = f_.topics[it->second];
    const Layout& layout = layouts_[it->second];
    const uint8_t* body = p + 2;
    const size_t body_n = n - 2;
    // PX4 writes exactly its format's bytes (less the trailing padding): a message much longer
    // is a corrupt size field, and what it would swallow are the messages after it.
    if (layout.ok && body_n > layout.size + kDataSlackBytes) return false;
    ++t.messages;
    if (layout.ok && layout.timestamp_leaf >= 0) {
      const Leaf& ts = layout.leaves[static_cast<size_t>(layout.timestamp_leaf)];
      if (ts.offset + 8 <= body_n) last_t_us_ = load_le<uint64_t>(body + ts.offset);
    }
    if (!layout.ok || !t.decoded) return true;
    // Shorter than the format by more than its trailing padding: a damaged message. Decoded, it
    // would store a double per leaf it lacks (a 5-byte message, 4096 NaNs). Dropped, every sample
    // kept has at most one double per byte of its message's body, plus 8 (a leaf is >= 1 byte).
    if (body_n + kDataSlackBytes < layout.size) {
      ++f_.stats.data_truncated;
      return true;
    }
    if (body_n < layout.size) ++f_.stats.data_short;
    if (body_n > layout.size) ++f_.stats.data_long;
    t.samples.push_back(decode_sample(layout, body, body_n));
    return true;
  }

  static UlogSample decode_sample(const Layout& layout, const uint8_t* body, size_t body_n) {
    static const size_t kSizes[] = {1, 1, 2, 2, 4, 4, 8, 8, 4, 8, 1, 1};
    UlogSample s;
    s.values.resize(layout.leaves.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t i = 0; i < layout.leaves.size(); ++i) {
      const Leaf& leaf = layout.leaves[i];
      if (leaf.offset + kSizes[static_cast<size_t>(leaf.type)] > body_n) break;
      s.values[i] = decode_basic(leaf.type, body + leaf.offset);
    }
    if (layout.timestamp_leaf >= 0 && layout.leaves[static_cast<size_t>(layout.timestamp_leaf)].offset + 8 <= body_n) {
      s.t_us = load_le<uint64_t>(body + layout.leaves[static_cast<size_t>(layout.timestamp_leaf)].offset);
    }
    return s;
  }

  bool on_string(const uint8_t* p, size_t n, bool tagged) {
    const size_t head = tagged ? 11 : 9;
    if (n < head) return false;
    UlogString s;
    s.level = p[0];
    s.tag = tagged ? load_le<uint16_t>(p + 1) : -1;
    s.t_us = load_le<uint64_t>(p + (tagged ? 3 : 1));
    s.text.assign(reinterpret_cast<const char*>(p + head), n - head);
    f_.strings.push_back(std::move(s));
    return true;
  }

  bool on_dropout(size_t offset, const uint8_t* p, size_t n) {
    if (n < 2) return false;
    f_.dropouts.push_back({offset, last_t_us_, load_le<uint16_t>(p)});
    return true;
  }

  const std::vector<uint8_t>& b_;
  const std::string& name_;
  const UlogReadOptions& opt_;
  UlogFile f_;
  std::vector<size_t> syncs_;
  std::vector<Layout> layouts_;  // parallel to f_.topics
  std::map<uint16_t, size_t> subscriptions_;  // msg_id -> topic index
  std::map<std::pair<std::string, uint8_t>, size_t> topic_index_;  // (name, multi_id) -> topic index
  bool in_data_ = false;
  uint64_t last_t_us_ = 0;
  size_t data_appended_at_ = SIZE_MAX;
  size_t total_leaves_ = 0;
  size_t expand_budget_ = kMaxExpandedFieldsPerFile;
  size_t name_budget_ = kMaxColumnNameBytesPerFile;
};

}  // namespace

int UlogTopic::column(const std::string& leaf) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == leaf) return static_cast<int>(i);
  }
  return -1;
}

const UlogTopic* UlogFile::topic(const std::string& name, uint8_t multi_id) const {
  for (const UlogTopic& t : topics) {
    if (t.name == name && t.multi_id == multi_id) return &t;
  }
  return nullptr;
}

UlogFile parse_ulog(const std::vector<uint8_t>& bytes, const std::string& name, const UlogReadOptions& opt) {
  return Parser(bytes, name, opt).run();
}

UlogFile read_ulog(const std::string& path, const UlogReadOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UlogError(path + ": cannot open");
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw UlogError(path + ": read error");
  return parse_ulog(bytes, path, opt);
}

}  // namespace rvp::importers
