// FileBlockDevice + LogStore on a real file: round trip, reboot (new device object) and recovery,
// clock monotonicity, control-thread start with SCHED_FIFO or the documented fallback.
#include "platform/linux/file_block_device.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <string>
#include <vector>

#include "platform/linux/control_thread.hpp"
#include "platform/linux/monotonic_clock.hpp"
#include "storage/log_reader.hpp"
#include "storage/log_store.hpp"

namespace {

using namespace rvp;
using namespace rvp::platform::linux_os;
using namespace rvp::storage;

std::string temp_path(const char* name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/" + name + "." + std::to_string(getpid());
}

TEST(FileBlockDevice, StoreRoundTripAndRecoveryAcrossReopen) {
  const std::string path = temp_path("rvp_fbd");
  std::remove(path.c_str());
  std::vector<std::vector<uint8_t>> in;
  for (int boot = 0; boot < 2; ++boot) {
    FileBlockDevice dev;
    ASSERT_EQ(dev.open(path.c_str(), 256, 8), Status::kOk);
    StaticLogStore<8> store(dev, LogStoreConfig{});
    ASSERT_EQ(store.mount(), Status::kOk);
    EXPECT_EQ(store.diagnostics().boot_id, static_cast<uint32_t>(boot + 1));
    for (uint32_t i = 0; i < 300; ++i) {
      std::vector<uint8_t> r(20u + i % 70u, static_cast<uint8_t>(i + 100u * static_cast<uint32_t>(boot)));
      in.push_back(r);
      ASSERT_EQ(store.append(r.data(), static_cast<uint32_t>(r.size())), Status::kOk);
      if (i % 7 == 0) {
        ASSERT_EQ(store.sync(), Status::kOk);
      }
    }
    ASSERT_EQ(store.sync(), Status::kOk);
  }
  FileBlockDevice dev;
  ASSERT_EQ(dev.open(path.c_str(), 256), Status::kOk);
  LogReader reader(dev);
  ASSERT_EQ(reader.open(), Status::kOk);
  std::vector<std::vector<uint8_t>> out;
  RecordView v{};
  while (reader.next(&v) == Status::kOk) {
    out.emplace_back(v.data, v.data + v.len);
  }
  EXPECT_EQ(out, in);
  uint8_t buf[512];
  EXPECT_EQ(dev.read(256, buf, 1), Status::kInvalidArgument);
  std::remove(path.c_str());
}

TEST(FileBlockDevice, OpenFailsCleanly) {
  FileBlockDevice dev;
  EXPECT_EQ(dev.open("/nonexistent-dir/x", 8), Status::kIoError);
  uint8_t buf[512] = {};
  EXPECT_EQ(dev.write(0, buf, 1), Status::kInvalidArgument);
}

TEST(MonotonicClock, NeverGoesBackwardsAndSleepsUntil) {
  MonotonicClock c;
  uint64_t prev = c.now_us();
  for (int i = 0; i < 1000; ++i) {
    const uint64_t t = c.now_us();
    ASSERT_GE(t, prev);
    prev = t;
  }
  const uint64_t target = c.now_us() + 2000;
  sleep_until_us(target);
  EXPECT_GE(c.now_us(), target);
}

TEST(ControlThread, RunsWithFifoOrFallsBack) {
  std::atomic<int> ran{0};
  ControlThread t;
  ASSERT_EQ(t.start([](void* p) noexcept { static_cast<std::atomic<int>*>(p)->store(1); }, &ran), Status::kOk);
  t.join();
  EXPECT_EQ(ran.load(), 1);
  std::printf("control thread SCHED_FIFO: %s\n", t.realtime() ? "yes" : "no (fallback)");
}

}  // namespace
