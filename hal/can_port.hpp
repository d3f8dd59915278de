// hal::CanPort — one classic CAN 2.0 controller (bxCAN on STM32, a SocketCAN socket on Linux, a
// simulated bus in tests), as the log offload needs it.
//
// Purpose: move 0-8 byte frames without blocking. Only classic CAN: the STM32F4's bxCAN has no
// CAN FD, and the offload protocol (storage/OFFLOAD.md) fits in 8 bytes.
// Calling context: one task (the offload task on the vehicle, the client's thread on the host);
// never the control ISR. Implementations are not required to be thread-safe.
// Limits: the transmit queue is the controller's (3 mailboxes on bxCAN, the socket's send buffer
// on Linux); send() returns kNoSpace when it is full and the caller retries later. Received frames
// wait in the controller's FIFO (2 x 3 on bxCAN) or the socket's buffer; when the caller is too
// slow they are lost, and the protocol above recovers (it must: CAN loses frames on bus-off too).
// RAM: one vtable pointer in the interface.
#pragma once
#include <cstdint>

#include "hal/status.hpp"

namespace rvp::hal {

struct CanFrame {
  uint32_t id = 0;        // 11-bit standard or 29-bit extended identifier
  bool extended = false;  // IDE bit
  uint8_t len = 0;        // DLC, 0..8
  uint8_t data[8] = {};
};

enum class CanBusState : uint8_t {
  kActive = 0,    // error-active: normal operation
  kPassive,       // error-passive (an error counter > 127): still sends, less assertively
  kBusOff,        // transmit error counter > 255: the controller is off the bus until recovery
};

class CanPort {
 public:
  // Queues `f` for transmission. kOk: accepted (not yet on the wire); kNoSpace: the transmit
  // queue is full, try again; kIoError: the controller is bus-off or the interface is down (the
  // frame is not sent); kInvalidArgument: len > 8 or an id wider than its format.
  // Complexity O(1). Allocates no. Blocks no. Callable from: the owning task.
  [[nodiscard]] virtual Status send(const CanFrame& f) noexcept = 0;

  // Takes the oldest received frame into *out. true if there was one.
  // Complexity O(1). Allocates no. Blocks no. Callable from: the owning task.
  virtual bool receive(CanFrame* out) noexcept = 0;

  // The controller's error state now (implementations recover from bus-off on their own, as
  // bxCAN's automatic bus-off management does: 128 x 11 recessive bits).
  // Complexity O(1). Allocates no. Blocks no. Callable from: the owning task.
  virtual CanBusState state() const noexcept = 0;

 protected:
  CanPort() = default;
  CanPort(const CanPort&) = default;
  CanPort& operator=(const CanPort&) = default;
  // Not virtual on purpose (no deleting destructor on the M4); never destroyed through the base.
  ~CanPort() = default;
};

}  // namespace rvp::hal
