// WriterThread — runs a storage::LogWriter on a normal-priority Linux thread: step() in a loop,
// sleeping `idle_sleep_us` whenever the ring was empty; stop() drains, flushes and joins.
// Calling context: start()/stop() from the composition root; the thread owns the ring's
// consumer side while it runs. RAM: ~64 B + std::thread. Allocates: std::thread's start-up
// (platform code, at init only).
#pragma once
#include <atomic>
#include <cstdint>
#include <thread>

#include "platform/linux/monotonic_clock.hpp"
#include "storage/log_writer.hpp"

namespace rvp::platform::linux_os {

template <class Ring>
class WriterThread {
 public:
  explicit WriterThread(storage::LogWriter<Ring>& writer, uint64_t idle_sleep_us = 1000) noexcept
      : writer_(writer), idle_sleep_us_(idle_sleep_us) {}
  ~WriterThread() { stop(); }
  WriterThread(const WriterThread&) = delete;
  WriterThread& operator=(const WriterThread&) = delete;

  // Starts the thread. Callable from: composition root.
  void start() {
    stop_.store(false, std::memory_order_relaxed);
    thread_ = std::thread([this] { run(); });
  }

  // Asks the thread to finish: it drains what the producer published before this call, flushes
  // (sync) and exits; joins it. Returns the flush status. Blocks yes.
  Status stop() {
    if (!thread_.joinable()) {
      return flush_status_;
    }
    stop_.store(true, std::memory_order_release);
    thread_.join();
    return flush_status_;
  }

  uint32_t steps() const noexcept { return steps_.load(std::memory_order_relaxed); }

 private:
  void run() {
    MonotonicClock clock;
    for (;;) {
      // Read the flag before draining: everything published before stop() is then drained.
      const bool stopping = stop_.load(std::memory_order_acquire);
      uint32_t drained = 0;
      (void)writer_.step(&drained);
      steps_.store(steps_.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
      if (drained != 0u) {
        continue;
      }
      if (stopping) {
        break;
      }
      sleep_until_us(clock.now_us() + idle_sleep_us_);
    }
    flush_status_ = writer_.flush();
  }

  storage::LogWriter<Ring>& writer_;
  uint64_t idle_sleep_us_;
  std::atomic<bool> stop_{false};
  std::atomic<uint32_t> steps_{0};
  Status flush_status_{Status::kOk};
  std::thread thread_;
};

}  // namespace rvp::platform::linux_os
