// ByteSource — a sequential stream of outside bytes (a file on the host, a semihosting file on
// the M4, a memory buffer in tests and fuzzers). The HIL readers parse from it.
// Calling context: whatever the implementation allows; the HIL readers call it from thread mode
// only (semihosting must never run in the control ISR). RAM: one vtable pointer.
#pragma once
#include <cstdint>
#include <cstring>

namespace rvp::core::hil {

class ByteSource {
 public:
  // Reads up to `n` bytes into dst. Returns the number read (0 = end of stream), or -1 on an I/O
  // error. A short read is not an error; callers loop. Allocates no. Blocks: the implementation's.
  virtual int32_t read(uint8_t* dst, uint32_t n) noexcept = 0;

 protected:
  ByteSource() = default;
  ByteSource(const ByteSource&) = default;
  ByteSource& operator=(const ByteSource&) = default;
  ~ByteSource() = default;  // never destroyed through the base (no deleting dtor on the M4)
};

// Reads exactly n bytes unless the stream ends or fails first; returns the count read (< n at end
// of stream) or -1 on an I/O error. Complexity O(n). Allocates no.
int32_t read_fully(ByteSource& src, uint8_t* dst, uint32_t n) noexcept;

// A ByteSource over a caller-owned buffer (tests, fuzz targets, host tools).
class MemoryByteSource final : public ByteSource {
 public:
  MemoryByteSource(const uint8_t* data, uint32_t size) noexcept : data_(data), size_(size) {}
  int32_t read(uint8_t* dst, uint32_t n) noexcept override {
    const uint32_t left = size_ - pos_;
    const uint32_t k = n < left ? n : left;
    if (k != 0u) {
      std::memcpy(dst, data_ + pos_, k);
    }
    pos_ += k;
    return static_cast<int32_t>(k);
  }

 private:
  const uint8_t* data_;
  uint32_t size_;
  uint32_t pos_{0};
};

}  // namespace rvp::core::hil
