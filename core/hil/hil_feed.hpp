// HilFeed — the prefetch between the HIL input files (read in thread mode: semihosting or POSIX
// I/O, which may block and must never run in the control ISR) and the control context.
//
// Two SPSC queues (core/logger/spsc_ring.hpp contract): frames (kFrames) and commands
// (kCommands). Producer = fill() in thread mode; consumer = pop_tick() in the control context.
// Ordering guarantee: fill() queues frame k only after every command with tick <= k has been
// queued (it holds one look-ahead command), so when the control context pops frame k, all of
// its commands are already visible (acquire on the frame queue's index happens after the
// command queue's release). If the commands of one tick do not fit in kCommands, fill() fails
// with kNoSpace (a playback error, never silent).
// RAM: kFrames x ~88 B + kCommands x ~64 B + indices. Complexity: fill() O(records read),
// pop_tick() O(commands of the tick). Allocates no.
#pragma once
#include <cstdint>

#include "core/hil/hil_inputs_reader.hpp"
#include "core/hil/sensor_stream_reader.hpp"
#include "core/logger/spsc_ring.hpp"

namespace rvp::core::hil {

template <uint32_t kFrames, uint32_t kCommands>
class HilFeed {
 public:
  HilFeed(SensorStreamReader& frames, HilInputsReader& commands) noexcept : frames_(frames), commands_(commands) {}

  // Thread side: reads ahead until the frame queue is full or the frames end. kOk (call again
  // later), kNotFound (everything queued), or the first reader error / kNoSpace (sticky).
  Status fill() noexcept {
    while (ok(status_)) {
      if (!have_next_cmd_ && !commands_done_) {
        const Status st = commands_.next(&next_cmd_);
        if (st == Status::kNotFound) {
          commands_done_ = true;
        } else if (!ok(st)) {
          return status_ = st;
        } else {
          have_next_cmd_ = true;
        }
      }
      if (have_next_cmd_ && next_cmd_.tick <= next_frame_tick_) {
        if (!cmds_.try_push(next_cmd_)) {
          // Full while the frame it belongs to is not queued yet: only a consumer that is still
          // working through earlier ticks can make room. With the frame queue empty it never will.
          return frames_queued() == 0u ? (status_ = Status::kNoSpace) : Status::kOk;
        }
        have_next_cmd_ = false;
        continue;
      }
      if (frames_done_) {
        // Commands after the last frame would never run: the stream is inconsistent.
        return status_ = have_next_cmd_ ? Status::kCorrupt : Status::kNotFound;
      }
      if (!frames_q_.can_push()) return Status::kOk;
      SensorFrame f;
      const Status st = frames_.next(&f, nullptr);
      if (st == Status::kNotFound) {
        frames_done_ = true;
        continue;
      }
      if (!ok(st)) return status_ = st;
      (void)frames_q_.try_push(f);  // can_push() said yes; single producer
      ++next_frame_tick_;
    }
    return status_;
  }

  // Control side: if frame k is queued, applies its commands through `apply(const HilCommand&)`
  // (which returns Status; the first failure is returned in *cmd_status) and copies the frame.
  // false if no frame is queued yet. Callable from: the control context only.
  template <class Apply>
  bool pop_tick(SensorFrame* frame, Apply&& apply, Status* cmd_status) noexcept {
    SensorFrame* f = frames_q_.front();
    if (f == nullptr) return false;
    *cmd_status = Status::kOk;
    for (HilCommand* c = cmds_.front(); c != nullptr && c->tick <= consumer_tick_; c = cmds_.front()) {
      const Status st = apply(*c);
      if (!ok(st) && ok(*cmd_status)) *cmd_status = st;
      cmds_.pop();
    }
    *frame = *f;
    frames_q_.pop();
    ++consumer_tick_;
    return true;
  }

  uint32_t frames_queued() const noexcept { return frames_q_.size_approx(); }
  // Thread side (the fill() caller) only: frames queued so far, and whether all input is queued.
  uint64_t frames_fed() const noexcept { return next_frame_tick_; }
  bool input_finished() const noexcept { return status_ == Status::kNotFound; }
  Status status() const noexcept { return status_; }

 private:
  SensorStreamReader& frames_;
  HilInputsReader& commands_;
  SpscRing<SensorFrame, kFrames> frames_q_;
  SpscRing<HilCommand, kCommands> cmds_;
  HilCommand next_cmd_{};
  bool have_next_cmd_{false};
  bool commands_done_{false};
  bool frames_done_{false};
  uint64_t next_frame_tick_{0};  // producer: index of the next frame to queue
  uint64_t consumer_tick_{0};    // consumer: index of the next frame to pop
  Status status_{Status::kOk};
};

}  // namespace rvp::core::hil
