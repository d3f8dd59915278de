// hal::BlockDevice — a medium of fixed 512-byte sectors (SD card, eMMC partition, file, RAM image).
//
// Purpose: the only thing storage/ needs from the hardware. Sector-granular; a write of `count`
// sectors may be torn by a power cut (a prefix of its bytes lands, the rest keeps the old
// contents); `sync()` returns only when every previous write is durable.
// Calling context: the writer task only (never the control ISR: SD writes stall for hundreds of
// ms). One user at a time; implementations are not required to be thread-safe.
// Limits: sector index is uint32_t (2 TiB at 512 B). RAM: one vtable pointer in the interface.
//
// Implementations are `final`: platform/linux FileBlockDevice, storage RamBlockDevice (tests,
// power-cut injection), platform/stm32 semihosting / SD driver.
#pragma once
#include <cstdint>

#include "hal/status.hpp"

namespace rvp::hal {

class BlockDevice {
 public:
  static constexpr uint32_t kSectorBytes = 512;

  // Number of addressable sectors. Constant for the lifetime of the object.
  // Complexity O(1). Allocates no. Blocks no. Callable from: writer task.
  virtual uint32_t sector_count() const noexcept = 0;

  // Preferred number of sectors per write() (e.g. the card's page / allocation-unit size
  // divided by 512); >= 1. Writers batch to this size; smaller writes are legal.
  // Complexity O(1). Allocates no. Blocks no. Callable from: writer task.
  virtual uint32_t preferred_write_sectors() const noexcept = 0;

  // Reads `count` sectors starting at `first_sector` into dst (count * 512 bytes).
  // kInvalidArgument if the range exceeds sector_count(); kIoError / kPowerLost on failure.
  // Complexity O(count). Allocates no. Blocks yes (device time). Callable from: writer task.
  [[nodiscard]] virtual Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept = 0;

  // Writes `count` sectors starting at `first_sector` from src. Not durable until sync().
  // Complexity O(count). Allocates no. Blocks yes (device time, may stall). Callable from: writer.
  [[nodiscard]] virtual Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept = 0;

  // Makes every completed write durable (flush caches, fsync, CMD13 busy wait...).
  // Complexity O(dirty data). Allocates no. Blocks yes. Callable from: writer task.
  [[nodiscard]] virtual Status sync() noexcept = 0;

 protected:
  BlockDevice() = default;
  BlockDevice(const BlockDevice&) = default;
  BlockDevice& operator=(const BlockDevice&) = default;
  // Not virtual on purpose (no deleting destructor on the M4); never destroyed through the base.
  ~BlockDevice() = default;
};

}  // namespace rvp::hal
