// SectorSink: where the offload client puts the sectors it pulled, in order from sector 0. What
// it holds when a client starts is the prefix a resumed offload verifies and continues from.
// FileSectorSink keeps them in a file (the pulled log image, readable by `rvplayer log dump`);
// MemorySectorSink in RAM (tests, fuzzing). Host only; errors throw std::runtime_error.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace rvp::offload {

class SectorSink {
 public:
  virtual ~SectorSink() = default;
  virtual uint32_t sectors() const = 0;                     // complete sectors held
  virtual void read(uint32_t index, uint8_t* out) const = 0;  // 512 bytes of a held sector
  virtual void append(const uint8_t* sector) = 0;
  virtual void truncate(uint32_t sectors) = 0;
  virtual void flush() {}  // make what is held durable (a restart finds it)
};

class MemorySectorSink final : public SectorSink {
 public:
  uint32_t sectors() const override { return static_cast<uint32_t>(bytes_.size() / 512); }
  void read(uint32_t index, uint8_t* out) const override;
  void append(const uint8_t* sector) override { bytes_.insert(bytes_.end(), sector, sector + 512); }
  void truncate(uint32_t sectors) override { bytes_.resize(static_cast<size_t>(sectors) * 512); }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  std::vector<uint8_t>& bytes() { return bytes_; }

 private:
  std::vector<uint8_t> bytes_;
};

// A file of whole sectors. Opening with resume = true keeps the file's whole sectors (a torn tail
// of a previous run, size not a multiple of 512, is cut off); resume = false empties it.
class FileSectorSink final : public SectorSink {
 public:
  FileSectorSink(const std::string& path, bool resume);
  ~FileSectorSink() override;
  FileSectorSink(const FileSectorSink&) = delete;
  FileSectorSink& operator=(const FileSectorSink&) = delete;

  uint32_t sectors() const override { return sectors_; }
  void read(uint32_t index, uint8_t* out) const override;
  void append(const uint8_t* sector) override;
  void truncate(uint32_t sectors) override;
  void flush() override;

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  uint32_t sectors_ = 0;
};

}  // namespace rvp::offload
