#include "storage/log_store.hpp"

#include <cstring>

#include "hal/assert.hpp"
#include "storage/crc32.hpp"
#include "storage/log_scan.hpp"

namespace rvp::storage {

LogStore::LogStore(hal::BlockDevice& dev, uint8_t* buffer, uint32_t buffer_sectors, const LogStoreConfig& cfg) noexcept
    : dev_(dev), buf_(buffer), buf_sectors_(buffer_sectors), batch_(1), sector_count_(0), cfg_(cfg) {
  RVP_ASSERT(buffer != nullptr && buffer_sectors >= 1u);
}

Status LogStore::mount() noexcept {
  mounted_ = false;
  open_ = false;
  dirty_ = false;
  n_ = 0;
  d_ = LogStoreDiagnostics{};
  sector_count_ = dev_.sector_count();
  const uint32_t pref = dev_.preferred_write_sectors();
  batch_ = pref < 1u ? 1u : (pref < buf_sectors_ ? pref : buf_sectors_);
  d_.batch_sectors = batch_;
  if (sector_count_ < 2u) {
    return Status::kUnsupported;
  }
  LogExtent ext{};
  const Status st = scan_log(dev_, buf_, &ext);
  if (!ok(st)) {
    d_.io_errors++;
    return st;
  }
  d_.next_seq = ext.empty ? 0u : ext.last_seq + 1u;
  d_.boot_id = ext.empty ? 1u : ext.last_boot_id + 1u;
  if (d_.boot_id == 0u) {
    d_.boot_id = 1u;
  }
  first_seq_ = d_.next_seq;
  mounted_ = true;
  return Status::kOk;
}

void LogStore::open_sector() noexcept {
  RVP_ASSERT(n_ < buf_sectors_);
  const uint64_t seq = d_.next_seq++;
  if (n_ == 0u) {
    first_seq_ = seq;
  }
  RVP_ASSERT(first_seq_ + n_ == seq);
  uint8_t* s = sector_ptr(n_);
  format_sector(s, SectorHeader{seq, d_.boot_id});
  ++n_;
  used_ = kHeaderBytes;
  crc_ = crc32_update(kCrc32Init, s, kHeaderBytes);
  records_ = 0;
  uncommitted_ = false;
  open_ = true;
  dirty_ = true;
}

void LogStore::add_commit() noexcept {
  RVP_ASSERT(open_ && used_ + kCommitBytes <= kSectorBytes);
  uint8_t* c = sector_ptr(n_ - 1u) + used_;
  c[0] = kCommitTag;
  put_u16(c + 1, records_);
  crc_ = crc32_update(crc_, c, 3);
  put_u32(c + 3, crc32_final(crc_));
  crc_ = crc32_update(crc_, c + 3, 4);
  used_ += kCommitBytes;
  uncommitted_ = false;
  dirty_ = true;
}

Status LogStore::write_run(uint64_t first_seq, const uint8_t* src, uint32_t count) noexcept {
  uint32_t pos = static_cast<uint32_t>(first_seq % sector_count_);
  while (count > 0u) {
    const uint32_t room = sector_count_ - pos;
    const uint32_t n = count < room ? count : room;
    d_.device_writes++;
    const Status st = dev_.write(pos, src, n);
    if (!ok(st)) {
      d_.io_errors++;
      return st;
    }
    d_.sectors_written += n;
    src += n * kSectorBytes;
    count -= n;
    pos = 0;  // wrapped (overwrite policy only; stop never passes the end)
  }
  return Status::kOk;
}

Status LogStore::write_buffer() noexcept {
  if (n_ == 0u) {
    dirty_ = false;
    return Status::kOk;
  }
  const Status st = write_run(first_seq_, buf_, n_);
  if (!ok(st)) {
    return st;
  }
  if (open_) {
    // Keep the partly filled sector: later records are appended to it and it is rewritten.
    if (n_ > 1u) {
      std::memmove(buf_, sector_ptr(n_ - 1u), kSectorBytes);
      first_seq_ += n_ - 1u;
      n_ = 1;
    }
  } else {
    n_ = 0;
    first_seq_ = d_.next_seq;
  }
  dirty_ = false;
  return Status::kOk;
}

Status LogStore::append(const uint8_t* data, uint32_t len) noexcept {
  if (!mounted_ || data == nullptr || len == 0u || len > kMaxRecordBytes) {
    return Status::kInvalidArgument;
  }
  const uint32_t need = record_item_bytes(len);
  if (open_ && used_ + need + kCommitBytes > kSectorBytes) {
    if (uncommitted_) {
      add_commit();
    }
    open_ = false;
  }
  if (!open_) {
    if (n_ >= batch_) {
      const Status st = write_buffer();
      if (!ok(st)) {
        return st;
      }
    }
    if (cfg_.full_policy == FullPolicy::kStop && d_.next_seq >= sector_count_) {
      d_.records_refused++;
      return Status::kNoSpace;
    }
    open_sector();
  }
  uint8_t* p = sector_ptr(n_ - 1u) + used_;
  uint32_t vb = 1;
  if (len < 128u) {
    p[0] = static_cast<uint8_t>(len);
  } else {
    p[0] = static_cast<uint8_t>(0x80u | (len & 0x7Fu));
    p[1] = static_cast<uint8_t>(len >> 7);
    vb = 2;
  }
  std::memcpy(p + vb, data, len);
  crc_ = crc32_update(crc_, p, need);
  used_ += need;
  ++records_;
  uncommitted_ = true;
  dirty_ = true;
  d_.records_appended++;
  return Status::kOk;
}

Status LogStore::sync() noexcept {
  if (!mounted_) {
    return Status::kInvalidArgument;
  }
  if (open_ && uncommitted_) {
    add_commit();
  }
  if (open_ && cfg_.seal_on_sync) {
    open_ = false;
  }
  if (dirty_) {
    const Status st = write_buffer();
    if (!ok(st)) {
      return st;
    }
  }
  const Status st = dev_.sync();
  if (!ok(st)) {
    d_.io_errors++;
    return st;
  }
  d_.syncs++;
  d_.records_committed = d_.records_appended;
  return Status::kOk;
}

LogStoreDiagnostics LogStore::diagnostics() const noexcept { return d_; }

}  // namespace rvp::storage
