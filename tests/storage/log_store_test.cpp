// LogStore / LogReader behaviour without power cuts: round trip, batching, boot ids, recovery
// continuing a log, card-full policies, seal-on-sync, argument checks, corrupt sector handling.
#include "storage/log_store.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "storage/log_reader.hpp"
#include "storage/ram_block_device.hpp"
#include "storage/sector_format.hpp"

namespace {

using namespace rvp;
using namespace rvp::storage;

std::vector<uint8_t> rec(uint32_t i, uint32_t len) {
  std::vector<uint8_t> r(len);
  for (uint32_t k = 0; k < len; ++k) {
    r[k] = static_cast<uint8_t>(i * 7u + k);
  }
  if (len >= 4) {
    std::memcpy(r.data(), &i, 4);
  }
  return r;
}

std::vector<std::vector<uint8_t>> read_all(RamBlockDevice& dev, LogReaderDiagnostics* diag = nullptr,
                                           std::vector<uint32_t>* boots = nullptr) {
  LogReader r(dev);
  EXPECT_EQ(r.open(), Status::kOk);
  std::vector<std::vector<uint8_t>> out;
  RecordView v{};
  Status st;
  while ((st = r.next(&v)) == Status::kOk) {
    out.emplace_back(v.data, v.data + v.len);
    if (boots != nullptr) {
      boots->push_back(v.boot_id);
    }
  }
  EXPECT_EQ(st, Status::kNotFound);
  if (diag != nullptr) {
    *diag = r.diagnostics();
  }
  return out;
}

struct Medium {
  explicit Medium(uint32_t sectors, uint32_t preferred = 8)
      : image(static_cast<size_t>(sectors) * 512u, 0xFF), dev(image.data(), sectors, preferred) {}
  std::vector<uint8_t> image;
  RamBlockDevice dev;
};

TEST(LogStore, RoundTripAcrossSectorsWithAllSizes) {
  Medium m(256);
  StaticLogStore<8> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  std::vector<std::vector<uint8_t>> in;
  for (uint32_t i = 0; i < 120; ++i) {
    in.push_back(rec(i, 1u + (i * 4u) % kMaxRecordBytes));
    ASSERT_EQ(store.append(in.back().data(), static_cast<uint32_t>(in.back().size())), Status::kOk) << i;
  }
  in.push_back(rec(999, kMaxRecordBytes));
  ASSERT_EQ(store.append(in.back().data(), kMaxRecordBytes), Status::kOk);
  ASSERT_EQ(store.sync(), Status::kOk);
  EXPECT_EQ(read_all(m.dev), in);
  const auto d = store.diagnostics();
  EXPECT_EQ(d.records_committed, in.size());
  EXPECT_EQ(d.boot_id, 1u);
}

TEST(LogStore, RejectsBadArguments) {
  Medium m(8);
  StaticLogStore<2> store(m.dev, LogStoreConfig{});
  const uint8_t b[600] = {};
  EXPECT_EQ(store.append(b, 10), Status::kInvalidArgument);  // not mounted
  ASSERT_EQ(store.mount(), Status::kOk);
  EXPECT_EQ(store.append(b, 0), Status::kInvalidArgument);
  EXPECT_EQ(store.append(b, kMaxRecordBytes + 1u), Status::kInvalidArgument);
  EXPECT_EQ(store.append(nullptr, 4), Status::kInvalidArgument);
  EXPECT_EQ(store.append(b, kMaxRecordBytes), Status::kOk);
}

TEST(LogStore, BatchesFullSectorsToThePreferredSize) {
  Medium m(256, 8);
  StaticLogStore<8> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(1, 100);  // 4 records of 101 B per sector
  for (int i = 0; i < 4 * 8 * 3; ++i) {
    ASSERT_EQ(store.append(r.data(), 100), Status::kOk);
  }
  // 24 full sectors, but the third batch is written only when the next sector is needed.
  EXPECT_EQ(m.dev.writes(), 2u);
  EXPECT_EQ(store.diagnostics().sectors_written, 16u);
  ASSERT_EQ(store.sync(), Status::kOk);
  EXPECT_EQ(m.dev.writes(), 3u);
  EXPECT_EQ(m.dev.syncs(), 1u);
}

TEST(LogStore, RecoveryContinuesTheLogWithANewBootId) {
  Medium m(64);
  std::vector<std::vector<uint8_t>> in;
  for (uint32_t boot = 1; boot <= 3; ++boot) {
    StaticLogStore<4> store(m.dev, LogStoreConfig{});
    ASSERT_EQ(store.mount(), Status::kOk);
    EXPECT_EQ(store.diagnostics().boot_id, boot);
    for (uint32_t i = 0; i < 10; ++i) {
      in.push_back(rec(boot * 100u + i, 30));
      ASSERT_EQ(store.append(in.back().data(), 30), Status::kOk);
      if (i % 3 == 2) {
        ASSERT_EQ(store.sync(), Status::kOk);
      }
    }
    ASSERT_EQ(store.sync(), Status::kOk);
  }
  std::vector<uint32_t> boots;
  EXPECT_EQ(read_all(m.dev, nullptr, &boots), in);
  EXPECT_EQ(boots.front(), 1u);
  EXPECT_EQ(boots.back(), 3u);
  // Mounting again changes nothing on the medium.
  const auto before = m.image;
  StaticLogStore<4> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  EXPECT_EQ(m.image, before);
}

TEST(LogStore, CardFullStopRefusesAndCounts) {
  Medium m(4, 2);
  StaticLogStore<2> store(m.dev, LogStoreConfig{FullPolicy::kStop, false});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(0, 100);
  uint32_t accepted = 0;
  Status st = Status::kOk;
  for (int i = 0; i < 40; ++i) {
    st = store.append(r.data(), 100);
    if (st == Status::kOk) {
      ++accepted;
    } else {
      EXPECT_EQ(st, Status::kNoSpace);
    }
  }
  EXPECT_EQ(accepted, 16u);  // 4 sectors x 4 records
  EXPECT_EQ(store.diagnostics().records_refused, 40u - 16u);
  ASSERT_EQ(store.sync(), Status::kOk);
  EXPECT_EQ(read_all(m.dev).size(), 16u);
  // A reboot on the full card: still refuses, nothing lost.
  StaticLogStore<2> again(m.dev, LogStoreConfig{FullPolicy::kStop, false});
  ASSERT_EQ(again.mount(), Status::kOk);
  EXPECT_EQ(again.append(r.data(), 100), Status::kNoSpace);
  EXPECT_EQ(read_all(m.dev).size(), 16u);
}

TEST(LogStore, CardFullOverwriteOldestKeepsTheNewestSectors) {
  Medium m(8, 2);
  StaticLogStore<2> store(m.dev, LogStoreConfig{FullPolicy::kOverwriteOldest, false});
  ASSERT_EQ(store.mount(), Status::kOk);
  std::vector<std::vector<uint8_t>> in;
  for (uint32_t i = 0; i < 200; ++i) {  // 50 sectors on an 8-sector card
    in.push_back(rec(i, 100));
    ASSERT_EQ(store.append(in.back().data(), 100), Status::kOk);
    if (i % 5 == 0) {
      ASSERT_EQ(store.sync(), Status::kOk);
    }
  }
  ASSERT_EQ(store.sync(), Status::kOk);
  LogReaderDiagnostics d{};
  const auto got = read_all(m.dev, &d);
  ASSERT_FALSE(got.empty());
  uint32_t first = 0;
  std::memcpy(&first, got[0].data(), 4);
  // The newest 8 sectors hold the newest 32 records, contiguous and in order.
  ASSERT_EQ(got.size(), 32u);
  EXPECT_EQ(first, 200u - 32u);
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i], in[first + i]);
  }
  EXPECT_EQ(d.extent.first_seq, d.extent.last_seq - 7u);
  EXPECT_EQ(d.sectors_skipped, 0u);
  // Reboot and continue: the ring keeps going, boot id increments.
  StaticLogStore<2> again(m.dev, LogStoreConfig{FullPolicy::kOverwriteOldest, false});
  ASSERT_EQ(again.mount(), Status::kOk);
  const auto r = rec(1000, 100);
  ASSERT_EQ(again.append(r.data(), 100), Status::kOk);
  ASSERT_EQ(again.sync(), Status::kOk);
  const auto after = read_all(m.dev);
  EXPECT_EQ(after.back(), r);
  EXPECT_EQ(after.size(), 29u);  // 7 sectors of the old boot + 1 new sector holding 1 record
}

