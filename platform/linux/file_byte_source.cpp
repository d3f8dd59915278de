#include "platform/linux/file_byte_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace rvp::platform::linux_os {

FileByteSource::~FileByteSource() { close(); }

Status FileByteSource::open(const char* path) noexcept {
  close();
  fd_ = ::open(path, O_RDONLY | O_CLOEXEC);
  pos_ = 0;
  len_ = 0;
  return fd_ >= 0 ? Status::kOk : Status::kIoError;
}

void FileByteSource::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int32_t FileByteSource::read(uint8_t* dst, uint32_t n) noexcept {
  if (fd_ < 0) return -1;
  if (pos_ == len_) {
    ssize_t got;
    do {
      got = ::read(fd_, buf_, kBufferBytes);
    } while (got < 0 && errno == EINTR);
    if (got < 0) return -1;
    pos_ = 0;
    len_ = static_cast<uint32_t>(got);
    if (len_ == 0u) return 0;
  }
  const uint32_t left = len_ - pos_;
  const uint32_t k = n < left ? n : left;
  std::memcpy(dst, buf_ + pos_, k);
  pos_ += k;
  return static_cast<int32_t>(k);
}

}  // namespace rvp::platform::linux_os
