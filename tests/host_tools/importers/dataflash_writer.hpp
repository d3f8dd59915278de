// Test support: a DataFlash (.bin) writer, byte-exact to the format ArduPilot's AP_Logger writes
// (0xA3 0x95 <type> + packed little-endian payload; FMT type 128, 89 bytes, self-describing),
// so the importer can be tested without real logs. Written from the format's definition, not
// from the reader (it keeps its own table of field sizes and scales), so a mistake shared by
// both would have to be made twice.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace rvp::test {

// One field value: a number (scaled and rounded per its format char), a text or an int16[32].
struct DfValue {
  DfValue(double v) : num(v) {}  // NOLINT(google-explicit-constructor): reads like a literal
  DfValue(int v) : num(v) {}     // NOLINT(google-explicit-constructor)
  DfValue(uint64_t v) : num(static_cast<double>(v)) {}  // NOLINT(google-explicit-constructor)
  DfValue(const char* s) : text(s) {}         // NOLINT(google-explicit-constructor)
  DfValue(const std::string& s) : text(s) {}  // NOLINT(google-explicit-constructor)
  DfValue(const std::vector<int16_t>& a) : array(a) {}  // NOLINT(google-explicit-constructor)
  double num = 0.0;
  std::string text;
  std::vector<int16_t> array;
};

class DataflashWriter {
 public:
  DataflashWriter() { define(128, "FMT", "BBnNZ", "Type,Length,Name,Format,Columns"); }

  static size_t size_of(char c) {
    static const std::map<char, size_t> kSizes = {
        {'b', 1}, {'B', 1}, {'M', 1}, {'h', 2}, {'H', 2}, {'c', 2}, {'C', 2}, {'g', 2}, {'i', 4}, {'I', 4}, {'e', 4},
        {'E', 4}, {'L', 4}, {'f', 4}, {'n', 4}, {'q', 8}, {'Q', 8}, {'d', 8}, {'N', 16}, {'Z', 64}, {'a', 64}};
    const auto it = kSizes.find(c);
    if (it == kSizes.end()) throw std::invalid_argument(std::string("no DataFlash field type '") + c + "'");
    return it->second;
  }

  static uint8_t length_of(const std::string& format) {
    size_t n = 3;
    for (char c : format) n += size_of(c);
    return static_cast<uint8_t>(n);
  }

  // Emits the FMT of a type (its length from the format unless `length` overrides it, to make a
  // damaged FMT).
  void define(uint8_t type, const std::string& name, const std::string& format, const std::string& labels,
              int length = -1) {
    formats_[type] = format;
    const uint8_t len = length < 0 ? length_of(format) : static_cast<uint8_t>(length);
    std::vector<uint8_t> m = {0xA3, 0x95, 128, type, len};
    text(m, name, 4);
    text(m, format, 16);
    text(m, labels, 64);
    bytes_.insert(bytes_.end(), m.begin(), m.end());
  }

  void write(uint8_t type, const std::vector<DfValue>& values) {
    const std::string& f = formats_.at(type);
    if (values.size() != f.size()) throw std::invalid_argument("value count != format length");
    std::vector<uint8_t> m = {0xA3, 0x95, type};
    for (size_t i = 0; i < f.size(); ++i) field(m, f[i], values[i]);
    bytes_.insert(bytes_.end(), m.begin(), m.end());
  }

  void raw(const std::vector<uint8_t>& b) { bytes_.insert(bytes_.end(), b.begin(), b.end()); }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  template <typename T>
  static void put(std::vector<uint8_t>& m, T v) {
    uint8_t b[sizeof(T)];
    std::memcpy(b, &v, sizeof v);  // little-endian host, as the format
    m.insert(m.end(), b, b + sizeof v);
  }

  static void text(std::vector<uint8_t>& m, const std::string& s, size_t n) {
    for (size_t i = 0; i < n; ++i) m.push_back(i < s.size() ? static_cast<uint8_t>(s[i]) : 0);
  }

  static uint16_t to_half(float v) {  // normal numbers and zero only (enough for tests)
    if (!(std::fabs(v) > 0.0f)) return 0;
    int e = 0;
    const float m = std::frexp(std::fabs(v), &e);  // v = m * 2^e, m in [0.5, 1)
    const auto mant = static_cast<uint16_t>(std::lround((m * 2.0f - 1.0f) * 1024.0f));
    return static_cast<uint16_t>((v < 0 ? 0x8000 : 0) | ((e - 1 + 15) << 10) | mant);
  }

  static void field(std::vector<uint8_t>& m, char c, const DfValue& v) {
    const double x = v.num;
    switch (c) {
      case 'b': put<int8_t>(m, static_cast<int8_t>(x)); break;
      case 'B': case 'M': put<uint8_t>(m, static_cast<uint8_t>(x)); break;
      case 'h': put<int16_t>(m, static_cast<int16_t>(std::lround(x))); break;
      case 'H': put<uint16_t>(m, static_cast<uint16_t>(std::lround(x))); break;
      case 'i': put<int32_t>(m, static_cast<int32_t>(std::llround(x))); break;
      case 'I': put<uint32_t>(m, static_cast<uint32_t>(std::llround(x))); break;
      case 'q': put<int64_t>(m, static_cast<int64_t>(x)); break;
      case 'Q': put<uint64_t>(m, static_cast<uint64_t>(x)); break;
      case 'f': put<float>(m, static_cast<float>(x)); break;
      case 'd': put<double>(m, x); break;
      case 'g': put<uint16_t>(m, to_half(static_cast<float>(x))); break;
      case 'c': put<int16_t>(m, static_cast<int16_t>(std::lround(x * 100.0))); break;
      case 'C': put<uint16_t>(m, static_cast<uint16_t>(std::lround(x * 100.0))); break;
      case 'e': put<int32_t>(m, static_cast<int32_t>(std::llround(x * 100.0))); break;
      case 'E': put<uint32_t>(m, static_cast<uint32_t>(std::llround(x * 100.0))); break;
      case 'L': put<int32_t>(m, static_cast<int32_t>(std::llround(x * 1e7))); break;
      case 'n': text(m, v.text, 4); break;
      case 'N': text(m, v.text, 16); break;
      case 'Z': text(m, v.text, 64); break;
      case 'a':
        for (size_t i = 0; i < 32; ++i) put<int16_t>(m, i < v.array.size() ? v.array[i] : int16_t{0});
        break;
      default: throw std::invalid_argument(std::string("no DataFlash field type '") + c + "'");
    }
  }

  std::map<uint8_t, std::string> formats_;
  std::vector<uint8_t> bytes_;
};

}  // namespace rvp::test
