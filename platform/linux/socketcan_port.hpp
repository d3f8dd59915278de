// SocketCanPort — hal::CanPort on a Linux SocketCAN interface (can0 on the Cortex-A7 board, vcan0
// in tests), through two CAN_RAW sockets bound to it: one for data frames, one that receives only
// error frames (so the bus state stays current even while data frames pile up unread).
//
// Calling context: the one task that owns the port (the host offload client's thread, or the
// offload task on the Cortex-A7). Not thread-safe. Nothing blocks except wait_readable().
// RAM: ~130 B (a copy of the filters) + two file descriptors; the frame buffers are the kernel's.
//
// Limits:
//  - Classic CAN only (CAN FD is not enabled on the socket; remote (RTR) frames are skipped on
//    receive: hal::CanFrame cannot represent them and the offload protocol does not use them).
//  - Receive buffer: the socket's SO_RCVBUF (net.core.rmem_default, 208 KiB on Debian). Each
//    frame costs a whole sk_buff in its accounting, so few frames fit: 278 (~770 B each) on
//    Debian's 6.1 x86-64 kernel, measured by the flood test. When the reader is slower than the
//    bus the kernel DROPS the newest frames: receive() reports no error, only dropped() grows
//    (SO_RXQ_OVFL, see there). The protocol above must recover from lost frames (it has to
//    anyway: CAN loses frames on bus-off).
//  - Transmit: send() never waits. kNoSpace when the socket's send buffer (SO_SNDBUF) is full or
//    the interface's qdisc queue (txqueuelen, 10 frames by default on real CAN hardware) refuses
//    the frame (ENOBUFS); the caller retries later. A virtual vcan has no queue and never
//    refuses, so on vcan a fast sender overruns the receiver instead.
//  - Loopback: frames this port sends are not received by this port, but are received by every
//    other socket on the interface (the kernel's local loopback, as on a real bus).
//  - Bus state: tracked from error frames (CAN_ERR_BUSOFF, CAN_ERR_CRTL_{RX,TX}_PASSIVE,
//    CAN_ERR_CRTL_ACTIVE, CAN_ERR_RESTARTED). Recovery from bus-off is the driver's: configure the
//    interface with `ip link set can0 type can restart-ms 100`, or it stays bus-off until
//    restarted by hand. The subscribed classes come only on state changes, so the error
//    socket's buffer (the same ~278 frames) holds many transitions between two state()/send()
//    calls; were it ever to overflow, the newest transitions would be lost and state() stale.
#pragma once
#include <cstdint>

#include "hal/can_port.hpp"
#include "hal/status.hpp"

namespace rvp::platform::linux_os {

// One acceptance filter: a frame is received when (frame.id & mask) == (id & mask) and its
// format (standard / extended) is `extended`. Several filters are OR-ed.
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
  bool extended = false;
};

class SocketCanPort final : public hal::CanPort {
 public:
  static constexpr uint32_t kMaxFilters = 8;

  SocketCanPort() noexcept = default;
  ~SocketCanPort();
  SocketCanPort(const SocketCanPort&) = delete;
  SocketCanPort& operator=(const SocketCanPort&) = delete;

  // Binds to interface `ifname` (e.g. "can0", "vcan0"). With filter_count == 0 every data frame is
  // received; otherwise only those matching one of `filters` (at most kMaxFilters).
  // kInvalidArgument: null/over-long name, too many filters, or a filter id/mask wider than its
  // format; kNotFound: no such interface; kUnsupported: the kernel has no CAN_RAW (no can/can_raw
  // module); kIoError: any other socket failure. The interface may be down (send() then fails).
  // Blocks no. Callable from: the owning task.
  [[nodiscard]] Status open(const char* ifname, const CanFilter* filters = nullptr, uint32_t filter_count = 0) noexcept;
  void close() noexcept;
  bool is_open() const noexcept { return data_fd_ >= 0; }

  // hal::CanPort. send(): also kIoError while the tracked state is bus-off or the interface is
  // down (ENETDOWN); kInvalidArgument when not open. receive(): false when nothing is waiting
  // (error and remote frames are consumed and skipped, never returned).
  [[nodiscard]] Status send(const hal::CanFrame& f) noexcept override;
  bool receive(hal::CanFrame* out) noexcept override;
  // Reads any pending error frames first, hence the mutable members.
  hal::CanBusState state() const noexcept override;

  // Sleeps until a frame is waiting on the data socket or timeout_us elapses (ppoll). true if
  // readable; receive() may still return false if what was waiting is skipped (remote frame).
  // Also returns false when interrupted by a signal. Blocks yes (up to timeout_us).
  bool wait_readable(uint64_t timeout_us) noexcept;

  // true when the kernel took every socket option: acceptance filters in the kernel, bus state
  // from error frames, dropped() counted. false only under an emulator that lacks them (qemu-user
  // 7.2: qemu-arm running the Cortex-A7 build): then filters apply in receive() (same frames
  // delivered, more copies), state() is always kActive and dropped() always 0.
  bool full_kernel_support() const noexcept { return full_support_; }

  // Frames the kernel dropped on the data socket because its buffer was full, cumulative since
  // open. The kernel reports drops with the next frame it queues, so this lags: it counts the
  // drops before the last frame receive() returned, not those after it.
  uint32_t dropped() const noexcept { return dropped_; }

 private:
  void drain_error_frames() const noexcept;
  bool accepted(uint32_t id, bool extended) const noexcept;

  int data_fd_{-1};
  int error_fd_{-1};
  uint32_t dropped_{0};
  CanFilter filters_[kMaxFilters]{};
  uint8_t filter_count_{0};
  bool soft_filter_{false};
  bool full_support_{false};
  mutable hal::CanBusState state_{hal::CanBusState::kActive};
};

// Applies one error frame's class bits (can_id & CAN_ERR_MASK) and controller status byte
// (data[1]) to `state`: bus-off wins, then restart/active, then passive. Exposed for the tests.
hal::CanBusState next_bus_state(hal::CanBusState state, uint32_t error_class, uint8_t controller_status) noexcept;

}  // namespace rvp::platform::linux_os
