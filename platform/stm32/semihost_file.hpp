// SemihostFile — a host file opened through ARM semihosting (QEMU's stand-in for the SD card
// and for the HIL input files), plus SemihostByteSource, a buffered sequential reader of one.
//
// Calling context: thread mode only. Each call traps to the debugger/QEMU and blocks for the
// host's I/O, so it must never run in the control ISR (HIL playback reads ahead in thread mode
// into core/hil/hil_feed.hpp). Never on a flying vehicle without a debugger (BKPT faults).
// RAM: 8 B per file; SemihostByteSource adds its buffer (kBufferBytes). Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/byte_source.hpp"
#include "hal/status.hpp"

namespace rvp::platform::stm32 {

class SemihostFile {
 public:
  enum class Mode : uint32_t { kReadBinary = 1, kReadWriteBinary = 3, kCreateReadWriteBinary = 7 };  // "rb" "r+b" "w+b"

  SemihostFile() noexcept = default;
  SemihostFile(const SemihostFile&) = delete;
  SemihostFile& operator=(const SemihostFile&) = delete;

  [[nodiscard]] Status open(const char* path, Mode mode) noexcept;
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }

  // Bytes read (< n at end of file), or -1 on error.
  int32_t read(uint8_t* dst, uint32_t n) noexcept;
  [[nodiscard]] Status write(const uint8_t* src, uint32_t n) noexcept;  // all or kIoError
  [[nodiscard]] Status seek(uint32_t offset) noexcept;

 private:
  int32_t fd_{-1};
};

template <uint32_t kBufferBytes>
class SemihostByteSource final : public core::hil::ByteSource {
 public:
  explicit SemihostByteSource(SemihostFile& f) noexcept : f_(f) {}
  int32_t read(uint8_t* dst, uint32_t n) noexcept override {
    if (pos_ == len_) {
      const int32_t got = f_.read(buf_, kBufferBytes);  // one trap per kBufferBytes
      if (got < 0) return -1;
      pos_ = 0;
      len_ = static_cast<uint32_t>(got);
      if (len_ == 0u) return 0;
    }
    const uint32_t left = len_ - pos_;
    const uint32_t k = n < left ? n : left;
    for (uint32_t i = 0; i < k; ++i) dst[i] = buf_[pos_ + i];
    pos_ += k;
    return static_cast<int32_t>(k);
  }

 private:
  SemihostFile& f_;
  uint8_t buf_[kBufferBytes];
  uint32_t pos_{0};
  uint32_t len_{0};
};

}  // namespace rvp::platform::stm32
