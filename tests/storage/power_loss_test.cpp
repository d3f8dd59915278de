// Power-loss tests of the log store (STYLE.md §16).
//
// The stream is run once on a RecordingDevice, which keeps every write. Case (n, mode, k): the
// medium as it was before write n, plus write n landed not at all / whole / torn after k bytes;
// everything later never happened. For each case check_recovery() asserts the invariants:
// every acknowledged record recovered bit-identical, nothing beyond what was appended (so no
// partial or corrupt record), a second recovery changes nothing, appending works again.
// Built twice: the small exhaustive variant (host + Cortex-A7) and, with RVP_POWER_LOSS_FULL,
// the realistic one (host only): 10 000 records of 20..90 bytes, a cut at every write and at
// 10 000 random (write, byte) points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <utility>

#include "power_loss_common.hpp"

namespace rvp::storage::test {
namespace {

struct Case {
  uint32_t write;
  PowerCut mode;
  uint32_t torn_bytes;
};

struct Outcome {
  uint32_t cases = 0;
  uint32_t failures = 0;
};

// Runs the cases (sorted by write index) against the recorded stream.
Outcome run_cases(const RecordingDevice& rec, uint32_t sectors, uint32_t preferred,
                  const std::vector<std::vector<uint8_t>>& records, std::vector<Case> cases,
                  const LogStoreConfig& cfg) {
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.write < b.write; });
  Outcome out;
  std::vector<uint8_t> base = rec.initial_image();  // medium before write `applied`
  uint32_t applied = 0;
  std::vector<uint8_t> work;
  for (const Case& c : cases) {
    while (applied < c.write) {
      rec.apply(base, applied, SIZE_MAX);
      ++applied;
    }
    work = base;
    const auto& w = rec.writes[c.write];
    const size_t bytes = static_cast<size_t>(w.count) * kSectorBytes;
    if (c.mode == PowerCut::kWholeWrite) {
      rec.apply(work, c.write, bytes);
    } else if (c.mode == PowerCut::kTornWrite) {
      rec.apply(work, c.write, c.torn_bytes);
    }
    // A write can only carry records appended before it began (a batch write inside append()
    // precedes the record being appended), so appended_before bounds what may be recovered.
    const std::string err =
        check_recovery(work, sectors, preferred, records, w.acked_before, w.appended_before, cfg);
    ++out.cases;
    if (!err.empty()) {
      ++out.failures;
      if (out.failures <= 5) {
        ADD_FAILURE() << "power cut at write n=" << c.write << " mode=" << static_cast<int>(c.mode)
                      << " torn_bytes=" << c.torn_bytes << " (acked " << w.acked_before << "): " << err;
      }
    }
  }
  return out;
}

void record_stream(RecordingDevice& dev, const std::vector<std::vector<uint8_t>>& records, const LogStoreConfig& cfg,
                   uint32_t max_sync_gap, uint64_t seed) {
  const StreamResult r = run_stream(dev, records, cfg, max_sync_gap, seed, &dev.acked, &dev.appended);
  ASSERT_EQ(r.appended, records.size());
  ASSERT_EQ(r.acked, records.size());
}

#ifndef RVP_POWER_LOSS_FULL

// Small stream, exhaustive: every write x {drop, whole, torn every 13 bytes and at sector edges}.
void exhaustive(const LogStoreConfig& cfg, uint32_t sectors, uint64_t seed) {
  constexpr uint32_t kPreferred = 4;
  const auto records = make_records(300, 20, 90, seed);
  RecordingDevice dev(sectors, kPreferred);
  record_stream(dev, records, cfg, 4, seed + 1);
  std::vector<Case> cases;
  for (uint32_t n = 0; n < dev.writes.size(); ++n) {
    cases.push_back(Case{n, PowerCut::kDropWrite, 0});
    cases.push_back(Case{n, PowerCut::kWholeWrite, 0});
    const uint32_t bytes = dev.writes[n].count * kSectorBytes;
    for (uint32_t k = 1; k < bytes; k += 13) {
      cases.push_back(Case{n, PowerCut::kTornWrite, k});
    }
    for (uint32_t s = 1; s < dev.writes[n].count; ++s) {
      for (uint32_t k : {s * kSectorBytes - 1u, s * kSectorBytes, s * kSectorBytes + 1u}) {
        cases.push_back(Case{n, PowerCut::kTornWrite, k});
      }
    }
  }
  const Outcome o = run_cases(dev, sectors, kPreferred, records, cases, cfg);
  std::printf("writes %zu, cases %u, failures %u\n", dev.writes.size(), o.cases, o.failures);
  EXPECT_EQ(o.failures, 0u);
  EXPECT_GT(o.cases, 5000u);
}

TEST(PowerLoss, ExhaustiveSmallStreamStopPolicy) {
  exhaustive(LogStoreConfig{FullPolicy::kStop, false}, 64, 1);
}

TEST(PowerLoss, ExhaustiveSmallStreamSealOnSync) {
  exhaustive(LogStoreConfig{FullPolicy::kStop, true}, 128, 2);
}

TEST(PowerLoss, ExhaustiveSmallStreamOverwriteOldestWrapping) {
  exhaustive(LogStoreConfig{FullPolicy::kOverwriteOldest, false}, 12, 3);  // wraps ~4 times
}

#else

TEST(PowerLossFull, RealisticStreamEveryWriteAndRandomTornOffsets) {
  constexpr uint32_t kPreferred = 8;
  const auto records = make_records(10000, 20, 90, 42);
  size_t bytes = 0;
  for (const auto& r : records) {
    bytes += r.size() + 1u;
  }
  const uint32_t sectors = static_cast<uint32_t>(bytes / 400u) + 64u;
  const LogStoreConfig cfg{FullPolicy::kStop, false};
  RecordingDevice dev(sectors, kPreferred);
  record_stream(dev, records, cfg, 8, 43);
  std::vector<Case> cases;
  const uint32_t writes = static_cast<uint32_t>(dev.writes.size());
  for (uint32_t n = 0; n < writes; ++n) {
    cases.push_back(Case{n, PowerCut::kDropWrite, 0});
  }
  Rng rng{44};
  for (int i = 0; i < 10000; ++i) {
    const uint32_t n = rng.next() % writes;
    const uint32_t k = rng.next() % (dev.writes[n].count * kSectorBytes);
    cases.push_back(Case{n, PowerCut::kTornWrite, k});
  }
  const Outcome o = run_cases(dev, sectors, kPreferred, records, cases, cfg);
  std::printf("records %zu, sectors %u, writes %u, power-cut cases %u, failures %u\n", records.size(), sectors,
              writes, o.cases, o.failures);
  EXPECT_EQ(o.failures, 0u);
  EXPECT_GE(o.cases, writes + 10000u);
}

#endif

}  // namespace
}  // namespace rvp::storage::test
