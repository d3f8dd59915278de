// ControlThread — starts the Linux control loop thread with SCHED_FIFO when the process may
// (CAP_SYS_NICE / RLIMIT_RTPRIO), otherwise with the default policy and one warning on stderr.
// The loop body itself is the caller's (read sensors, control, logger tick, sleep_until_us).
// Calling context: composition root (platform main, tests). RAM: ~32 B. Allocates no (libc
// allocates the thread stack, outside our code). The object must outlive the thread.
#pragma once
#include <pthread.h>

#include <cstdint>

#include "hal/status.hpp"

namespace rvp::platform::linux_os {

class ControlThread {
 public:
  using Entry = void (*)(void* ctx) noexcept;

  ControlThread() noexcept = default;
  ~ControlThread();
  ControlThread(const ControlThread&) = delete;
  ControlThread& operator=(const ControlThread&) = delete;

  // Starts entry(ctx) on a new thread; tries SCHED_FIFO at `fifo_priority` (1..99) first.
  // kIoError if no thread could be created at all. Blocks no. Callable from: composition root.
  [[nodiscard]] Status start(Entry entry, void* ctx, int fifo_priority = 80) noexcept;

  // Waits for the entry function to return. Blocks yes.
  void join() noexcept;

  bool realtime() const noexcept { return realtime_; }  // true if running under SCHED_FIFO

 private:
  Entry entry_{nullptr};
  void* ctx_{nullptr};
  pthread_t thread_{};
  bool running_{false};
  bool realtime_{false};
};

}  // namespace rvp::platform::linux_os
