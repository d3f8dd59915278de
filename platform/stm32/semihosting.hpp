// ARM semihosting: the debug channel QEMU (and a debug probe) serves to the target. Used for the
// test console, host file I/O (the QEMU stand-in for the SD card) and the process exit code.
//
// Callable from: thread mode and exception handlers (a BKPT 0xAB trap; the host does the work).
// Blocks: yes, for as long as the host takes. Never use on a flying vehicle without a debugger
// attached: without one, BKPT faults. Real boards use the UART console and SD driver instead.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rvp::platform::stm32 {

// Opens the newlib console handles on the host (rdimon). Called once by Reset_Handler.
void semihost_init_stdio() noexcept;

// One raw semihosting call: operation `op` (SYS_OPEN 0x01, SYS_CLOSE 0x02, SYS_WRITE 0x05,
// SYS_READ 0x06, SYS_SEEK 0x0A, SYS_FLEN 0x0C, ...) with its parameter block; returns r0.
uint32_t semihost_call(uint32_t op, const void* arg) noexcept;

// Ends the QEMU session with `code` as the qemu-system-arm process exit status.
[[noreturn]] void semihost_exit(int code) noexcept;

}  // namespace rvp::platform::stm32
