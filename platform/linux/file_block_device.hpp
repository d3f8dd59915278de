// FileBlockDevice — hal::BlockDevice on a regular file or a block-device node (pread / pwrite /
// fsync). The file is extended to sector_count x 512 bytes on open if it is shorter.
// Calling context: the writer thread (blocking I/O). One user at a time. RAM: ~16 B + fd.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/status.hpp"

namespace rvp::platform::linux_os {

class FileBlockDevice final : public hal::BlockDevice {
 public:
  FileBlockDevice() noexcept = default;
  ~FileBlockDevice();
  FileBlockDevice(const FileBlockDevice&) = delete;
  FileBlockDevice& operator=(const FileBlockDevice&) = delete;

  // Opens (creating if needed) `path` as a medium of sector_count sectors.
  // kIoError if the file cannot be opened or sized. Blocks yes. Callable from: writer thread.
  [[nodiscard]] Status open(const char* path, uint32_t sector_count, uint32_t preferred_write_sectors = 8) noexcept;
  void close() noexcept;

  uint32_t sector_count() const noexcept override { return sectors_; }
  uint32_t preferred_write_sectors() const noexcept override { return preferred_; }
  [[nodiscard]] Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override;
  [[nodiscard]] Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept override;
  [[nodiscard]] Status sync() noexcept override;

 private:
  int fd_{-1};
  uint32_t sectors_{0};
  uint32_t preferred_{8};
};

}  // namespace rvp::platform::linux_os
