// LogWriter — drains the logger's PriorityRing into a LogStore (the writer task's loop body).
//
// Purpose: pop records in acceptance order, append them to the store, commit by policy, and make
// sure every record that was lost — dropped by the ring (ring gap records) or refused / failed by
// the store (card full, I/O error) — is reported by exactly one gap record in the log.
// Gap records are encoded by the caller's GapEncodeFn (the logger passes the protobuf Gap
// encoder of core/proto; tests pass their own), so storage does not depend on the schema.
//
// Commit policy: sync() after `sync_every_records` appended records, after any event-lane record
// (events are the forensically critical ones: committed within one step), and when
// `sync_interval_us` passed since the last commit with records pending.
// Store failures: the lost record is added to a writer-side pending GapInfo (reason kCardFull or
// kStorageError; a lost ring gap merges its counts in, keeping the writer's reason), which is
// appended before the next record once the store accepts data again.
//
// Calling context: the writer task only (blocks in device I/O). Platform loops call step()
// repeatedly (platform/linux WriterThread; thread mode on the M4). Not thread-safe itself; the
// ring's consumer side belongs to it. RAM: ~200 B + one RingRecord. Allocates no.
#pragma once
#include <cstdint>
#include <cstring>

#include "core/logger/ring_record.hpp"
#include "hal/assert.hpp"
#include "hal/clock.hpp"
#include "hal/status.hpp"
#include "storage/log_store.hpp"

namespace rvp::storage {

// Encodes `gap` into out (capacity cap); returns the encoded length, 0 if it does not fit.
using GapEncodeFn = uint32_t (*)(const core::GapInfo& gap, uint8_t* out, uint32_t cap, void* ctx) noexcept;

struct LogWriterConfig {
  uint32_t max_records_per_step = 64;
  uint32_t sync_every_records = 64;
  uint64_t sync_interval_us = 200000;
  bool sync_after_event = true;
};

struct LogWriterDiagnostics {
  uint32_t records_stored;   // ring records appended to the store (incl. ring gap records)
  uint32_t gaps_stored;      // gap records appended (ring + writer)
  uint32_t records_lost;     // refused / failed by the store, reported in a writer gap
  uint32_t store_errors;     // failed append / sync calls
  Status last_error;
};

template <class Ring>
class LogWriter {
 public:
  LogWriter(Ring& ring, LogStore& store, const hal::Clock& clock, GapEncodeFn encode_gap, void* ctx,
            const LogWriterConfig& cfg = LogWriterConfig{}) noexcept
      : ring_(ring), store_(store), clock_(clock), encode_gap_(encode_gap), ctx_(ctx), cfg_(cfg) {
    last_sync_us_ = clock_.now_us();
  }

  // Drains up to max_records_per_step records and commits when due. Returns the first store
  // error of this step (kOk otherwise); *drained = records popped from the ring.
  // Complexity O(records drained) + device I/O. Allocates no. Blocks yes. Callable from: writer.
  Status step(uint32_t* drained = nullptr) noexcept {
    Status result = Status::kOk;
    uint32_t n = 0;
    bool event_seen = false;
    while (n < cfg_.max_records_per_step && ring_.try_pop(rec_)) {
      ++n;
      event_seen = event_seen || rec_.lane == core::Lane::kEvent;
      const Status st = store_record(rec_);
      if (!ok(st) && ok(result)) {
        result = st;
      }
    }
    const uint64_t now = clock_.now_us();
    const bool due = since_sync_ >= cfg_.sync_every_records || (cfg_.sync_after_event && event_seen) ||
                     (since_sync_ > 0u && now - last_sync_us_ >= cfg_.sync_interval_us);
    if (due) {
      const Status st = commit(now);
      if (!ok(st) && ok(result)) {
        result = st;
      }
    }
    if (drained != nullptr) {
      *drained = n;
    }
    return result;
  }

  // Commits now (shutdown, before offload). Complexity O(buffered). Blocks yes.
  Status flush() noexcept {
    if (pending_.total() != 0u) {
      (void)append_pending_gap();
    }
    return commit(clock_.now_us());
  }

  const LogWriterDiagnostics& diagnostics() const noexcept { return d_; }
  uint32_t pending_lost() const noexcept { return pending_.total(); }

 private:
  static void merge(core::GapInfo& into, const core::GapInfo& g) noexcept {
    if (g.total() == 0u) {
      return;
    }
    if (into.total() == 0u || g.t_first_us < into.t_first_us) {
      into.t_first_us = g.t_first_us;
    }
    if (into.total() == 0u || g.t_last_us > into.t_last_us) {
      into.t_last_us = g.t_last_us;
    }
    for (uint32_t k = 0; k < core::kRingKindCount; ++k) {
      into.dropped[k] += g.dropped[k];
    }
    into.dropped_bytes += g.dropped_bytes;
    into.lanes_mask = static_cast<uint8_t>(into.lanes_mask | g.lanes_mask);
  }

  void note_error(Status st) noexcept {
    d_.store_errors++;
    d_.last_error = st;
  }

  Status append_gap(const core::GapInfo& g) noexcept {
    uint8_t buf[kMaxRecordBytes];
    const uint32_t len = encode_gap_(g, buf, kMaxRecordBytes, ctx_);
    RVP_ASSERT(len > 0u);
    const Status st = store_.append(buf, len);
    if (ok(st)) {
      d_.gaps_stored++;
      ++since_sync_;
    }
    return st;
  }

  Status append_pending_gap() noexcept {
    const Status st = append_gap(pending_);
    if (ok(st)) {
      pending_ = core::GapInfo{};
    } else {
      note_error(st);
    }
    return st;
  }

  Status store_record(const core::RingRecord& r) noexcept {
    if (pending_.total() != 0u) {
      const Status st = append_pending_gap();
      if (!ok(st)) {
        lose(r, st);
        return st;
      }
    }
    Status st = Status::kOk;
    if (r.lane == core::Lane::kGap) {
      core::GapInfo g;
      std::memcpy(&g, r.bytes, sizeof g);
      st = append_gap(g);
    } else if (r.size_bytes == 0u) {
      return Status::kOk;  // nothing to store: the store has no empty records
    } else {
      st = store_.append(r.bytes, r.size_bytes);
      if (ok(st)) {
        ++since_sync_;
      }
    }
    if (ok(st)) {
      d_.records_stored++;
      return st;
    }
    note_error(st);
    lose(r, st);
    return st;
  }

  void lose(const core::RingRecord& r, Status why) noexcept {
    if (r.lane == core::Lane::kGap) {
      core::GapInfo g;
      std::memcpy(&g, r.bytes, sizeof g);
      merge(pending_, g);
    } else {
      pending_.add(r.kind, r.t_us, r.size_bytes, r.lane);
      d_.records_lost++;
    }
    pending_.reason = why == Status::kNoSpace ? core::GapReason::kCardFull : core::GapReason::kStorageError;
  }

  Status commit(uint64_t now) noexcept {
    const Status st = store_.sync();
    if (!ok(st)) {
      note_error(st);
      return st;
    }
    since_sync_ = 0;
    last_sync_us_ = now;
    return st;
  }

  Ring& ring_;
  LogStore& store_;
  const hal::Clock& clock_;
  GapEncodeFn encode_gap_;
  void* ctx_;
  LogWriterConfig cfg_;
  LogWriterDiagnostics d_{};
  core::GapInfo pending_{};
  core::RingRecord rec_{};
  uint32_t since_sync_{0};
  uint64_t last_sync_us_{0};
};

}  // namespace rvp::storage
