// LogWriter + PriorityRing + LogStore under simulated SD stalls, in simulated time (no sleeps).
//
// A 400 Hz producer (disturbance every tick, raw sensors every 2nd tick, state at 2 Hz, events
// at ~4/s plus a 30-event burst every 10 s) feeds the ring; the writer runs whenever it is not
// blocked; a device call that stalls blocks the writer for the stall's simulated duration while
// ticks continue. Afterwards the log is read back from the medium and checked: every event is
// there in order; every other record is either in the log or reported; the gap records
// partition the producer's ground-truth drop list exactly (counts per kind, first/last t_us).
#include "storage/log_writer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <vector>

#include "core/logger/priority_ring.hpp"
#include "storage/log_reader.hpp"
#include "storage/ram_block_device.hpp"

namespace {

using namespace rvp;
using namespace rvp::storage;
using core::GapInfo;
using core::Lane;

constexpr uint8_t kKindState = 2;
constexpr uint8_t kKindDist = 3;
constexpr uint8_t kKindRaw = 4;
constexpr uint8_t kKindEvent = 5;
constexpr uint8_t kGapTag = 0x47;

struct SimClock final : hal::Clock {
  uint64_t t = 0;
  uint64_t now_us() const noexcept override { return t; }
};

// Adds a simulated duration to every device call, chosen by `stall`.
class StallDevice final : public hal::BlockDevice {
 public:
  StallDevice(RamBlockDevice& inner, const SimClock& clock, std::function<uint64_t(uint64_t)> stall)
      : inner_(inner), clock_(clock), stall_(std::move(stall)) {}
  uint32_t sector_count() const noexcept override { return inner_.sector_count(); }
  uint32_t preferred_write_sectors() const noexcept override { return inner_.preferred_write_sectors(); }
  Status read(uint32_t s, uint8_t* d, uint32_t n) noexcept override { return inner_.read(s, d, n); }
  Status write(uint32_t s, const uint8_t* d, uint32_t n) noexcept override {
    debt_us += stall_(clock_.t + debt_us);
    return inner_.write(s, d, n);
  }
  Status sync() noexcept override {
    debt_us += stall_(clock_.t + debt_us);
    return inner_.sync();
  }
  uint64_t debt_us = 0;

 private:
  RamBlockDevice& inner_;
  const SimClock& clock_;
  std::function<uint64_t(uint64_t)> stall_;
};

uint32_t encode_gap(const GapInfo& g, uint8_t* out, uint32_t cap, void*) noexcept {
  if (cap < 1u + sizeof g) {
    return 0;
  }
  out[0] = kGapTag;
  std::memcpy(out + 1, &g, sizeof g);
  return 1u + sizeof g;
}

struct Rng {
  uint64_t s;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<uint32_t>(s >> 11);
  }
};

struct Drop {
  uint8_t kind;
  uint64_t t_us;
};

struct SimResult {
  uint32_t produced[8] = {};
  std::vector<Drop> drops;
  uint64_t total_stall_us = 0;
  uint64_t longest_stall_us = 0;
};

// Runs a 60 s flight; returns ground truth; `img` is the medium afterwards.
SimResult fly(std::vector<uint8_t>& img, uint32_t sectors, std::function<uint64_t(uint64_t)> stall, uint64_t seed) {
  SimResult res;
  RamBlockDevice ram(img.data(), sectors, 8);
  SimClock clock;
  StallDevice dev(ram, clock, std::move(stall));
  StaticLogStore<8> store(dev, LogStoreConfig{});
  EXPECT_EQ(store.mount(), Status::kOk);
  core::LoggerRing ring;
  LogWriterConfig wcfg;
  wcfg.max_records_per_step = 1;  // the simulation interleaves device stalls record by record
  LogWriter<core::LoggerRing> writer(ring, store, clock, encode_gap, nullptr, wcfg);
  Rng rng{seed};
  uint32_t counter[8] = {};
  uint64_t busy_until = 0;
  constexpr uint64_t kTickUs = 2500;
  constexpr uint32_t kTicks = 400u * 60u;
  auto push = [&](uint8_t kind, Lane lane, uint64_t t) {
    uint8_t b[core::RingRecord::kMaxPayloadBytes];
    const uint16_t size = static_cast<uint16_t>(20u + rng.next() % 71u);
    b[0] = kind;
    std::memcpy(b + 1, &counter[kind], 4);
    std::memcpy(b + 5, &t, 8);
    for (uint16_t k = 13; k < size; ++k) {
      b[k] = static_cast<uint8_t>(k ^ counter[kind]);
    }
    ++counter[kind];
    ++res.produced[kind];
    if (!ring.try_push(lane, kind, t, b, size)) {
      res.drops.push_back(Drop{kind, t});
    }
  };
  auto run_writer = [&]() {
    while (clock.t >= busy_until) {
      dev.debt_us = 0;
      uint32_t n = 0;
      (void)writer.step(&n);
      if (dev.debt_us > 0u) {
        busy_until = clock.t + dev.debt_us;
        res.total_stall_us += dev.debt_us;
        res.longest_stall_us = std::max(res.longest_stall_us, dev.debt_us);
        break;
      }
      if (n == 0u) {
        break;
      }
    }
  };
  uint32_t burst_left = 0;
  for (uint32_t tick = 0; tick < kTicks; ++tick) {
    clock.t = static_cast<uint64_t>(tick) * kTickUs;
    const uint64_t t = clock.t;
    push(kKindDist, Lane::kBulk, t);
    if (tick % 2u == 0u) {
      push(kKindRaw, Lane::kBulk, t);
    }
    if (tick % 200u == 0u) {
      push(kKindState, Lane::kState, t);
    }
    if (tick % 4000u == 1000u) {
      burst_left = 30;  // mission upload: 30 items over ~1 s
    }
    if ((burst_left > 0u && tick % 13u == 0u) || rng.next() % 100u == 0u) {
      if (burst_left > 0u && tick % 13u == 0u) {
        --burst_left;
      }
      push(kKindEvent, Lane::kEvent, t);
    }
    (void)ring.flush_gap();
    run_writer();
  }
  // Landing: keep the writer running until everything is drained and reported.
  for (uint32_t extra = 0; extra < 4000u; ++extra) {
    clock.t += kTickUs;
    (void)ring.flush_gap();
    run_writer();
    if (clock.t >= busy_until && ring.diagnostics().pending_gap_records == 0u &&
        ring.lane_size_approx(Lane::kBulk) + ring.lane_size_approx(Lane::kEvent) +
                ring.lane_size_approx(Lane::kState) + ring.lane_size_approx(Lane::kGap) ==
            0u) {
      break;
    }
  }
  EXPECT_EQ(writer.flush(), Status::kOk);
  EXPECT_EQ(writer.diagnostics().records_lost, 0u);
  EXPECT_EQ(ring.diagnostics().pending_gap_records, 0u);
  return res;
}

