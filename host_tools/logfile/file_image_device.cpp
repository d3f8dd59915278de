#include "host_tools/logfile/file_image_device.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace rvp::logfile {

namespace {
constexpr uint32_t kSector = rvp::hal::BlockDevice::kSectorBytes;
constexpr uint8_t kErased = 0xFF;
}  // namespace

FileImageDevice::~FileImageDevice() {
  if (fd_ >= 0) ::close(fd_);
}

bool FileImageDevice::open(const std::string& path, std::string* error) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    *error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    *error = path + ": cannot stat (" + std::strerror(errno) + ")";
    return false;
  }
  uint64_t size = static_cast<uint64_t>(st.st_size);
  if (S_ISBLK(st.st_mode)) {  // a card reader's device node: its size is where the data ends
    const off_t end = ::lseek(fd_, 0, SEEK_END);
    size = end > 0 ? static_cast<uint64_t>(end) : 0;
  }
  const uint64_t sectors = (size + kSector - 1) / kSector;
  if (sectors > UINT32_MAX) {
    *error = path + ": larger than 2 TiB (the log's sector numbers are 32-bit)";
    return false;
  }
  file_bytes_ = size;
  sector_count_ = static_cast<uint32_t>(sectors);
  window_.assign(static_cast<size_t>(kWindowSectors) * kSector, kErased);
  return true;
}

bool FileImageDevice::fill_window(uint32_t first_sector) noexcept {
  const uint32_t n = std::min(kWindowSectors, sector_count_ - first_sector);
  const size_t want = static_cast<size_t>(n) * kSector;
  const off_t at = static_cast<off_t>(static_cast<uint64_t>(first_sector) * kSector);
  size_t got = 0;
  while (got < want) {
    const ssize_t r = ::pread(fd_, window_.data() + got, want - got, at + static_cast<off_t>(got));
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) return false;
    if (r == 0) break;  // the file's end inside its last sector
    got += static_cast<size_t>(r);
  }
  std::memset(window_.data() + got, kErased, want - got);
  window_first_ = first_sector;
  window_sectors_ = n;
  return true;
}

rvp::Status FileImageDevice::read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept {
  if (fd_ < 0 || static_cast<uint64_t>(first_sector) + count > sector_count_) return rvp::Status::kInvalidArgument;
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t s = first_sector + i;
    if (window_sectors_ == 0 || s < window_first_ || s >= window_first_ + window_sectors_) {
      if (!fill_window(s)) return rvp::Status::kIoError;
    }
    std::memcpy(dst + static_cast<size_t>(i) * kSector,
                window_.data() + static_cast<size_t>(s - window_first_) * kSector, kSector);
  }
  return rvp::Status::kOk;
}

}  // namespace rvp::logfile