TEST(LogStore, SealOnSyncNeverRewritesASector) {
  Medium m(64, 1);
  StaticLogStore<4> store(m.dev, LogStoreConfig{FullPolicy::kStop, true});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(3, 20);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(store.append(r.data(), 20), Status::kOk);
    ASSERT_EQ(store.sync(), Status::kOk);
  }
  EXPECT_EQ(store.diagnostics().sectors_written, 10u);
  EXPECT_EQ(store.diagnostics().next_seq, 10u);
  EXPECT_EQ(read_all(m.dev).size(), 10u);
}

TEST(LogStore, PartialSectorIsRewrittenInPlaceBySuccessiveSyncs) {
  Medium m(64, 1);
  StaticLogStore<4> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(3, 20);
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(store.append(r.data(), 20), Status::kOk);
    ASSERT_EQ(store.sync(), Status::kOk);
  }
  EXPECT_EQ(store.diagnostics().next_seq, 1u);  // still the first sector
  EXPECT_EQ(read_all(m.dev).size(), 10u);
}

TEST(LogStore, ReaderSkipsACorruptSectorAndRejectsItsRecords) {
  Medium m(16, 1);
  StaticLogStore<1> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(5, 100);
  for (int i = 0; i < 12; ++i) {  // 3 sectors
    ASSERT_EQ(store.append(r.data(), 100), Status::kOk);
  }
  ASSERT_EQ(store.sync(), Status::kOk);
  m.image[512 + 200] ^= 0x01;  // one bit in sector 1's payload
  LogReaderDiagnostics d{};
  const auto got = read_all(m.dev, &d);
  EXPECT_EQ(got.size(), 8u);  // sector 1's four records are rejected (its only commit fails)
  // ... and said to be lost: its header is valid, its tail is not padding, and sector 2 of the
  // same boot follows, so no power cut explains it.
  EXPECT_EQ(d.sectors_skipped, 0u);
  EXPECT_EQ(d.sectors_cut, 1u);
  EXPECT_EQ(d.cut_elsewhere, 1u);
  m.image[512 + 200] ^= 0x01;
  m.image[512 + 9] ^= 0x40;  // sector 1's header (seq)
  const auto got2 = read_all(m.dev, &d);
  EXPECT_EQ(got2.size(), 8u);
  EXPECT_EQ(d.sectors_skipped, 1u);
}