void verify(std::vector<uint8_t>& img, uint32_t sectors, const SimResult& res) {
  RamBlockDevice dev(img.data(), sectors, 8);
  LogReader reader(dev);
  ASSERT_EQ(reader.open(), Status::kOk);
  RecordView v{};
  uint32_t got[8] = {};
  int64_t last_counter[8];
  for (auto& c : last_counter) {
    c = -1;
  }
  std::vector<GapInfo> gaps;
  while (reader.next(&v) == Status::kOk) {
    ASSERT_GE(v.len, 1u);
    if (v.data[0] == kGapTag) {
      GapInfo g;
      ASSERT_EQ(v.len, 1u + sizeof g);
      std::memcpy(&g, v.data + 1, sizeof g);
      gaps.push_back(g);
      continue;
    }
    const uint8_t kind = v.data[0];
    ASSERT_LT(kind, 8u);
    uint32_t c = 0;
    std::memcpy(&c, v.data + 1, 4);
    ASSERT_GT(static_cast<int64_t>(c), last_counter[kind]) << "kind " << int(kind) << " reordered";
    if (kind == kKindEvent) {
      ASSERT_EQ(static_cast<int64_t>(c), last_counter[kind] + 1) << "event " << last_counter[kind] + 1 << " lost";
    }
    last_counter[kind] = c;
    ++got[kind];
  }
  EXPECT_EQ(got[kKindEvent], res.produced[kKindEvent]) << "events lost";
  uint32_t dropped[8] = {};
  for (const auto& d : res.drops) {
    ++dropped[d.kind];
  }
  EXPECT_EQ(dropped[kKindEvent], 0u);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(got[k] + dropped[k], res.produced[k]) << "kind " << k;
  }
  size_t di = 0;
  for (size_t gi = 0; gi < gaps.size(); ++gi) {
    const uint32_t n = gaps[gi].total();
    ASSERT_GT(n, 0u);
    ASSERT_LE(di + n, res.drops.size()) << "gap " << gi;
    uint32_t per[core::kRingKindCount] = {};
    for (size_t k = di; k < di + n; ++k) {
      ++per[res.drops[k].kind];
    }
    for (uint32_t k = 0; k < core::kRingKindCount; ++k) {
      ASSERT_EQ(gaps[gi].dropped[k], per[k]) << "gap " << gi << " kind " << k;
    }
    ASSERT_EQ(gaps[gi].t_first_us, res.drops[di].t_us) << "gap " << gi;
    ASSERT_EQ(gaps[gi].t_last_us, res.drops[di + n - 1].t_us) << "gap " << gi;
    di += n;
  }
  EXPECT_EQ(di, res.drops.size()) << "drops not reported by any gap";
  std::printf("produced events %u, bulk %u; dropped %zu in %zu gaps; stalls total %.1f s, longest %.3f s\n",
              res.produced[kKindEvent], res.produced[kKindDist] + res.produced[kKindRaw], res.drops.size(),
              gaps.size(), static_cast<double>(res.total_stall_us) * 1e-6,
              static_cast<double>(res.longest_stall_us) * 1e-6);
}

constexpr uint32_t kSectors = 8192;

TEST(LogWriterStall, Single500msStallLosesNoEventAndReportsEveryDrop) {
  std::vector<uint8_t> img(static_cast<size_t>(kSectors) * 512u, 0xFF);
  bool stalled = false;
  const SimResult res = fly(img, kSectors, [&](uint64_t t) -> uint64_t {
    if (!stalled && t >= 20000000u) {
      stalled = true;
      return 500000;
    }
    return 0;
  }, 1);
  EXPECT_TRUE(stalled);
  EXPECT_GT(res.drops.size(), 150u);  // 500 ms at 600 bulk records/s cannot fit in 16 slots
  verify(img, kSectors, res);
}

TEST(LogWriterStall, RandomStallsUpTo1sLoseNoEventAndReportEveryDrop) {
  std::vector<uint8_t> img(static_cast<size_t>(kSectors) * 512u, 0xFF);
  Rng rng{77};
  const SimResult res = fly(img, kSectors, [&](uint64_t) -> uint64_t {
    if (rng.next() % 24u != 0u) {
      return 0;
    }
    return rng.next() % 1000001u;  // 0..1 s
  }, 2);
  EXPECT_GT(res.longest_stall_us, 900000u);
  EXPECT_GT(res.drops.size(), 500u);
  verify(img, kSectors, res);
}

}  // namespace
