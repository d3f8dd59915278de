// FileImageDevice: a read-only hal::BlockDevice over a file holding a card image or an
// onboard.rvlog, read sector by sector as the log reader asks (host only).
//
// Purpose: reading a whole SD card image (`dd` of a 32 GB card) without loading it: memory stays
// at the read-ahead window (kWindowSectors x 512 B) whatever the card's size, where reading the
// image into memory first needed twice the card in RAM. sector_count() = the file's size in
// sectors, rounded up; the bytes past the end of the file read as erased (0xFF), as
// MemoryBlockDevice pads an image. write() and sync() refuse (kInvalidArgument): a reader
// must not change the evidence. Not thread-safe.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "hal/block_device.hpp"

namespace rvp::logfile {

class FileImageDevice final : public rvp::hal::BlockDevice {
 public:
  static constexpr uint32_t kWindowSectors = 256;  // sequential reads are served from here

  FileImageDevice() = default;
  ~FileImageDevice();
  FileImageDevice(const FileImageDevice&) = delete;
  FileImageDevice& operator=(const FileImageDevice&) = delete;

  // false and *error ("PATH: why") if the file cannot be opened or is too large for 32-bit
  // sector numbers (2 TiB).
  bool open(const std::string& path, std::string* error);
  uint64_t file_bytes() const noexcept { return file_bytes_; }

  uint32_t sector_count() const noexcept override { return sector_count_; }
  uint32_t preferred_write_sectors() const noexcept override { return 1; }
  [[nodiscard]] rvp::Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override;
  [[nodiscard]] rvp::Status write(uint32_t, const uint8_t*, uint32_t) noexcept override {
    return rvp::Status::kInvalidArgument;
  }
  [[nodiscard]] rvp::Status sync() noexcept override { return rvp::Status::kInvalidArgument; }

 private:
  bool fill_window(uint32_t first_sector) noexcept;

  int fd_ = -1;
  uint64_t file_bytes_ = 0;
  uint32_t sector_count_ = 0;
  std::vector<uint8_t> window_;
  uint32_t window_first_ = 0;
  uint32_t window_sectors_ = 0;  // sectors held in window_ (0: empty)
};

}  // namespace rvp::logfile
