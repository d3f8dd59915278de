// offload_server_linux MEDIUM IFACE [NODE] [IDLE_S] — the Linux vehicle's log offload task as a
// program (offload_task.hpp): serves MEDIUM (the log file or card partition) on CAN interface
// IFACE as node NODE (0..15, default 0) until SIGINT/SIGTERM, or IDLE_S seconds without a request.
// Exit 0 after a clean stop, 1 when the medium or the interface cannot be opened, 2 on bad usage.
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "platform/linux/offload_task.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) { g_stop = 1; }

bool parse_uint(const char* s, unsigned long max, unsigned long* out) {
  char* end = nullptr;
  *out = std::strtoul(s, &end, 10);
  return end != s && *end == '\0' && *out <= max;
}

}  // namespace

int main(int argc, char** argv) {
  unsigned long node = 0, idle_s = 0;
  if (argc < 3 || argc > 5 || (argc > 3 && !parse_uint(argv[3], 15, &node)) ||
      (argc > 4 && !parse_uint(argv[4], 86400, &idle_s))) {
    std::fprintf(stderr, "usage: offload_server_linux MEDIUM IFACE [NODE 0..15] [IDLE_S]\n");
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  rvp::platform::linux_os::OffloadServeOptions o;
  o.medium_path = argv[1];
  o.ifname = argv[2];
  o.node = static_cast<uint8_t>(node);
  o.idle_exit_ms = static_cast<uint32_t>(idle_s * 1000);
  o.stop = &g_stop;
  const auto r = rvp::platform::linux_os::serve_offload(o);
  if (!rvp::ok(r.status)) {
    std::fprintf(stderr, "offload_server_linux: %s: %s (medium %s, interface %s)\n", r.failed_step,
                 rvp::to_string(r.status), argv[1], argv[2]);
    return 1;
  }
  std::printf("offload_server_linux: served %u sectors: %u requests, %u sectors and %u frames sent, %u sends refused, %u read errors\n",
              r.sectors, r.stats.requests, r.stats.sectors_sent, r.stats.frames_sent, r.stats.send_refused,
              r.stats.read_errors);
  return 0;
}
