// rvplayer offload: pull a vehicle's log over CAN (storage/OFFLOAD.md), or stand in for a vehicle.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "host_tools/cli/command.hpp"
#include "host_tools/offload/offload_client.hpp"
#include "platform/linux/offload_task.hpp"
#include "platform/linux/socketcan_port.hpp"
#include "storage/offload_protocol.hpp"

namespace rvp::cli {
namespace {

namespace so = rvp::storage::offload;
namespace lx = rvp::platform::linux_os;

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

void offload_help(std::ostream& out) {
  out << "usage: rvplayer offload pull --iface IF --out FILE [--node N] [--burst N] [--fresh] [--quiet]\n"
         "       rvplayer offload serve MEDIUM --iface IF [--node N] [--idle-exit S]\n\n"
         "Copies a vehicle's log medium over a classic CAN bus (SocketCAN; protocol: storage/OFFLOAD.md).\n"
         "  pull   asks the vehicle on IF (node N, 0..15, default 0) for its log sectors and writes\n"
         "         them to FILE, the card's image, readable by `rvplayer log dump FILE`. Resumable: if\n"
         "         FILE holds sectors of an earlier, interrupted pull of the same vehicle, they are\n"
         "         verified against the vehicle's card and the pull continues after them; if they are\n"
         "         not a prefix of this card (another vehicle's or another log's image) the pull fails\n"
         "         and FILE is left untouched (--fresh overwrites FILE and starts over). Every sector is CRC-checked, and at the end the CRC-32 of the whole\n"
         "         image must equal the vehicle's, computed from its card. --burst: sectors per request\n"
         "         (1..32, default 16). Progress on stderr unless --quiet.\n"
         "  serve  stands in for a vehicle: serves MEDIUM (an onboard.rvlog or card image) on IF as\n"
         "         node N until Ctrl-C, or S seconds without a request (--idle-exit). The Linux\n"
         "         vehicle itself runs the same code as `offload_server_linux MEDIUM IF [N]`.\n\n"
         "Set a real interface up first, e.g. `ip link set can0 up type can bitrate 1000000\n"
         "restart-ms 100` (restart-ms lets the controller recover from bus-off on its own); a\n"
         "virtual one with `ip link add vcan0 type vcan && ip link set vcan0 up`.\n\n"
         "exit status: 0 pulled and verified (serve: stopped cleanly), 1 failure (the message says\n"
         "what; a partial FILE is kept for resuming), 2 usage error\n\n"
         "examples:\n"
         "  rvplayer offload pull --iface can0 --out flight.rvlog && rvplayer log stats flight.rvlog\n"
         "  rvplayer offload serve out/mot/onboard.rvlog --iface vcan0 --idle-exit 30\n";
}

struct Args {
  std::string sub, iface, out, medium;
  uint8_t node = 0;
  uint8_t burst = 16;
  bool fresh = false, quiet = false;
  uint32_t idle_exit_s = 0;
};

Args parse(const std::vector<std::string>& args) {
  if (args.empty()) throw UsageError{"missing subcommand (pull, serve)"};
  Args a;
  a.sub = args[0];
  if (a.sub != "pull" && a.sub != "serve") throw UsageError{"unknown subcommand '" + a.sub + "' (pull, serve)"};
  for (size_t i = 1; i < args.size(); ++i) {
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError{args[i] + " needs a value"};
      return args[++i];
    };
    const std::string& o = args[i];
    if (o == "--iface") a.iface = value();
    else if (o == "--out" && a.sub == "pull") a.out = value();
    else if (o == "--node") {
      const int n = parse_int(o, value());
      if (n > so::kMaxNode) throw UsageError{"--node must be 0..15"};
      a.node = static_cast<uint8_t>(n);
    } else if (o == "--burst" && a.sub == "pull") {
      const int n = parse_int(o, value());
      if (n < 1 || n > so::kMaxBurstSectors) throw UsageError{"--burst must be 1..32"};
      a.burst = static_cast<uint8_t>(n);
    } else if (o == "--fresh" && a.sub == "pull") a.fresh = true;
    else if (o == "--quiet" && a.sub == "pull") a.quiet = true;
    else if (o == "--idle-exit" && a.sub == "serve") a.idle_exit_s = static_cast<uint32_t>(parse_int(o, value()));
    else if (!o.empty() && o[0] == '-') throw UsageError{"unknown option '" + o + "' for offload " + a.sub};
    else if (a.sub == "serve" && a.medium.empty()) a.medium = o;
    else throw UsageError{"unexpected argument '" + o + "'"};
  }
  if (a.iface.empty()) throw UsageError{"missing --iface (a SocketCAN interface, e.g. can0 or vcan0)"};
  if (a.sub == "pull" && a.out.empty()) throw UsageError{"missing --out FILE"};
  if (a.sub == "serve" && a.medium.empty()) throw UsageError{"missing MEDIUM (the log file to serve)"};
  return a;
}

void print_progress(const rvp::offload::OffloadClient& c, double elapsed_s, bool final_line) {
  const auto& p = c.progress();
  const double pct = p.total_sectors ? 100.0 * p.have_sectors / p.total_sectors : 0.0;
  const double kbps = elapsed_s > 0 ? (p.have_sectors - p.resumed_from) * 0.512 / elapsed_s : 0.0;
  std::fprintf(stderr, "\roffload: %u/%u sectors (%5.1f %%) %7.1f KB/s, %u retries, %s   %s", p.have_sectors,
               p.total_sectors, pct, kbps, p.retries, rvp::offload::to_string(c.phase()), final_line ? "\n" : "");
}

int pull(const Args& a) {
  const lx::CanFilter filters[2] = {{so::kReplyIdBase + a.node, 0x7FF, false}, {so::kDataIdBase + a.node, 0x7FF, false}};
  lx::SocketCanPort port;
  const Status s = port.open(a.iface.c_str(), filters, 2);
  if (!ok(s)) {
    std::cerr << "rvplayer offload pull: cannot open CAN interface '" << a.iface << "': " << rvp::to_string(s)
              << (s == Status::kUnsupported ? " (this kernel has no SocketCAN: modprobe can_raw)" : "") << "\n";
    return kExitFailure;
  }
  rvp::offload::FileSectorSink sink(a.out, /*resume=*/!a.fresh);
  rvp::offload::OffloadClientConfig cfg;
  cfg.node = a.node;
  cfg.burst_sectors = a.burst;
  rvp::offload::OffloadClient client(&port, &sink, cfg);
  std::signal(SIGINT, on_signal);
  const auto t0 = std::chrono::steady_clock::now();
  auto last_print = t0;
  auto now_us = [&] {
    return static_cast<uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - t0).count());
  };
  while (!client.done() && g_stop == 0) {
    client.poll(now_us());
    if (!client.done()) (void)port.wait_readable(2000);
    const auto t = std::chrono::steady_clock::now();
    if (!a.quiet && t - last_print > std::chrono::milliseconds(250)) {
      print_progress(client, std::chrono::duration<double>(t - t0).count(), false);
      last_print = t;
    }
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.quiet) print_progress(client, elapsed, true);
  const auto& p = client.progress();
  if (client.phase() != rvp::offload::OffloadClient::Phase::kDone) {
    std::cerr << "rvplayer offload pull: " << (g_stop != 0 ? std::string("interrupted") : client.error()) << "\n";
    if (!p.prefix_rejected) {
      std::cerr << "  " << a.out << " keeps " << p.have_sectors << " verified sectors; run the same command again to"
                << " resume\n";
    }
    return kExitFailure;
  }
  std::printf("pulled %u sectors (%.1f KiB) into %s in %.2f s%s; verified: CRC-32 equals the vehicle's medium;"
              " %u retries, %u sectors re-asked, %llu frames received (%llu ignored)\n",
              p.total_sectors, p.total_sectors * 0.5, a.out.c_str(), elapsed,
              p.resumed_from ? (", resumed after " + std::to_string(p.resumed_from) + " sectors").c_str() : "",
              p.retries, p.sectors_failed, static_cast<unsigned long long>(p.frames_received),
              static_cast<unsigned long long>(p.frames_ignored));
  return kExitOk;
}

