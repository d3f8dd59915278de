// HilLockstep — makes the log independent of timing in HIL playback: the control context runs
// tick k only after the writer has run its one step for tick k-1, and the writer's clock reads
// the tick's t_us. That is exactly the writer schedule of `rvplayer fly` (AdaptiveLogger header:
// one writer.step() after every tick at that tick's t_us, one flush() at the end), so the ring
// sees the same pushes and pops in the same order and the LogStore the same appends and syncs
// on every target, whatever the ISR jitter, semihosting latency or thread scheduling. A timer
// period in which the writer has not caught up is skipped (counted), never queued: the loop's
// logical time is the frame's t_us, not the timer's.
//
// Memory-order contract: one control context (ISR / SCHED_FIFO thread) calls may_tick()/ticked();
// one writer context calls step_due()/stepped(). ticks_ is written only by the control side,
// steps_ only by the writer (relaxed load of one's own counter, release store of it, acquire
// load of the other's). t_us_ is plain: written before the release of ticks_ and read after its
// acquire, and not written again until steps_ (release) has caught up. No 64-bit atomics (the
// M4 has none). RAM: 16 B. Complexity O(1). Allocates no. Blocks no.
#pragma once
#include <atomic>
#include <cstdint>

#include "hal/clock.hpp"

namespace rvp::core::hil {

class HilLockstep {
 public:
  // Control side: true when the writer has stepped for every tick so far.
  bool may_tick() const noexcept {
    return ticks_.load(std::memory_order_relaxed) == steps_.load(std::memory_order_acquire);
  }
  void ticked(uint64_t t_us) noexcept {
    t_us_ = t_us;
    ticks_.store(ticks_.load(std::memory_order_relaxed) + 1u, std::memory_order_release);
  }

  // Writer side: true (and the tick's time) when a tick awaits its writer step.
  bool step_due(uint64_t* t_us) const noexcept {
    if (ticks_.load(std::memory_order_acquire) == steps_.load(std::memory_order_relaxed)) return false;
    *t_us = t_us_;
    return true;
  }
  void stepped() noexcept { steps_.store(steps_.load(std::memory_order_relaxed) + 1u, std::memory_order_release); }

  uint32_t ticks() const noexcept { return ticks_.load(std::memory_order_acquire); }

 private:
  std::atomic<uint32_t> ticks_{0};
  std::atomic<uint32_t> steps_{0};
  uint64_t t_us_{0};
};

// The writer's clock in HIL playback: the t_us of the tick being written (starts at 0, as the
// simulated clock of rvplayer fly). Callable from: the writer only.
class HilWriterClock final : public hal::Clock {
 public:
  uint64_t now_us() const noexcept override { return t_us_; }
  void set(uint64_t t_us) noexcept { t_us_ = t_us; }

 private:
  uint64_t t_us_{0};
};

// Writer side of the lockstep: if a tick awaits, sets the clock and runs exactly one
// writer.step(). Returns true if it stepped. Complexity: one LogWriter step. Blocks: in I/O.
template <class Writer>
bool hil_writer_poll(HilLockstep& lock, HilWriterClock& clock, Writer& writer) noexcept {
  uint64_t t_us = 0;
  if (!lock.step_due(&t_us)) return false;
  clock.set(t_us);
  (void)writer.step();  // store errors become gap records inside the writer
  lock.stepped();
  return true;
}

// The end of a HIL run (and of `rvplayer fly`'s on-board log): drain what the ring still holds
// in ordinary steps (a tick can push more than one step takes), then commit the rest. The clock
// stays at the last tick's t_us. Callable from: the writer only. Blocks: in I/O.
template <class Writer>
Status hil_writer_finish(Writer& writer) noexcept {
  uint32_t drained = 0;
  do {
    (void)writer.step(&drained);
  } while (drained != 0u);
  return writer.flush();
}

}  // namespace rvp::core::hil
