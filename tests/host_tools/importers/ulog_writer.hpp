// UlogWriter: a minimal PX4 ULog writer for the importer's tests (no real PX4 logs exist on the
// build machine). Emits the 16-byte header and messages byte-exactly as the ULog spec lays them
// out (little endian; 3-byte message header: uint16 payload size, uint8 type), so that the
// reader is tested against the format, not against itself. Header only; test support.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace rvp::test {

// A message payload built field by field.
class UlogPayload {
 public:
  template <typename T>
  UlogPayload& put(T v) {
    uint8_t raw[sizeof(T)];
    std::memcpy(raw, &v, sizeof(T));  // little endian host (x86-64 / AArch64), as ULog
    bytes.insert(bytes.end(), raw, raw + sizeof(T));
    return *this;
  }
  UlogPayload& u8(uint8_t v) { return put(v); }
  UlogPayload& u16(uint16_t v) { return put(v); }
  UlogPayload& u64(uint64_t v) { return put(v); }
  UlogPayload& f32(float v) { return put(v); }
  UlogPayload& text(const std::string& s) {
    bytes.insert(bytes.end(), s.begin(), s.end());
    return *this;
  }
  UlogPayload& zeros(size_t n) {
    bytes.insert(bytes.end(), n, 0);
    return *this;
  }
  std::vector<uint8_t> bytes;
};

class UlogWriter {
 public:
  explicit UlogWriter(uint64_t start_us = 0, uint8_t version = 1) {
    const uint8_t magic[7] = {'U', 'L', 'o', 'g', 0x01, 0x12, 0x35};
    bytes.assign(magic, magic + 7);
    bytes.push_back(version);
    UlogPayload p;
    p.u64(start_us);
    bytes.insert(bytes.end(), p.bytes.begin(), p.bytes.end());
  }

  void message(char type, const std::vector<uint8_t>& payload) {
    UlogPayload h;
    h.u16(static_cast<uint16_t>(payload.size())).u8(static_cast<uint8_t>(type));
    bytes.insert(bytes.end(), h.bytes.begin(), h.bytes.end());
    bytes.insert(bytes.end(), payload.begin(), payload.end());
  }

  void flag_bits(uint8_t incompat0 = 0, uint64_t appended_offset = 0, uint8_t incompat1 = 0) {
    UlogPayload p;
    p.zeros(8).u8(incompat0).u8(incompat1).zeros(6).u64(appended_offset).u64(0).u64(0);
    message('B', p.bytes);
  }
  // "name:type field;type field;..."
  void format(const std::string& text) { message('F', UlogPayload().text(text).bytes); }
  void info(const std::string& key, const std::string& value) { message('I', key_value(key, value)); }
  void multi_info(const std::string& key, const std::string& value, bool continued) {
    UlogPayload p;
    p.u8(continued ? 1 : 0);
    const std::vector<uint8_t> kv = key_value(key, value);
    p.bytes.insert(p.bytes.end(), kv.begin(), kv.end());
    message('M', p.bytes);
  }
  void param_float(const std::string& name, float v) {
    message('P', key_value("float " + name, std::string(reinterpret_cast<const char*>(&v), 4)));
  }
  void param_int(const std::string& name, int32_t v) {
    message('P', key_value("int32_t " + name, std::string(reinterpret_cast<const char*>(&v), 4)));
  }
  void default_param_float(uint8_t default_types, const std::string& name, float v) {
    UlogPayload p;
    p.u8(default_types);
    const std::vector<uint8_t> kv = key_value("float " + name, std::string(reinterpret_cast<const char*>(&v), 4));
    p.bytes.insert(p.bytes.end(), kv.begin(), kv.end());
    message('Q', p.bytes);
  }
  void add_logged(uint8_t multi_id, uint16_t msg_id, const std::string& name) {
    message('A', UlogPayload().u8(multi_id).u16(msg_id).text(name).bytes);
  }
  void remove_logged(uint16_t msg_id) { message('R', UlogPayload().u16(msg_id).bytes); }
  void data(uint16_t msg_id, const UlogPayload& body) {
    UlogPayload p;
    p.u16(msg_id);
    p.bytes.insert(p.bytes.end(), body.bytes.begin(), body.bytes.end());
    message('D', p.bytes);
  }
  void logged_string(uint8_t level, uint64_t t_us, const std::string& text) {
    message('L', UlogPayload().u8(level).u64(t_us).text(text).bytes);
  }
  void tagged_string(uint8_t level, uint16_t tag, uint64_t t_us, const std::string& text) {
    message('C', UlogPayload().u8(level).u16(tag).u64(t_us).text(text).bytes);
  }
  void sync() { message('S', {0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12}); }
  void dropout(uint16_t ms) { message('O', UlogPayload().u16(ms).bytes); }

  void save(const std::string& path) const {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }

  std::vector<uint8_t> bytes;

 private:
  static std::vector<uint8_t> key_value(const std::string& key, const std::string& value) {
    UlogPayload p;
    p.u8(static_cast<uint8_t>(key.size())).text(key).text(value);
    return p.bytes;
  }
};

}  // namespace rvp::test
