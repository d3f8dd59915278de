#include "platform/stm32/semihost_file.hpp"

#include <cstring>

#include "platform/stm32/semihosting.hpp"

namespace rvp::platform::stm32 {
namespace {
constexpr uint32_t kSysOpen = 0x01;
constexpr uint32_t kSysClose = 0x02;
constexpr uint32_t kSysWrite = 0x05;
constexpr uint32_t kSysRead = 0x06;
constexpr uint32_t kSysSeek = 0x0A;
// Parameter blocks are arrays of 32-bit words; pointers fit (ILP32).
uint32_t word(const void* p) noexcept { return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(p)); }
}  // namespace

Status SemihostFile::open(const char* path, Mode mode) noexcept {
  close();
  const uint32_t block[3] = {word(path), static_cast<uint32_t>(mode), static_cast<uint32_t>(std::strlen(path))};
  const auto fd = static_cast<int32_t>(semihost_call(kSysOpen, block));
  if (fd < 0) return Status::kIoError;
  fd_ = fd;
  return Status::kOk;
}

void SemihostFile::close() noexcept {
  if (fd_ < 0) return;
  const uint32_t block[1] = {static_cast<uint32_t>(fd_)};
  (void)semihost_call(kSysClose, block);
  fd_ = -1;
}

int32_t SemihostFile::read(uint8_t* dst, uint32_t n) noexcept {
  if (fd_ < 0) return -1;
  const uint32_t block[3] = {static_cast<uint32_t>(fd_), word(dst), n};
  const uint32_t not_read = semihost_call(kSysRead, block);  // returns the bytes NOT read
  if (not_read > n) return -1;
  return static_cast<int32_t>(n - not_read);
}

Status SemihostFile::write(const uint8_t* src, uint32_t n) noexcept {
  if (fd_ < 0) return Status::kIoError;
  const uint32_t block[3] = {static_cast<uint32_t>(fd_), word(src), n};
  return semihost_call(kSysWrite, block) == 0u ? Status::kOk : Status::kIoError;
}

Status SemihostFile::seek(uint32_t offset) noexcept {
  if (fd_ < 0) return Status::kIoError;
  const uint32_t block[2] = {static_cast<uint32_t>(fd_), offset};
  return semihost_call(kSysSeek, block) == 0u ? Status::kOk : Status::kIoError;
}

}  // namespace rvp::platform::stm32
