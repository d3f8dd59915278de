// OffloadClient: the host's end of the CAN log offload (storage/OFFLOAD.md). Pulls sectors
// [0, n) of a vehicle's log medium into a SectorSink, resumable and verified end to end:
//
//   INFO -> n. If the sink already holds k sectors (an interrupted run), DIGEST(k) must equal the
//   CRC-32 of those k sectors (and k <= n), else the pull fails and the sink is left untouched:
//   it holds another card's or another log's image, which may be evidence too. Then READ bursts from the first missing sector: a sector is kept only
//   when all 86 data frames arrived and their bytes match the trailer's CRC-32, and sectors are
//   kept strictly in order. A lost frame shows as an incomplete sector at its trailer (or as the
//   next sector's frames arriving first, or as silence): the client keeps the frames it has and
//   asks again from the first frame it lacks, with fresh tags so that frames of the abandoned
//   burst are ignored; so a bus that loses a frame in 20 still converges. A complete sector whose
//   CRC-32 does not match is asked for whole again. Finally DIGEST(n) must equal the CRC-32 of
//   everything pulled; only then is the pull done.
//
// Flow control: the vehicle sends a burst as fast as its bus takes it, and a host that reads
// slower (a loaded PC, a virtual vcan bus with no bit rate) loses what overflows its socket
// buffer. So the burst adapts: a sector that lost frames halves it (down to 1 sector, 87 frames,
// which any socket buffer holds), and every 4 bursts in a row without a loss add a sector, up to
// burst_sectors.
//
// Driven by poll(now_us) from one thread (time is the caller's, so tests run on simulated time).
// Limits: retries of one request without progress are bounded (config); a vehicle ERROR reply, an
// unknown protocol version, a sink that is not a prefix of the medium, or a final digest mismatch
// (the medium changed during the pull) fail the pull with a message. Host only.
#pragma once
#include <array>
#include <bitset>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_port.hpp"
#include "host_tools/offload/sector_sink.hpp"
#include "storage/offload_protocol.hpp"

namespace rvp::offload {

struct OffloadClientConfig {
  uint8_t node = 0;
  uint8_t burst_sectors = 16;             // 1..kMaxBurstSectors per READ
  uint64_t reply_timeout_us = 250000;     // INFO; DIGEST adds digest_us_per_sector per sector
  uint64_t digest_us_per_sector = 200;    // the vehicle reads the card to answer a DIGEST
  uint64_t data_timeout_us = 100000;      // silence inside a READ burst before asking again
  uint32_t max_retries = 50;              // requests in a row without progress before giving up
  uint32_t flush_every_sectors = 64;      // sink flushes (durable resume point)
};

struct OffloadProgress {
  uint32_t total_sectors = 0;     // from INFO (0 until known)
  uint32_t have_sectors = 0;      // in the sink, verified
  uint32_t resumed_from = 0;      // sectors kept from an earlier run (0: fresh start)
  bool prefix_rejected = false;   // the sink's sectors did not match the vehicle's: failed, sink untouched
  uint64_t frames_received = 0;
  uint64_t frames_ignored = 0;    // not ours, stale tags, malformed
  uint32_t sectors_failed = 0;    // sectors that arrived incomplete or with a wrong CRC
  uint32_t retries = 0;           // requests re-sent after a timeout or a failed sector
  uint32_t burst_sectors = 0;     // the adaptive burst now (flow control)
  uint32_t min_burst_sectors = 0; // the smallest it went down to
};

class OffloadClient {
 public:
  enum class Phase { kInfo, kVerifyPrefix, kRead, kVerifyAll, kDone, kFailed };

  OffloadClient(hal::CanPort* port, SectorSink* sink, OffloadClientConfig config = {});

  // Receives what arrived, handles timeouts and sends the next request. Call until done().
  void poll(uint64_t now_us);
  // Handles one received frame (poll() calls it; exposed for the fuzz target).
  void on_frame(const hal::CanFrame& f, uint64_t now_us);

  Phase phase() const { return phase_; }
  bool done() const { return phase_ == Phase::kDone || phase_ == Phase::kFailed; }
  const OffloadProgress& progress() const { return progress_; }
  const std::string& error() const { return error_; }

 private:
  struct SectorBuffer {
    std::array<uint8_t, storage::offload::kSectorBytes> bytes{};
    std::bitset<storage::offload::kDataFramesPerSector> got;
  };

  void request(uint64_t now_us);
  void send_pending();
  void on_reply(const storage::offload::Reply& r);
  void on_info(const storage::offload::Reply& r);
  void on_digest(const storage::offload::Reply& r);
  void reject_prefix(uint32_t have, const std::string& why);
  void on_data(const storage::offload::DataFrame& d, uint64_t now_us);
  void sector_failed(uint64_t now_us, bool keep_frames);
  void keep_sector(const SectorBuffer& b);
  void keep_partial();
  void shrink_burst();
  void retry(uint64_t now_us);
  void fail(const std::string& why);
  uint32_t local_crc_state(uint32_t sectors) const;

  hal::CanPort* port_;
  SectorSink* sink_;
  OffloadClientConfig cfg_;
  Phase phase_ = Phase::kInfo;
  OffloadProgress progress_;
  std::string error_;

  uint8_t next_tag_ = 1;
  uint8_t tag_ = 0;               // tag of the outstanding request (READ: of its first sector)
  bool requested_ = false;        // a request for the current phase went out (or is pending)
  hal::CanFrame pending_{};
  bool pending_valid_ = false;
  uint64_t deadline_us_ = 0;
  uint32_t retries_in_a_row_ = 0;

  uint32_t clean_bursts_ = 0;     // bursts in a row that lost nothing
  bool burst_lost_ = false;       // the outstanding burst lost frames
  uint32_t burst_first_ = 0;      // READ: first sector of the outstanding burst
  uint32_t burst_count_ = 0;
  std::vector<SectorBuffer> burst_;
  SectorBuffer partial_;          // frames of sector partial_sector_ kept across a retry
  uint32_t partial_sector_ = UINT32_MAX;
  uint32_t crc_state_ = 0;        // running CRC-32 of the sink's sectors [0, have)
  uint32_t since_flush_ = 0;
};

const char* to_string(OffloadClient::Phase p);

}  // namespace rvp::offload
