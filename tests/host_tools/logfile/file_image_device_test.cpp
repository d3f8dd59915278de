// FileImageDevice and load_log on a card image: the log is read from the file as the reader asks
// (a whole card's image is not loaded into memory), with the file's end reading as erased card.
#include "host_tools/logfile/file_image_device.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/memory_block_device.hpp"
#include "log.pb.h"
#include "storage/log_store.hpp"

namespace rvp::logfile {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rvp_file_image_" + name)).string();
}

void write_file(const std::string& path, const std::vector<uint8_t>& bytes) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// A log of `n` State records on a 64-sector card; the card's written image.
std::vector<uint8_t> log_image(int n) {
  MemoryBlockDevice card(64);
  rvp::storage::StaticLogStore<2> store(card, rvp::storage::LogStoreConfig{});
  EXPECT_EQ(store.mount(), rvp::Status::kOk);
  for (int i = 0; i < n; ++i) {
    rvp::proto::LogRecord r;
    r.mutable_state()->set_t_us(static_cast<uint64_t>(i) * 500000u);
    const std::string bytes = r.SerializeAsString();
    EXPECT_EQ(store.append(reinterpret_cast<const uint8_t*>(bytes.data()), static_cast<uint32_t>(bytes.size())),
              rvp::Status::kOk);
  }
  EXPECT_EQ(store.sync(), rvp::Status::kOk);
  return card.image();
}

TEST(FileImageDevice, ReadsSectorsAndThePastTheEndAsErased) {
  std::vector<uint8_t> bytes(3 * 512 + 100);
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<uint8_t>(i * 31u + 7u);
  const std::string path = temp_path("sectors.img");
  write_file(path, bytes);
  FileImageDevice dev;
  std::string error;
  ASSERT_TRUE(dev.open(path, &error)) << error;
  EXPECT_EQ(dev.sector_count(), 4u);  // the partial last sector counts
  EXPECT_EQ(dev.file_bytes(), bytes.size());
  std::vector<uint8_t> got(2 * 512);
  ASSERT_EQ(dev.read(2, got.data(), 2), rvp::Status::kOk);  // crosses the file's end
  for (size_t i = 0; i < 512 + 100; ++i) ASSERT_EQ(got[i], bytes[2 * 512 + i]) << i;
  for (size_t i = 512 + 100; i < got.size(); ++i) ASSERT_EQ(got[i], 0xFF) << i;
  ASSERT_EQ(dev.read(0, got.data(), 1), rvp::Status::kOk);  // backwards: the window refills
  EXPECT_EQ(got[5], bytes[5]);
  EXPECT_EQ(dev.read(3, got.data(), 2), rvp::Status::kInvalidArgument);
  EXPECT_EQ(dev.write(0, got.data(), 1), rvp::Status::kInvalidArgument) << "the evidence is never written";
  std::remove(path.c_str());
}

// A log at the start of a card image far larger than the window (the rest never written, here
// a sparse file): load_log finds the same records as in the log's own image.
TEST(FileImageDevice, LoadLogReadsALogAtTheStartOfALargeCardImage) {
  const std::vector<uint8_t> image = log_image(40);
  const std::string path = temp_path("card.img");
  write_file(path, image);
  std::filesystem::resize_file(path, 64ull * 1024 * 1024);  // 131072 sectors
  const LogFile from_file = load_log(path);
  const LogFile from_memory = decode_log_image(image);
  EXPECT_EQ(from_file.stats.sectors_total, 131072u);
  ASSERT_EQ(from_file.records.size(), 40u);
  ASSERT_EQ(from_file.records.size(), from_memory.records.size());
  for (size_t i = 0; i < from_file.records.size(); ++i) {
    EXPECT_EQ(from_file.records[i].t_us, from_memory.records[i].t_us);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rvp::logfile
