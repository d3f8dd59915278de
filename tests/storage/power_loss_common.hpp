// Shared machinery of the power-loss tests: a realistic record stream, a device that records
// every write, and the recovery check run after each simulated power cut.
#pragma once
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "hal/block_device.hpp"
#include "storage/log_reader.hpp"
#include "storage/log_store.hpp"
#include "storage/ram_block_device.hpp"

namespace rvp::storage::test {

struct Rng {
  uint64_t s;
  uint32_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<uint32_t>(s >> 11);
  }
  uint32_t range(uint32_t lo, uint32_t hi) { return lo + next() % (hi - lo + 1u); }  // inclusive
};

// Record i: 4-byte index then pseudo-random bytes; sizes lo..hi.
inline std::vector<std::vector<uint8_t>> make_records(uint32_t n, uint32_t lo, uint32_t hi, uint64_t seed) {
  Rng rng{seed};
  std::vector<std::vector<uint8_t>> out(n);
  for (uint32_t i = 0; i < n; ++i) {
    out[i].resize(rng.range(lo, hi));
    std::memcpy(out[i].data(), &i, 4);
    for (size_t k = 4; k < out[i].size(); ++k) {
      out[i][k] = static_cast<uint8_t>(rng.next());
    }
  }
  return out;
}

// A RAM device that keeps a log of every write, with how many records were appended and
// acknowledged (sync returned kOk) when the write started.
class RecordingDevice final : public hal::BlockDevice {
 public:
  struct Write {
    uint32_t first_sector;
    uint32_t count;
    size_t arena_offset;
    uint32_t acked_before;
    uint32_t appended_before;
  };

  RecordingDevice(uint32_t sectors, uint32_t preferred)
      : image_(static_cast<size_t>(sectors) * kSectorBytes, 0xA5), sectors_(sectors), preferred_(preferred) {}

  uint32_t sector_count() const noexcept override { return sectors_; }
  uint32_t preferred_write_sectors() const noexcept override { return preferred_; }
  Status read(uint32_t s, uint8_t* dst, uint32_t n) noexcept override {
    std::memcpy(dst, image_.data() + static_cast<size_t>(s) * kSectorBytes, static_cast<size_t>(n) * kSectorBytes);
    return Status::kOk;
  }
  Status write(uint32_t s, const uint8_t* src, uint32_t n) noexcept override {
    writes.push_back(Write{s, n, arena.size(), acked, appended});
    arena.insert(arena.end(), src, src + static_cast<size_t>(n) * kSectorBytes);
    std::memcpy(image_.data() + static_cast<size_t>(s) * kSectorBytes, src, static_cast<size_t>(n) * kSectorBytes);
    return Status::kOk;
  }
  Status sync() noexcept override { return Status::kOk; }

  std::vector<uint8_t> initial_image() const {
    return std::vector<uint8_t>(static_cast<size_t>(sectors_) * kSectorBytes, 0xA5);
  }
  // Applies write w to img, all of it or only its first `bytes` bytes.
  void apply(std::vector<uint8_t>& img, size_t w, size_t bytes) const {
    const Write& x = writes[w];
    const size_t total = static_cast<size_t>(x.count) * kSectorBytes;
    std::memcpy(img.data() + static_cast<size_t>(x.first_sector) * kSectorBytes, arena.data() + x.arena_offset,
                bytes < total ? bytes : total);
  }

  std::vector<Write> writes;
  std::vector<uint8_t> arena;
  uint32_t acked = 0;
  uint32_t appended = 0;

 private:
  std::vector<uint8_t> image_;
  uint32_t sectors_;
  uint32_t preferred_;
};

struct StreamResult {
  uint32_t appended = 0;
  uint32_t acked = 0;
};

// Appends the records to a fresh store on dev, syncing every 1..max_sync_gap records.
template <class Dev>
StreamResult run_stream(Dev& dev, const std::vector<std::vector<uint8_t>>& records, const LogStoreConfig& cfg,
                        uint32_t max_sync_gap, uint64_t seed, uint32_t* acked_out = nullptr,
                        uint32_t* appended_out = nullptr) {
  StaticLogStore<8> store(dev, cfg);
  StreamResult r;
  if (!ok(store.mount())) {
    return r;
  }
  Rng rng{seed};
  uint32_t until_sync = rng.range(1, max_sync_gap);
  for (const auto& rec : records) {
    const Status st = store.append(rec.data(), static_cast<uint32_t>(rec.size()));
    if (!ok(st)) {
      return r;
    }
    ++r.appended;
    if (appended_out != nullptr) {
      *appended_out = r.appended;
    }
    if (--until_sync == 0u) {
      if (!ok(store.sync())) {
        return r;
      }
      r.acked = r.appended;
      if (acked_out != nullptr) {
        *acked_out = r.acked;
      }
      until_sync = rng.range(1, max_sync_gap);
    }
  }
  if (ok(store.sync())) {
    r.acked = r.appended;
    if (acked_out != nullptr) {
      *acked_out = r.acked;
    }
  }
  return r;
}

