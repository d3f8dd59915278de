// OffloadClient implementation (see offload_client.hpp, storage/OFFLOAD.md).
#include "host_tools/offload/offload_client.hpp"

#include <algorithm>

#include "storage/crc32.hpp"

namespace rvp::offload {
namespace so = rvp::storage::offload;
using rvp::storage::crc32;
using rvp::storage::crc32_final;
using rvp::storage::crc32_update;
using rvp::storage::kCrc32Init;

namespace {

// Frames taken per poll: bounds one poll even when a bus floods us.
constexpr int kMaxFramesPerPoll = 4096;

template <typename Buffer>
uint8_t first_missing_frame(const Buffer& b) {
  uint32_t i = 0;
  while (i < so::kDataFramesPerSector && b.got.test(i)) ++i;
  return static_cast<uint8_t>(i);
}

const char* op_name(so::Op op) {
  switch (op) {
    case so::Op::kInfo: return "INFO";
    case so::Op::kRead: return "READ";
    case so::Op::kDigest: return "DIGEST";
    case so::Op::kInfoReply:
    case so::Op::kDigestReply:
    case so::Op::kError: break;
  }
  return "a request";
}

}  // namespace

const char* to_string(OffloadClient::Phase p) {
  switch (p) {
    case OffloadClient::Phase::kInfo: return "asking for the medium's size";
    case OffloadClient::Phase::kVerifyPrefix: return "verifying the sectors of an earlier run";
    case OffloadClient::Phase::kRead: return "reading sectors";
    case OffloadClient::Phase::kVerifyAll: return "verifying the whole image";
    case OffloadClient::Phase::kDone: return "done";
    case OffloadClient::Phase::kFailed: return "failed";
  }
  return "?";
}

OffloadClient::OffloadClient(hal::CanPort* port, SectorSink* sink, OffloadClientConfig config)
    : port_(port), sink_(sink), cfg_(config) {
  cfg_.burst_sectors = std::clamp<uint8_t>(cfg_.burst_sectors, 1, so::kMaxBurstSectors);
  cfg_.node = std::min<uint8_t>(cfg_.node, so::kMaxNode);
  progress_.burst_sectors = progress_.min_burst_sectors = cfg_.burst_sectors;
}

void OffloadClient::poll(uint64_t now_us) {
  if (done()) return;
  hal::CanFrame f;
  for (int i = 0; i < kMaxFramesPerPoll && !done() && port_->receive(&f); ++i) on_frame(f, now_us);
  if (done()) return;
  if (!requested_) {
    request(now_us);
  } else if (now_us >= deadline_us_) {
    if (phase_ == Phase::kRead) {  // silence inside a burst: its tail was lost
      keep_partial();
      shrink_burst();
    }
    retry(now_us);
  }
  send_pending();
}

void OffloadClient::request(uint64_t now_us) {
  tag_ = next_tag_;
  uint32_t tags = 1;
  uint64_t timeout = cfg_.reply_timeout_us;
  const uint32_t have = progress_.have_sectors;
  switch (phase_) {
    case Phase::kInfo: pending_ = so::encode_info_request(cfg_.node, tag_); break;
    case Phase::kVerifyPrefix:
      pending_ = so::encode_digest_request(cfg_.node, tag_, have);
      timeout += have * cfg_.digest_us_per_sector;
      break;
    case Phase::kVerifyAll:
      pending_ = so::encode_digest_request(cfg_.node, tag_, progress_.total_sectors);
      timeout += progress_.total_sectors * cfg_.digest_us_per_sector;
      break;
    case Phase::kRead:
      burst_first_ = have;
      burst_count_ = std::min<uint32_t>(progress_.burst_sectors, progress_.total_sectors - have);
      burst_lost_ = false;
      burst_.assign(burst_count_, SectorBuffer{});
      if (partial_sector_ == have) burst_[0] = partial_;
      pending_ = so::encode_read_request(cfg_.node, tag_, burst_first_, static_cast<uint8_t>(burst_count_),
                                         first_missing_frame(burst_[0]));
      tags = burst_count_;
      timeout = cfg_.data_timeout_us;
      break;
    case Phase::kDone:
    case Phase::kFailed: return;
  }
  next_tag_ = static_cast<uint8_t>(next_tag_ + tags);
  pending_valid_ = true;
  requested_ = true;
  deadline_us_ = now_us + timeout;
}

void OffloadClient::send_pending() {
  if (!pending_valid_) return;
  const Status s = port_->send(pending_);
  if (s == Status::kOk) {
    pending_valid_ = false;
  } else if (s == Status::kInvalidArgument) {
    fail("the CAN port refused a request frame (invalid argument)");
  }
  // kNoSpace / kIoError (bus-off): offered again next poll; the request's deadline keeps running.
}

void OffloadClient::keep_partial() {
  const uint32_t have = progress_.have_sectors;
  if (phase_ != Phase::kRead || have < burst_first_ || have >= burst_first_ + burst_count_) return;
  partial_ = burst_[have - burst_first_];
  partial_sector_ = have;
}

// Frames were lost: most likely our receive buffer overflowed. Ask for less at a time.
void OffloadClient::shrink_burst() {
  burst_lost_ = true;
  clean_bursts_ = 0;
  progress_.burst_sectors = std::max<uint32_t>(1, progress_.burst_sectors / 2);
  progress_.min_burst_sectors = std::min(progress_.min_burst_sectors, progress_.burst_sectors);
}

void OffloadClient::retry(uint64_t now_us) {
  ++progress_.retries;
  if (++retries_in_a_row_ > cfg_.max_retries) {
    fail(std::string("no answer from the vehicle (node ") + std::to_string(cfg_.node) + ") while " +
         to_string(phase_) + ", after " + std::to_string(cfg_.max_retries) + " retries");
    return;
  }
  request(now_us);
}

void OffloadClient::fail(const std::string& why) {
  phase_ = Phase::kFailed;
  error_ = why;
  pending_valid_ = false;
}

void OffloadClient::on_frame(const hal::CanFrame& f, uint64_t now_us) {
  if (done()) return;
  ++progress_.frames_received;
  so::Reply r;
  so::DataFrame d;
  if (so::decode_reply(f, cfg_.node, &r)) {
    on_reply(r);
  } else if (so::decode_data(f, cfg_.node, &d)) {
    on_data(d, now_us);
  } else {
    ++progress_.frames_ignored;
  }
}

void OffloadClient::on_reply(const so::Reply& r) {
  if (!requested_ || r.tag != tag_) {
    ++progress_.frames_ignored;  // an answer to a request we gave up on
    return;
  }
  if (r.op == so::Op::kError) {
    fail(std::string("the vehicle refused ") + op_name(r.failed_op) + ": " + rvp::to_string(r.status));
  } else if (r.op == so::Op::kInfoReply && phase_ == Phase::kInfo) {
    on_info(r);
  } else if (r.op == so::Op::kDigestReply && (phase_ == Phase::kVerifyPrefix || phase_ == Phase::kVerifyAll)) {
    on_digest(r);
  } else {
    ++progress_.frames_ignored;
  }
}

void OffloadClient::on_info(const so::Reply& r) {
  if (r.version != so::kProtocolVersion) {
    fail("the vehicle speaks offload protocol version " + std::to_string(r.version) + ", this client version " +
         std::to_string(so::kProtocolVersion));
    return;
  }
  progress_.total_sectors = r.sector_count;
  const uint32_t have = sink_->sectors();
  if (have > r.sector_count) {  // more than the vehicle has: not a prefix of this medium
    reject_prefix(have, "the vehicle's medium has only " + std::to_string(r.sector_count));
    return;
  }
  progress_.have_sectors = have;
  crc_state_ = kCrc32Init;
  requested_ = false;
  retries_in_a_row_ = 0;
  if (have > 0) {
    phase_ = Phase::kVerifyPrefix;
  } else {
    phase_ = r.sector_count == 0 ? Phase::kVerifyAll : Phase::kRead;
  }
}

void OffloadClient::on_digest(const so::Reply& r) {
  requested_ = false;
  retries_in_a_row_ = 0;
  if (phase_ == Phase::kVerifyAll) {
    if (crc32_final(crc_state_) == r.crc) {
      sink_->flush();
      phase_ = Phase::kDone;
    } else {
      fail("the pulled image does not match the vehicle's medium (CRC-32 of all " +
           std::to_string(progress_.total_sectors) +
           " sectors differs): the log changed during the pull; offload a disarmed vehicle and pull again");
    }
    return;
  }
  const uint32_t have = progress_.have_sectors;
  const uint32_t local = local_crc_state(have);
  if (crc32_final(local) == r.crc) {
    crc_state_ = local;
    progress_.resumed_from = have;
  } else {
    reject_prefix(have, "their CRC-32 differs from the vehicle's first " + std::to_string(have));
    return;
  }
  phase_ = progress_.have_sectors == progress_.total_sectors ? Phase::kVerifyAll : Phase::kRead;
}

void OffloadClient::reject_prefix(uint32_t have, const std::string& why) {
  // The sectors already held are not an earlier pull of this medium: another vehicle's image,
  // another card, a different log. In a forensics tool that file may be the only copy of some
  // evidence, so it is left untouched; the user chooses another file or --fresh to overwrite.
  progress_.prefix_rejected = true;
  fail("the output already holds " + std::to_string(have) + " sectors that are not a prefix of this vehicle's medium (" +
       why + "); it is left untouched: pull into another file, or start over with --fresh to overwrite it");
}

uint32_t OffloadClient::local_crc_state(uint32_t sectors) const {
  uint32_t state = kCrc32Init;
  std::array<uint8_t, so::kSectorBytes> buf{};
  for (uint32_t i = 0; i < sectors; ++i) {
    sink_->read(i, buf.data());
    state = crc32_update(state, buf.data(), buf.size());
  }
  return state;
}

void OffloadClient::on_data(const so::DataFrame& d, uint64_t now_us) {
  const uint32_t k = static_cast<uint8_t>(d.tag - tag_);
  if (phase_ != Phase::kRead || !requested_ || k >= burst_count_) {
    ++progress_.frames_ignored;  // stale: a burst we abandoned, or nothing outstanding
    return;
  }
  const uint32_t cursor = progress_.have_sectors - burst_first_;
  if (k < cursor) {
    ++progress_.frames_ignored;  // a sector already kept
    return;
  }
  if (k > cursor) {  // the next sector began before ours completed: ours lost frames
    sector_failed(now_us, /*keep_frames=*/true);
    return;
  }
  deadline_us_ = now_us + cfg_.data_timeout_us;
  SectorBuffer& b = burst_[k];
  if (d.index != so::kTrailerIndex) {
    if (!b.got.test(d.index)) retries_in_a_row_ = 0;  // new bytes: progress
    std::copy_n(d.bytes, so::data_bytes_in_frame(d.index), b.bytes.begin() + so::kDataBytesPerFrame * d.index);
    b.got.set(d.index);
    return;
  }
  if (!b.got.all()) {
    sector_failed(now_us, /*keep_frames=*/true);
  } else if (crc32(b.bytes.data(), b.bytes.size()) != d.crc ||
             d.sector_low != static_cast<uint16_t>(burst_first_ + k)) {
    sector_failed(now_us, /*keep_frames=*/false);
  } else {
    keep_sector(b);
  }
}

void OffloadClient::keep_sector(const SectorBuffer& b) {
  sink_->append(b.bytes.data());
  crc_state_ = crc32_update(crc_state_, b.bytes.data(), b.bytes.size());
  ++progress_.have_sectors;
  retries_in_a_row_ = 0;
  if (++since_flush_ >= cfg_.flush_every_sectors) {
    sink_->flush();
    since_flush_ = 0;
  }
  if (progress_.have_sectors == burst_first_ + burst_count_) {
    requested_ = false;  // burst complete: the next poll asks for the next one
    if (!burst_lost_ && ++clean_bursts_ >= 4 && progress_.burst_sectors < cfg_.burst_sectors) {
      ++progress_.burst_sectors;
      clean_bursts_ = 0;
    }
    if (progress_.have_sectors == progress_.total_sectors) {
      sink_->flush();
      phase_ = Phase::kVerifyAll;
    }
  }
}

void OffloadClient::sector_failed(uint64_t now_us, bool keep_frames) {
  ++progress_.sectors_failed;
  if (keep_frames) {
    keep_partial();
    shrink_burst();
  } else {
    partial_sector_ = UINT32_MAX;
  }
  retry(now_us);
}

}  // namespace rvp::offload