int serve(const Args& a) {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  lx::OffloadServeOptions o;
  o.medium_path = a.medium.c_str();
  o.ifname = a.iface.c_str();
  o.node = a.node;
  o.idle_exit_ms = a.idle_exit_s * 1000;
  o.stop = &g_stop;
  const lx::OffloadServeResult r = lx::serve_offload(o);
  if (!ok(r.status)) {
    std::cerr << "rvplayer offload serve: " << r.failed_step << ": " << rvp::to_string(r.status) << " (medium "
              << a.medium << ", interface " << a.iface << ")\n";
    return kExitFailure;
  }
  std::printf("served %u sectors of %s on %s node %u: %u requests, %u sectors and %u frames sent, %u sends"
              " refused, %u read errors\n",
              r.sectors, a.medium.c_str(), a.iface.c_str(), a.node, r.stats.requests, r.stats.sectors_sent,
              r.stats.frames_sent, r.stats.send_refused, r.stats.read_errors);
  return kExitOk;
}

int offload_run(const std::vector<std::string>& args) {
  const Args a = parse(args);
  return a.sub == "pull" ? pull(a) : serve(a);
}

}  // namespace

const Command& offload_command() {
  static const Command c{"offload", "pull a vehicle's log over CAN (SocketCAN), resumable and verified; or serve one",
                         offload_help, offload_run};
  return c;
}

}  // namespace rvp::cli