// Streams the records of dev through `visit(view, index)`; stops at the first visit returning
// false. Returns "" or a failure description; *count = records visited.
template <class Visit>
std::string for_each_record(RamBlockDevice& dev, size_t* count, Visit&& visit) {
  LogReader reader(dev);
  if (!ok(reader.open())) {
    return "reader open failed";
  }
  RecordView v{};
  Status st;
  size_t i = 0;
  while (ok(st = reader.next(&v))) {
    if (!visit(v, i)) {
      *count = i;
      return "record " + std::to_string(i) + " of the recovered log is wrong";
    }
    ++i;
  }
  *count = i;
  return st == Status::kNotFound ? "" : "reader next failed";
}

inline bool same(const RecordView& v, const std::vector<uint8_t>& r) {
  return v.len == r.size() && std::memcmp(v.data, r.data(), v.len) == 0;
}

// The recovery invariants after a cut. `img` is the medium as the reboot finds it.
//  - recovered == records[a .. b) with a == 0 unless wrapping, acked <= b <= appended: every
//    acknowledged record is there bit-identical and nothing was invented or half-written;
//  - a second recovery changes nothing: mount (recovery) issues no write to the medium;
//  - appending works again: 3 new records + sync read back after the old ones, new boot id.
inline std::string check_recovery(std::vector<uint8_t>& img, uint32_t sectors, uint32_t preferred,
                                  const std::vector<std::vector<uint8_t>>& records, uint32_t acked,
                                  uint32_t appended, const LogStoreConfig& cfg) {
  const bool wrapping = cfg.full_policy == FullPolicy::kOverwriteOldest;
  RamBlockDevice dev(img.data(), sectors, preferred);
  uint32_t a = 0;
  uint32_t last_boot = 0;
  size_t n = 0;
  std::string err = for_each_record(dev, &n, [&](const RecordView& v, size_t i) {
    if (i == 0 && v.len >= 4) {
      std::memcpy(&a, v.data, 4);
      if (a >= records.size()) {
        return false;
      }
    }
    last_boot = v.boot_id;
    return a + i < records.size() && same(v, records[a + i]);
  });
  if (!err.empty()) {
    return err;
  }
  if (!wrapping && a != 0u) {
    return "first recovered record is " + std::to_string(a) + ", not 0";
  }
  const size_t b = a + n;
  if (b < acked) {
    return "lost acknowledged records: recovered up to " + std::to_string(b) + " of " + std::to_string(acked);
  }
  if (b > appended) {
    return "recovered " + std::to_string(b) + " records but only " + std::to_string(appended) + " were appended";
  }
  {
    StaticLogStore<8> store(dev, cfg);
    if (!ok(store.mount())) {
      return "mount failed";
    }
    if (dev.writes() != 0u) {
      return "mount wrote to the medium";
    }
    // Appending works again.
    for (uint32_t i = 0; i < 3; ++i) {
      const uint8_t extra[5] = {0xEE, 0xEE, static_cast<uint8_t>(i), 1, 2};
      if (!ok(store.append(extra, sizeof extra))) {
        return "append after recovery failed";
      }
    }
    if (!ok(store.sync())) {
      return "sync after recovery failed";
    }
  }
  size_t m = 0;
  uint32_t tail_ok = 0;
  err = for_each_record(dev, &m, [&](const RecordView& v, size_t i) {
    if (!wrapping && i < n) {
      return same(v, records[i]);  // the old records are untouched
    }
    if (v.len == 5u && v.data[0] == 0xEE && v.boot_id > last_boot) {
      ++tail_ok;
    }
    return true;
  });
  if (!err.empty()) {
    return "after appending: " + err;
  }
  if (tail_ok != 3u || (!wrapping && m != n + 3u)) {
    return "records appended after recovery not read back (" + std::to_string(tail_ok) + ")";
  }
  return "";
}

}  // namespace rvp::storage::test
