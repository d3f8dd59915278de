#include "core/hil/hil_inputs_reader.hpp"

namespace rvp::core::hil {

Status HilInputsReader::open() noexcept {
  uint8_t h[kHilInputsHeaderBytes];
  int32_t n = read_fully(src_, h, sizeof h);
  if (n < 0) return sticky_ = Status::kIoError;
  if (static_cast<uint32_t>(n) < sizeof h) return sticky_ = Status::kCorrupt;
  sticky_ = decode_hil_inputs_header(h, &header_);
  if (!ok(sticky_)) return sticky_;
  uint8_t cfg[kHilConfigMaxBytes];
  n = read_fully(src_, cfg, header_.config_bytes);
  if (n < 0) return sticky_ = Status::kIoError;
  if (static_cast<uint32_t>(n) < header_.config_bytes) return sticky_ = Status::kCorrupt;
  sticky_ = decode_hil_config(cfg, header_.config_bytes, &config_);
  return sticky_;
}

Status HilInputsReader::next(HilCommand* out) noexcept {
  if (!ok(sticky_)) return sticky_;
  const bool counted = header_.command_count != 0u;
  uint8_t rec[kHilCommandBytes];
  if (counted && read_ == header_.command_count) {
    const int32_t extra = read_fully(src_, rec, 1u);
    return sticky_ = extra < 0 ? Status::kIoError : (extra == 0 ? Status::kNotFound : Status::kCorrupt);
  }
  const int32_t n = read_fully(src_, rec, sizeof rec);
  if (n < 0) return sticky_ = Status::kIoError;
  if (static_cast<uint32_t>(n) < sizeof rec) return sticky_ = counted ? Status::kCorrupt : Status::kNotFound;
  HilCommand c;
  if (!ok(decode_hil_command(rec, &c)) || (read_ != 0u && c.tick < last_tick_)) return sticky_ = Status::kCorrupt;
  last_tick_ = c.tick;
  ++read_;
  *out = c;
  return Status::kOk;
}

}  // namespace rvp::core::hil
