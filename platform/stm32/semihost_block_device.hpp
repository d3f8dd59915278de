// SemihostBlockDevice — hal::BlockDevice on a host file through ARM semihosting: the SD-card
// stand-in of the M4 image under QEMU. open() creates/truncates the file; it grows as sectors
// are written. Reading a sector beyond the file's end fails (kIoError): HIL playback wraps the
// device in platform/hil/erased_tail_device.hpp, which answers those reads with erased bytes,
// so the medium image is the one `rvplayer fly` writes and the three targets compare.
//
// Where a real card plugs in: an `SdBlockDevice final : hal::BlockDevice` over the STM32F4 SDIO
// peripheral (CMD17/18 read, CMD24/25 write of 512 B blocks with DMA into the 192 KiB SRAM,
// CMD13 busy polling in sync()), or a FatFs-backed one (f_lseek + f_write on a pre-allocated
// contiguous log file, f_sync in sync()) — the same five calls; storage/ needs nothing else.
// Calling context: the writer (thread mode) only; never the ISR (semihosting blocks).
// RAM: ~16 B. Allocates no.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "platform/stm32/semihost_file.hpp"

namespace rvp::platform::stm32 {

class SemihostBlockDevice final : public hal::BlockDevice {
 public:
  SemihostBlockDevice() noexcept = default;

  // Creates (truncating) `path` as a medium of sector_count sectors, empty so far.
  [[nodiscard]] Status open(const char* path, uint32_t sector_count, uint32_t preferred_write_sectors) noexcept;
  void close() noexcept { file_.close(); }

  uint32_t sector_count() const noexcept override { return sectors_; }
  uint32_t preferred_write_sectors() const noexcept override { return preferred_; }
  [[nodiscard]] Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override;
  [[nodiscard]] Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept override;
  // Semihosting writes reach the host file synchronously; nothing is cached on the target.
  [[nodiscard]] Status sync() noexcept override { return file_.is_open() ? Status::kOk : Status::kIoError; }

 private:
  bool in_range(uint32_t first, uint32_t count) const noexcept {
    return count <= sectors_ && first <= sectors_ - count;
  }
  SemihostFile file_;
  uint32_t sectors_{0};
  uint32_t preferred_{1};
};

}  // namespace rvp::platform::stm32
