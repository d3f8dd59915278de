#include "platform/linux/file_block_device.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>

namespace rvp::platform::linux_os {

FileBlockDevice::~FileBlockDevice() { close(); }

Status FileBlockDevice::open(const char* path, uint32_t sector_count, uint32_t preferred_write_sectors) noexcept {
  close();
  const int fd = ::open(path, O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return Status::kIoError;
  }
  const off_t want = static_cast<off_t>(sector_count) * static_cast<off_t>(kSectorBytes);
  struct stat st {};
  if (fstat(fd, &st) != 0 || (S_ISREG(st.st_mode) && st.st_size < want && ftruncate(fd, want) != 0)) {
    ::close(fd);
    return Status::kIoError;
  }
  fd_ = fd;
  sectors_ = sector_count;
  preferred_ = preferred_write_sectors < 1u ? 1u : preferred_write_sectors;
  return Status::kOk;
}

void FileBlockDevice::close() noexcept {
  if (fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

namespace {

// Full-length pread/pwrite, retrying short transfers and EINTR.
template <class Op>
Status transfer(Op op, size_t bytes, off_t offset) noexcept {
  size_t done = 0;
  while (done < bytes) {
    const ssize_t n = op(done, bytes - done, offset + static_cast<off_t>(done));
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      return Status::kIoError;
    }
    done += static_cast<size_t>(n);
  }
  return Status::kOk;
}

}  // namespace

Status FileBlockDevice::read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept {
  if (fd_ < 0 || first_sector > sectors_ || count > sectors_ - first_sector) {
    return Status::kInvalidArgument;
  }
  const int fd = fd_;
  return transfer([&](size_t at, size_t n, off_t off) { return ::pread(fd, dst + at, n, off); },
                  static_cast<size_t>(count) * kSectorBytes, static_cast<off_t>(first_sector) * static_cast<off_t>(kSectorBytes));
}

Status FileBlockDevice::write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept {
  if (fd_ < 0 || first_sector > sectors_ || count > sectors_ - first_sector) {
    return Status::kInvalidArgument;
  }
  const int fd = fd_;
  return transfer([&](size_t at, size_t n, off_t off) { return ::pwrite(fd, src + at, n, off); },
                  static_cast<size_t>(count) * kSectorBytes, static_cast<off_t>(first_sector) * static_cast<off_t>(kSectorBytes));
}

Status FileBlockDevice::sync() noexcept {
  if (fd_ < 0) {
    return Status::kInvalidArgument;
  }
  return ::fsync(fd_) == 0 ? Status::kOk : Status::kIoError;
}

}  // namespace rvp::platform::linux_os
