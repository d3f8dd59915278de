#include "host_tools/logfile/memory_block_device.hpp"

#include <algorithm>
#include <cstring>

namespace rvp::logfile {

namespace {
constexpr uint32_t kSector = rvp::hal::BlockDevice::kSectorBytes;
constexpr uint8_t kErased = 0xFF;
}  // namespace

MemoryBlockDevice::MemoryBlockDevice(uint32_t sector_count, uint32_t preferred_write_sectors)
    : sector_count_(sector_count), preferred_(std::max<uint32_t>(1, preferred_write_sectors)) {}

MemoryBlockDevice::MemoryBlockDevice(std::vector<uint8_t> image) : image_(std::move(image)), preferred_(8) {
  const size_t sectors = (image_.size() + kSector - 1) / kSector;
  image_.resize(sectors * kSector, kErased);
  sector_count_ = static_cast<uint32_t>(sectors);
}

rvp::Status MemoryBlockDevice::read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept {
  if (static_cast<uint64_t>(first_sector) + count > sector_count_) return rvp::Status::kInvalidArgument;
  const size_t begin = static_cast<size_t>(first_sector) * kSector;
  const size_t len = static_cast<size_t>(count) * kSector;
  const size_t have = begin < image_.size() ? std::min(len, image_.size() - begin) : 0;
  if (have > 0) std::memcpy(dst, image_.data() + begin, have);
  std::memset(dst + have, kErased, len - have);
  return rvp::Status::kOk;
}

rvp::Status MemoryBlockDevice::write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept {
  if (static_cast<uint64_t>(first_sector) + count > sector_count_) return rvp::Status::kInvalidArgument;
  const size_t begin = static_cast<size_t>(first_sector) * kSector;
  const size_t len = static_cast<size_t>(count) * kSector;
  if (image_.size() < begin + len) image_.resize(begin + len, kErased);
  std::memcpy(image_.data() + begin, src, len);
  return rvp::Status::kOk;
}

}  // namespace rvp::logfile
