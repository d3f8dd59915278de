// End to end on Linux threads: a ControlThread producer pushes records into the LoggerRing, the
// WriterThread drains them through LogWriter into a LogStore on a file. Afterwards the file is
// read back: every event arrived, per-kind order holds, and the gap records account exactly for
// every missing record. Run under the host-tsan preset as well (label tsan).
#include "platform/linux/writer_thread.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "core/logger/priority_ring.hpp"
#include "platform/linux/control_thread.hpp"
#include "platform/linux/file_block_device.hpp"
#include "storage/log_reader.hpp"

namespace {

using namespace rvp;
using namespace rvp::platform::linux_os;
using namespace rvp::storage;
using core::GapInfo;
using core::Lane;

constexpr uint8_t kGapTag = 0x47;

uint32_t encode_gap(const GapInfo& g, uint8_t* out, uint32_t cap, void*) noexcept {
  if (cap < 1u + sizeof g) {
    return 0;
  }
  out[0] = kGapTag;
  std::memcpy(out + 1, &g, sizeof g);
  return 1u + sizeof g;
}

struct Producer {
  core::LoggerRing* ring;
  uint32_t produced[8];
  uint32_t dropped[8];
};

TEST(WriterThread, DrainsRingIntoFileWithExactAccounting) {
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir != nullptr ? dir : "/tmp") + "/rvp_wt." + std::to_string(getpid());
  std::remove(path.c_str());
  FileBlockDevice dev;
  ASSERT_EQ(dev.open(path.c_str(), 4096, 8), Status::kOk);
  StaticLogStore<8> store(dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  static core::LoggerRing ring;  // 13 KiB: static, as on the target
  MonotonicClock clock;
  LogWriter<core::LoggerRing> writer(ring, store, clock, encode_gap, nullptr);
  WriterThread<core::LoggerRing> wt(writer, 200);
  wt.start();

  Producer p{&ring, {}, {}};
  ControlThread ct;
  ASSERT_EQ(ct.start(
                [](void* ctx) noexcept {
                  auto* pr = static_cast<Producer*>(ctx);
                  uint8_t b[64];
                  // Events at the ring's budgeted worst case (priority_ring.hpp: 40 events/s,
                  // one every 25 ms of wall time), at least 16 of them: within the budget no
                  // event may be lost however the scheduler delays the writer (short of a
                  // 1.6 s stall). Faster events would test a rate the ring does not promise.
                  using Clock = std::chrono::steady_clock;
                  Clock::time_point next_event = Clock::now();
                  for (uint32_t i = 0; i < 30000 || pr->produced[5] < 16; ++i) {
                    const bool event_due = Clock::now() >= next_event;
                    if (event_due) next_event += std::chrono::milliseconds(25);
                    const uint8_t kind = event_due ? 5 : (i % 50u == 0u ? 2 : 3);
                    const Lane lane = kind == 5 ? Lane::kEvent : (kind == 2 ? Lane::kState : Lane::kBulk);
                    b[0] = kind;
                    std::memcpy(b + 1, &pr->produced[kind], 4);
                    ++pr->produced[kind];
                    if (!pr->ring->try_push(lane, kind, i, b, 40)) {
                      ++pr->dropped[kind];
                    }
                    (void)pr->ring->flush_gap();
                    if (i % 16u == 0u) {
                      std::this_thread::sleep_for(std::chrono::microseconds(50));  // ~ a control period
                    }
                  }
                  while (!pr->ring->flush_gap()) {
                    std::this_thread::yield();
                  }
                },
                &p),
            Status::kOk);
  ct.join();
  ASSERT_EQ(wt.stop(), Status::kOk);

  LogReader reader(dev);
  ASSERT_EQ(reader.open(), Status::kOk);
  RecordView v{};
  uint32_t got[8] = {};
  uint32_t reported[8] = {};
  int64_t last[8] = {-1, -1, -1, -1, -1, -1, -1, -1};
  while (reader.next(&v) == Status::kOk) {
    if (v.data[0] == kGapTag) {
      GapInfo g;
      std::memcpy(&g, v.data + 1, sizeof g);
      for (int k = 0; k < 8; ++k) {
        reported[k] += g.dropped[k];
      }
      continue;
    }
    uint32_t c = 0;
    std::memcpy(&c, v.data + 1, 4);
    ASSERT_GT(static_cast<int64_t>(c), last[v.data[0]]);
    last[v.data[0]] = c;
    ++got[v.data[0]];
  }
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(reported[k], p.dropped[k]) << "kind " << k;
    EXPECT_EQ(got[k] + p.dropped[k], p.produced[k]) << "kind " << k;
  }
  EXPECT_EQ(p.dropped[5], 0u) << "event dropped";
  std::printf("stored %u bulk, dropped %u bulk, events %u, writer steps %u, SCHED_FIFO %s\n", got[3], p.dropped[3],
              got[5], wt.steps(), ct.realtime() ? "yes" : "no");
  std::remove(path.c_str());
}

}  // namespace
