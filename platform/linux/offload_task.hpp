// serve_offload: the Linux vehicle's offload task — storage::offload::OffloadServer on a SocketCAN
// interface over the log medium (a file or block device), until stopped or idle. The Cortex-A7
// vehicle runs it as `offload_server_linux` once disarmed; `rvplayer offload serve` runs the same
// code on a host to stand in for a vehicle.
// Calling context: its own (low-priority) thread; blocks in the medium's reads and in waiting for
// requests. Stops when *stop becomes nonzero (e.g. from a SIGINT/SIGTERM handler) or after
// idle_exit_ms without a request (0: never).
#pragma once
#include <csignal>
#include <cstdint>

#include "hal/status.hpp"
#include "storage/offload_server.hpp"

namespace rvp::platform::linux_os {

struct OffloadServeOptions {
  const char* medium_path = nullptr;  // served sectors: [0, file size / 512)
  const char* ifname = nullptr;
  uint8_t node = 0;
  uint32_t idle_exit_ms = 0;
  const volatile std::sig_atomic_t* stop = nullptr;
};

struct OffloadServeResult {
  Status status = Status::kOk;  // kNotFound: no medium / interface; kIoError: socket failure
  const char* failed_step = "";  // what failed, for the message
  uint32_t sectors = 0;
  storage::offload::OffloadServer::Stats stats{};
};

OffloadServeResult serve_offload(const OffloadServeOptions& options) noexcept;

}  // namespace rvp::platform::linux_os
