// hil_thread_step — one pass of the thread-mode loop of HIL playback, shared by the M4 image
// (main loop, woken by SysTick) and the Linux firmware build (writer thread): read the input
// files ahead into the feed, then run at most one lockstep writer step (hil_lockstep.hpp).
// The playback is finished when all input is queued, the control context has ticked every
// queued frame and the writer has stepped for every tick — counted, not inferred from an empty
// queue, because on Linux the control thread may have popped the last frame without having
// ticked it yet.
// Calling context: the thread-mode / writer context only (feed producer, ring consumer).
// Complexity: fill() + one LogWriter step. Blocks: in file and store I/O. Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/hil_lockstep.hpp"

namespace rvp::core::hil {

enum class HilThreadState : uint8_t {
  kBusy,        // a writer step ran: call again at once
  kIdle,        // nothing to do until the next control tick: wait (WFI / sleep)
  kFinished,    // every frame ticked and written: flush and stop
  kInputError,  // *feed_status holds the input error
};

// *feed_status: kOk before the first call; keeps the feed's last fill() result.
template <class Feed, class Writer>
HilThreadState hil_thread_step(Feed& feed, Status* feed_status, HilLockstep& lock, HilWriterClock& clock,
                               Writer& writer) noexcept {
  if (*feed_status == Status::kOk) *feed_status = feed.fill();
  if (*feed_status != Status::kOk && *feed_status != Status::kNotFound) return HilThreadState::kInputError;
  if (hil_writer_poll(lock, clock, writer)) return HilThreadState::kBusy;
  const bool all_ticked = static_cast<uint64_t>(lock.ticks()) == feed.frames_fed();
  if (feed.input_finished() && all_ticked && lock.may_tick()) return HilThreadState::kFinished;
  return HilThreadState::kIdle;
}

}  // namespace rvp::core::hil
