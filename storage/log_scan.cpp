#include "storage/log_scan.hpp"

#include "storage/sector_format.hpp"

namespace rvp::storage {

Status scan_log(hal::BlockDevice& dev, uint8_t* sector_buf, LogExtent* out) noexcept {
  *out = LogExtent{true, 0, 0, 0, 0};
  const uint32_t count = dev.sector_count();
  for (uint32_t p = 0; p < count; ++p) {
    const Status st = dev.read(p, sector_buf, 1);
    if (!ok(st)) {
      return st;
    }
    SectorHeader h{};
    if (!parse_header(sector_buf, &h) || h.seq % count != p) {
      continue;
    }
    out->valid_sectors++;
    if (out->empty || h.seq > out->last_seq) {
      out->empty = false;
      out->last_seq = h.seq;
      out->last_boot_id = h.boot_id;
    }
  }
  if (!out->empty) {
    out->first_seq = out->last_seq + 1u > count ? out->last_seq + 1u - count : 0u;
  }
  return Status::kOk;
}

}  // namespace rvp::storage
