// SectorSink implementations (see sector_sink.hpp).
#include "host_tools/offload/sector_sink.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace rvp::offload {
namespace {

[[noreturn]] void io_error(const std::string& path, const char* what) {
  throw std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

void MemorySectorSink::read(uint32_t index, uint8_t* out) const {
  if (index >= sectors()) throw std::runtime_error("MemorySectorSink: sector out of range");
  std::memcpy(out, bytes_.data() + static_cast<size_t>(index) * 512, 512);
}

FileSectorSink::FileSectorSink(const std::string& path, bool resume) : path_(path) {
  f_ = std::fopen(path.c_str(), resume ? "r+b" : "w+b");
  if (f_ == nullptr && resume && errno == ENOENT) f_ = std::fopen(path.c_str(), "w+b");
  if (f_ == nullptr) io_error(path, "cannot open for writing");
  if (std::fseek(f_, 0, SEEK_END) != 0) io_error(path, "cannot seek");
  const long size = std::ftell(f_);
  if (size < 0) io_error(path, "cannot tell its size");
  sectors_ = static_cast<uint32_t>(static_cast<unsigned long>(size) / 512u);
  if (static_cast<unsigned long>(size) % 512u != 0) truncate(sectors_);
}

FileSectorSink::~FileSectorSink() {
  if (f_ != nullptr) std::fclose(f_);
}

void FileSectorSink::read(uint32_t index, uint8_t* out) const {
  if (index >= sectors_) throw std::runtime_error(path_ + ": sector out of range");
  if (std::fseek(f_, static_cast<long>(index) * 512, SEEK_SET) != 0 || std::fread(out, 1, 512, f_) != 512) {
    io_error(path_, "cannot read back a pulled sector");
  }
}

void FileSectorSink::append(const uint8_t* sector) {
  if (std::fseek(f_, static_cast<long>(sectors_) * 512, SEEK_SET) != 0 || std::fwrite(sector, 1, 512, f_) != 512) {
    io_error(path_, "cannot write");
  }
  ++sectors_;
}

void FileSectorSink::truncate(uint32_t sectors) {
  if (std::fflush(f_) != 0 || ftruncate(fileno(f_), static_cast<off_t>(sectors) * 512) != 0) {
    io_error(path_, "cannot truncate");
  }
  sectors_ = sectors;
}

void FileSectorSink::flush() {
  if (std::fflush(f_) != 0 || fsync(fileno(f_)) != 0) io_error(path_, "cannot flush");
}

}  // namespace rvp::offload
