// ErasedTailDevice — a hal::BlockDevice decorator that gives HIL playback the medium semantics
// of `rvplayer fly`'s in-memory card (host_tools/logfile MemoryBlockDevice): the image is the
// medium up to its highest written sector, every sector never written reads as erased (0xFF).
// Reads beyond the written extent never reach the wrapped device; a write beyond it first
// fills the hole with erased sectors, so the image has no holes of other content. With that the
// log files of the M4 image (semihosting file), the Linux firmware (POSIX file, truncated to
// written_sectors() at exit) and rvplayer fly compare byte for byte.
// Calling context: the writer only (as the wrapped device). RAM: 16 B + one erased sector
// (static, shared). Complexity: as the wrapped device, plus O(hole) for a write past the
// extent. Allocates no.
#pragma once
#include <cstdint>
#include <cstring>

#include "hal/block_device.hpp"

namespace rvp::platform::hil {

class ErasedTailDevice final : public hal::BlockDevice {
 public:
  static constexpr uint8_t kErased = 0xFF;

  explicit ErasedTailDevice(hal::BlockDevice& inner) noexcept : inner_(inner) {}

  uint32_t sector_count() const noexcept override { return inner_.sector_count(); }
  uint32_t preferred_write_sectors() const noexcept override { return inner_.preferred_write_sectors(); }

  [[nodiscard]] Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override {
    if (!in_range(first_sector, count)) return Status::kInvalidArgument;
    uint32_t stored = 0;
    if (first_sector < written_) stored = written_ - first_sector < count ? written_ - first_sector : count;
    if (stored != 0u) {
      const Status st = inner_.read(first_sector, dst, stored);
      if (!ok(st)) return st;
    }
    std::memset(dst + stored * kSectorBytes, kErased, (count - stored) * kSectorBytes);
    return Status::kOk;
  }

  [[nodiscard]] Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept override {
    if (!in_range(first_sector, count)) return Status::kInvalidArgument;
    while (written_ < first_sector) {  // a hole: erase it explicitly
      const Status st = inner_.write(written_, erased_sector(), 1u);
      if (!ok(st)) return st;
      ++written_;
    }
    const Status st = inner_.write(first_sector, src, count);
    if (ok(st) && first_sector + count > written_) written_ = first_sector + count;
    return st;
  }

  [[nodiscard]] Status sync() noexcept override { return inner_.sync(); }

  // Sectors of the image: one past the highest sector written so far.
  uint32_t written_sectors() const noexcept { return written_; }

 private:
  bool in_range(uint32_t first, uint32_t count) const noexcept {
    return count <= sector_count() && first <= sector_count() - count;
  }
  static const uint8_t* erased_sector() noexcept {
    static uint8_t sector[kSectorBytes];
    if (sector[0] != kErased) std::memset(sector, kErased, sizeof sector);
    return sector;
  }

  hal::BlockDevice& inner_;
  uint32_t written_{0};
};

}  // namespace rvp::platform::hil
