// OffloadServer implementation (see offload_server.hpp, OFFLOAD.md).
#include "storage/offload_server.hpp"

#include "storage/crc32.hpp"

namespace rvp::storage::offload {

OffloadServer::OffloadServer(hal::BlockDevice* medium, hal::CanPort* port, uint8_t node,
                             uint32_t sector_count) noexcept
    : medium_(medium), port_(port), node_(node), sector_count_(sector_count) {
  if (sector_count_ > medium_->sector_count()) sector_count_ = medium_->sector_count();
}

bool OffloadServer::poll() noexcept {
  bool worked = take_requests();
  if (job_ == Job::kDigest && !pending_valid_) worked = digest_step() || worked;
  for (uint32_t sent = 0; sent < kFramesPerPoll; ++sent) {
    if (!pending_valid_ && !next_frame(&pending_)) break;
    pending_valid_ = true;
    const Status s = port_->send(pending_);
    if (s != Status::kOk) {
      // Queue full or bus-off: offer the same frame again next poll. kInvalidArgument cannot
      // happen for our own frames; drop it rather than retry forever.
      if (s == Status::kInvalidArgument) pending_valid_ = false;
      ++stats_.send_refused;
      break;
    }
    pending_valid_ = false;
    ++stats_.frames_sent;
    worked = true;
  }
  return worked;
}

bool OffloadServer::take_requests() noexcept {
  bool any = false;
  hal::CanFrame f;
  while (port_->receive(&f)) {
    any = true;
    Request r;
    if (decode_request(f, node_, &r)) start(r);
  }
  return any;
}

void OffloadServer::start(const Request& r) noexcept {
  ++stats_.requests;
  pending_valid_ = false;  // whatever was queued answered an older request
  job_ = Job::kIdle;
  request_tag_ = r.tag;
  tag_ = r.tag;
  if (r.op == Op::kInfo) {
    pending_ = encode_info_reply(node_, r.tag, sector_count_);
    pending_valid_ = true;
  } else if (r.op == Op::kRead) {
    if (r.first_sector >= sector_count_ || r.count > sector_count_ - r.first_sector) {
      fail(Op::kRead, Status::kInvalidArgument);
      return;
    }
    job_ = Job::kRead;
    sector_ = r.first_sector;
    remaining_ = r.count;
    frame_ = r.first_frame;
    loaded_ = false;
  } else if (r.op == Op::kDigest) {
    if (r.digest_sectors > sector_count_) {
      fail(Op::kDigest, Status::kInvalidArgument);
      return;
    }
    job_ = Job::kDigest;
    sector_ = 0;
    remaining_ = r.digest_sectors;
    crc_state_ = kCrc32Init;
  }
}

void OffloadServer::fail(Op op, Status s) noexcept {
  job_ = Job::kIdle;
  // The request's tag (OFFLOAD.md §4), not tag_: a READ burst has advanced that to the failing
  // sector's data tag, which the host does not match against the request it is waiting on.
  pending_ = encode_error(node_, request_tag_, op, s);
  pending_valid_ = true;
}

bool OffloadServer::load_sector() noexcept {
  if (!ok(medium_->read(sector_, buf_, 1))) {
    ++stats_.read_errors;
    fail(Op::kRead, Status::kIoError);
    return false;
  }
  crc_state_ = crc32(buf_, kSectorBytes);
  loaded_ = true;
  return true;
}

// The next frame of a READ burst, or false when there is none (idle, done, or failed: then the
// ERROR reply is already pending).
bool OffloadServer::next_frame(hal::CanFrame* out) noexcept {
  if (job_ != Job::kRead) return false;
  if (!loaded_ && !load_sector()) return false;
  if (frame_ < kDataFramesPerSector) {
    *out = encode_data(node_, tag_, frame_++, buf_);
    return true;
  }
  *out = encode_trailer(node_, tag_, sector_, crc_state_);
  ++stats_.sectors_sent;
  ++sector_;
  ++tag_;
  frame_ = 0;
  loaded_ = false;
  if (--remaining_ == 0) job_ = Job::kIdle;
  return true;
}

bool OffloadServer::digest_step() noexcept {
  for (uint32_t i = 0; i < kDigestSectorsPerPoll && remaining_ > 0; ++i, ++sector_, --remaining_) {
    if (!ok(medium_->read(sector_, buf_, 1))) {
      ++stats_.read_errors;
      fail(Op::kDigest, Status::kIoError);
      return true;
    }
    crc_state_ = crc32_update(crc_state_, buf_, kSectorBytes);
  }
  if (remaining_ == 0) {
    job_ = Job::kIdle;
    pending_ = encode_digest_reply(node_, request_tag_, crc32_final(crc_state_));
    pending_valid_ = true;
  }
  return true;
}

}  // namespace rvp::storage::offload
