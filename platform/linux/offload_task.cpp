// serve_offload (see offload_task.hpp).
#include "platform/linux/offload_task.hpp"

#include <sys/stat.h>

#include "platform/linux/file_block_device.hpp"
#include "platform/linux/monotonic_clock.hpp"
#include "platform/linux/socketcan_port.hpp"
#include "storage/offload_protocol.hpp"

namespace rvp::platform::linux_os {

OffloadServeResult serve_offload(const OffloadServeOptions& o) noexcept {
  OffloadServeResult r;
  struct stat st {};
  if (o.medium_path == nullptr || ::stat(o.medium_path, &st) != 0) {
    r.status = Status::kNotFound;
    r.failed_step = "the log medium does not exist";
    return r;
  }
  r.sectors = static_cast<uint32_t>(static_cast<uint64_t>(st.st_size) / storage::offload::kSectorBytes);
  FileBlockDevice medium;
  if (!ok(r.status = medium.open(o.medium_path, r.sectors))) {
    r.failed_step = "cannot open the log medium";
    return r;
  }
  // Only our requests reach the socket: the rest of the bus is not our business.
  const CanFilter filter{storage::offload::kRequestIdBase + o.node, 0x7FF, false};
  SocketCanPort port;
  if (!ok(r.status = port.open(o.ifname, &filter, 1))) {
    r.failed_step = "cannot open the CAN interface";
    return r;
  }
  storage::offload::OffloadServer server(&medium, &port, o.node, r.sectors);
  MonotonicClock clock;
  uint64_t last_request_us = clock.now_us();
  uint32_t requests = 0;
  while (o.stop == nullptr || *o.stop == 0) {
    const bool worked = server.poll();
    if (server.stats().requests != requests) {
      requests = server.stats().requests;
      last_request_us = clock.now_us();
    }
    if (worked) continue;
    if (server.busy()) {
      sleep_until_us(clock.now_us() + 200);  // the transmit queue is full (or bus-off): let the controller drain it
    } else {
      (void)port.wait_readable(10000);
      if (o.idle_exit_ms != 0 && clock.now_us() - last_request_us > o.idle_exit_ms * 1000ull) break;
    }
  }
  r.stats = server.stats();
  return r;
}

}  // namespace rvp::platform::linux_os
