#include "core/proto/wire_writer.hpp"

namespace rvp::core::pb {

bool Writer::reserve(size_t n) noexcept {
  if (status_ != Status::kOk) {
    return false;
  }
  if (n > cap_ - len_) {  // len_ <= cap_ always holds, so no underflow
    status_ = Status::kNoSpace;
    return false;
  }
  return true;
}

void Writer::put_varint(uint64_t v) noexcept {
  if (!reserve(varint_size(v))) {
    return;
  }
  while (v >= 0x80U) {
    buf_[len_++] = static_cast<uint8_t>((v & 0x7FU) | 0x80U);
    v >>= 7U;
  }
  buf_[len_++] = static_cast<uint8_t>(v);
}

void Writer::put_fixed32(uint32_t v) noexcept {
  if (!reserve(4U)) {
    return;
  }
  for (unsigned i = 0; i < 4U; ++i) {
    buf_[len_++] = static_cast<uint8_t>(v >> (8U * i));
  }
}

void Writer::put_fixed64(uint64_t v) noexcept {
  if (!reserve(8U)) {
    return;
  }
  for (unsigned i = 0; i < 8U; ++i) {
    buf_[len_++] = static_cast<uint8_t>(v >> (8U * i));
  }
}

void Writer::put_bytes(const void* p, size_t n) noexcept {
  if (n == 0 || !reserve(n)) {
    return;
  }
  std::memcpy(buf_ + len_, p, n);
  len_ += n;
}

}  // namespace rvp::core::pb