// A power cut mid-write leaves bytes no commit covers in the boot's last sector: counted as cut,
// not as damage, before and after the next boot appends (a reader that called every torn tail
// damage would flag every card that lost power; one that called none hid damaged sectors).
TEST(LogStore, AWriteCutByPowerLossIsNotCalledDamage) {
  Medium m(16, 1);
  StaticLogStore<1> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(7, 100);
  for (int i = 0; i < 6; ++i) {  // sector 0 full (4 records), sector 1 holding 2
    ASSERT_EQ(store.append(r.data(), 100), Status::kOk);
  }
  ASSERT_EQ(store.sync(), Status::kOk);
  LogReaderDiagnostics d{};
  ASSERT_EQ(read_all(m.dev, &d).size(), 6u);
  EXPECT_EQ(d.sectors_cut, 0u) << "a synced log has no cut sector";
  // The third record's write lands torn in sector 1, after its last commit.
  const uint32_t end = parse_sector(&m.image[512]).committed_end;
  ASSERT_LT(end + 60u, 512u);
  for (uint32_t i = 0; i < 60u; ++i) m.image[512 + end + i] = static_cast<uint8_t>(0x40 + i);
  EXPECT_EQ(read_all(m.dev, &d).size(), 6u);
  EXPECT_EQ(d.sectors_cut, 1u);
  EXPECT_EQ(d.cut_elsewhere, 0u);
  StaticLogStore<1> next_boot(m.dev, LogStoreConfig{});
  ASSERT_EQ(next_boot.mount(), Status::kOk);
  ASSERT_EQ(next_boot.append(r.data(), 100), Status::kOk);
  ASSERT_EQ(next_boot.sync(), Status::kOk);
  EXPECT_EQ(read_all(m.dev, &d).size(), 7u);
  EXPECT_EQ(d.sectors_cut, 1u);
  EXPECT_EQ(d.cut_elsewhere, 0u) << "the next sector is another boot's: the cut was the power loss";
}

TEST(LogStore, IoErrorKeepsDataForRetry) {
  Medium m(16, 1);
  StaticLogStore<2> store(m.dev, LogStoreConfig{});
  ASSERT_EQ(store.mount(), Status::kOk);
  const auto r = rec(1, 50);
  ASSERT_EQ(store.append(r.data(), 50), Status::kOk);
  m.dev.arm_power_cut(0, PowerCut::kDropWrite);
  EXPECT_EQ(store.sync(), Status::kPowerLost);
  EXPECT_EQ(store.diagnostics().records_committed, 0u);
  EXPECT_GE(store.diagnostics().io_errors, 1u);
}

}  // namespace
