// FileByteSource — core::hil::ByteSource on a POSIX file (read(2) through a buffer): how the
// Linux firmware build (x86-64 and Cortex-A7) reads the HIL input files sensors.bin and
// hil_inputs.bin. Calling context: the thread that reads ahead (never the control thread).
// RAM: kBufferBytes + fd. Blocks: in read(2). Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/byte_source.hpp"
#include "hal/status.hpp"

namespace rvp::platform::linux_os {

class FileByteSource final : public core::hil::ByteSource {
 public:
  static constexpr uint32_t kBufferBytes = 8192;

  FileByteSource() noexcept = default;
  ~FileByteSource();
  FileByteSource(const FileByteSource&) = delete;
  FileByteSource& operator=(const FileByteSource&) = delete;

  // kIoError if `path` cannot be opened for reading.
  [[nodiscard]] Status open(const char* path) noexcept;
  void close() noexcept;

  int32_t read(uint8_t* dst, uint32_t n) noexcept override;

 private:
  int fd_{-1};
  uint8_t buf_[kBufferBytes];
  uint32_t pos_{0};
  uint32_t len_{0};
};

}  // namespace rvp::platform::linux_os
