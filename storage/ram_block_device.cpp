#include "storage/ram_block_device.hpp"

#include <cstring>

#include "hal/assert.hpp"

namespace rvp::storage {

RamBlockDevice::RamBlockDevice(uint8_t* image, uint32_t sector_count, uint32_t preferred_write_sectors) noexcept
    : image_(image), sector_count_(sector_count), preferred_(preferred_write_sectors < 1u ? 1u : preferred_write_sectors) {
  RVP_ASSERT(image != nullptr);
}

Status RamBlockDevice::read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept {
  if (dead_) {
    return Status::kPowerLost;
  }
  if (first_sector > sector_count_ || count > sector_count_ - first_sector) {
    return Status::kInvalidArgument;
  }
  std::memcpy(dst, image_ + static_cast<size_t>(first_sector) * kSectorBytes, static_cast<size_t>(count) * kSectorBytes);
  return Status::kOk;
}

Status RamBlockDevice::write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept {
  if (dead_) {
    return Status::kPowerLost;
  }
  if (first_sector > sector_count_ || count > sector_count_ - first_sector) {
    return Status::kInvalidArgument;
  }
  const uint32_t n = writes_++;
  size_t bytes = static_cast<size_t>(count) * kSectorBytes;
  uint8_t* dst = image_ + static_cast<size_t>(first_sector) * kSectorBytes;
  if (armed_ && n == cut_at_) {
    dead_ = true;
    switch (cut_mode_) {
      case PowerCut::kDropWrite: bytes = 0; break;
      case PowerCut::kWholeWrite: break;
      case PowerCut::kTornWrite: bytes = torn_bytes_ < bytes ? torn_bytes_ : bytes; break;
    }
    std::memcpy(dst, src, bytes);
    return Status::kPowerLost;
  }
  std::memcpy(dst, src, bytes);
  return Status::kOk;
}

Status RamBlockDevice::sync() noexcept {
  if (dead_) {
    return Status::kPowerLost;
  }
  ++syncs_;
  return Status::kOk;
}

void RamBlockDevice::arm_power_cut(uint32_t at_write, PowerCut mode, uint32_t torn_bytes) noexcept {
  armed_ = true;
  cut_at_ = at_write;
  cut_mode_ = mode;
  torn_bytes_ = torn_bytes;
}

}  // namespace rvp::storage
