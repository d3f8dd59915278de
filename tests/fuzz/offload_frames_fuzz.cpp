// libFuzzer target: CAN offload frames from a hostile bus, into both ends. The input is a list of
// 14-byte frames (id u32 LE, flags: bit 0 extended, bits 4-7 len, 8 data bytes, a time step in ms)
// fed to an OffloadClient (host) and an OffloadServer (vehicle, over a small RAM medium). Neither
// may crash, hang or touch memory out of bounds, and the client's bookkeeping must stay
// consistent: what it says it holds is what its sink holds, never more than the vehicle offered.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <vector>

#include "host_tools/offload/offload_client.hpp"
#include "storage/offload_server.hpp"
#include "storage/ram_block_device.hpp"

namespace {

class FeedPort final : public rvp::hal::CanPort {
 public:
  rvp::Status send(const rvp::hal::CanFrame&) noexcept override { return rvp::Status::kOk; }
  bool receive(rvp::hal::CanFrame* out) noexcept override {
    if (in.empty()) return false;
    *out = in.front();
    in.pop_front();
    return true;
  }
  rvp::hal::CanBusState state() const noexcept override { return rvp::hal::CanBusState::kActive; }
  std::deque<rvp::hal::CanFrame> in;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > (1u << 16)) return 0;
  FeedPort host_port, vehicle_port;
  rvp::offload::MemorySectorSink sink;
  rvp::offload::OffloadClientConfig cfg;
  cfg.max_retries = 1000000;
  rvp::offload::OffloadClient client(&host_port, &sink, cfg);
  std::vector<uint8_t> image(8 * 512, 0xA5);
  rvp::storage::RamBlockDevice medium(image.data(), 8);
  rvp::storage::offload::OffloadServer server(&medium, &vehicle_port, 0, 8);
  uint64_t now_us = 0;
  for (size_t off = 0; off + 14 <= size; off += 14) {
    const uint8_t* p = data + off;
    rvp::hal::CanFrame f;
    f.id = static_cast<uint32_t>(p[0] | p[1] << 8 | p[2] << 16 | static_cast<uint32_t>(p[3]) << 24) & 0x1FFFFFFFu;
    f.extended = (p[4] & 1u) != 0;
    f.len = static_cast<uint8_t>((p[4] >> 4) > 8 ? 8 : (p[4] >> 4));
    for (int i = 0; i < 8; ++i) f.data[i] = p[5 + i];
    host_port.in.push_back(f);
    vehicle_port.in.push_back(f);
    now_us += static_cast<uint64_t>(p[13]) * 1000u;
    client.poll(now_us);
    for (int i = 0; i < 4; ++i) server.poll();
    const auto& pr = client.progress();
    if (sink.sectors() != pr.have_sectors) std::abort();
    if (pr.total_sectors != 0 && pr.have_sectors > pr.total_sectors) std::abort();
  }
  return 0;
}
