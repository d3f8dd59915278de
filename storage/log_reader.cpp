#include "storage/log_reader.hpp"

namespace rvp::storage {

Status LogReader::open() noexcept {
  opened_ = false;
  d_ = LogReaderDiagnostics{};
  const Status st = scan_log(dev_, sector_, &d_.extent);
  if (!ok(st)) {
    return st;
  }
  next_seq_ = d_.extent.first_seq;
  pending_cut_ = false;
  offset_ = 0;
  end_ = 0;
  opened_ = true;
  return Status::kOk;
}

Status LogReader::next(RecordView* out) noexcept {
  if (!opened_) {
    return Status::kInvalidArgument;
  }
  const uint32_t count = dev_.sector_count();
  for (;;) {
    while (offset_ < end_) {
      uint32_t data_off = 0;
      uint32_t len = 0;
      offset_ = next_item(sector_, offset_, &data_off, &len);
      if (len != 0u) {
        *out = RecordView{sector_ + data_off, len, header_.seq, header_.boot_id};
        d_.records++;
        return Status::kOk;
      }
    }
    if (d_.extent.empty || next_seq_ > d_.extent.last_seq) {
      return Status::kNotFound;
    }
    const uint64_t seq = next_seq_++;
    const Status st = dev_.read(static_cast<uint32_t>(seq % count), sector_, 1);
    if (!ok(st)) {
      return st;
    }
    d_.sectors_read++;
    const SectorInfo info = parse_sector(sector_);
    if (!info.header_valid || info.header.seq != seq) {
      d_.sectors_skipped++;
      offset_ = end_ = 0;
      continue;
    }
    // A cut sector followed by more of its own boot was not cut by a power loss (the writer
    // continues in a new sector only after a mount, with a new boot id): its lost tail is damage.
    if (pending_cut_ && info.header.boot_id == header_.boot_id) {
      d_.cut_elsewhere++;
    }
    pending_cut_ = !info.tail_clean;
    if (pending_cut_) {
      d_.sectors_cut++;
    }
    header_ = info.header;
    offset_ = kHeaderBytes;
    end_ = info.committed_end;
  }
}

}  // namespace rvp::storage
