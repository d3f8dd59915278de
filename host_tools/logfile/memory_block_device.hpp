// MemoryBlockDevice: a hal::BlockDevice over a growable in-memory image (host only).
//
// Purpose: the medium of the on-board log in the field simulator (rvplayer fly) and the medium a
// host tool reads a log file through. sector_count() is fixed at construction (the "card size");
// the image holds only the sectors up to the highest one written (or loaded), reads beyond return
// erased bytes (0xFF), so a large card costs memory only for what was written.
// image() = the medium up to its last written sector: what rvplayer writes as onboard.rvlog.
// Not thread-safe. Never fails (no power-cut injection: use storage::RamBlockDevice for that).
#pragma once
#include <cstdint>
#include <vector>

#include "hal/block_device.hpp"

namespace rvp::logfile {

class MemoryBlockDevice final : public rvp::hal::BlockDevice {
 public:
  // An erased medium of sector_count sectors.
  explicit MemoryBlockDevice(uint32_t sector_count, uint32_t preferred_write_sectors = 8);
  // A medium holding `image` (its size rounded up to whole sectors, padded with 0xFF);
  // sector_count = the image's sectors.
  explicit MemoryBlockDevice(std::vector<uint8_t> image);
  ~MemoryBlockDevice() = default;

  uint32_t sector_count() const noexcept override { return sector_count_; }
  uint32_t preferred_write_sectors() const noexcept override { return preferred_; }
  [[nodiscard]] rvp::Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override;
  [[nodiscard]] rvp::Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept override;
  [[nodiscard]] rvp::Status sync() noexcept override { return rvp::Status::kOk; }

  const std::vector<uint8_t>& image() const { return image_; }

 private:
  std::vector<uint8_t> image_;
  uint32_t sector_count_;
  uint32_t preferred_;
};

}  // namespace rvp::logfile
