#include "platform/stm32/semihost_block_device.hpp"

namespace rvp::platform::stm32 {
Status SemihostBlockDevice::open(const char* path, uint32_t sector_count, uint32_t preferred_write_sectors) noexcept {
  if (sector_count == 0u || preferred_write_sectors == 0u) return Status::kInvalidArgument;
  if (!ok(file_.open(path, SemihostFile::Mode::kCreateReadWriteBinary))) return Status::kIoError;
  sectors_ = sector_count;
  preferred_ = preferred_write_sectors;
  return Status::kOk;
}

Status SemihostBlockDevice::read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept {
  if (!in_range(first_sector, count)) return Status::kInvalidArgument;
  if (!ok(file_.seek(first_sector * kSectorBytes))) return Status::kIoError;
  const int32_t n = file_.read(dst, count * kSectorBytes);
  return n == static_cast<int32_t>(count * kSectorBytes) ? Status::kOk : Status::kIoError;
}

Status SemihostBlockDevice::write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept {
  if (!in_range(first_sector, count)) return Status::kInvalidArgument;
  if (!ok(file_.seek(first_sector * kSectorBytes))) return Status::kIoError;
  return file_.write(src, count * kSectorBytes);
}

}  // namespace rvp::platform::stm32
