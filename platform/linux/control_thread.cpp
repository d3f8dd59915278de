#include "platform/linux/control_thread.hpp"

#include <sched.h>

#include <cstdio>
#include <cstring>

namespace rvp::platform::linux_os {

ControlThread::~ControlThread() { join(); }

Status ControlThread::start(Entry entry, void* ctx, int fifo_priority) noexcept {
  if (running_ || entry == nullptr) {
    return Status::kInvalidArgument;
  }
  entry_ = entry;
  ctx_ = ctx;
  void* (*trampoline)(void*) = [](void* p) -> void* {
    auto* self = static_cast<ControlThread*>(p);
    self->entry_(self->ctx_);
    return nullptr;
  };
  void* s = this;
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  sched_param sp{};
  sp.sched_priority = fifo_priority;
  int rc = pthread_attr_setinheritsched(&attr, PTHREAD_EXPLICIT_SCHED);
  rc = rc == 0 ? pthread_attr_setschedpolicy(&attr, SCHED_FIFO) : rc;
  rc = rc == 0 ? pthread_attr_setschedparam(&attr, &sp) : rc;
  rc = rc == 0 ? pthread_create(&thread_, &attr, trampoline, s) : rc;
  pthread_attr_destroy(&attr);
  realtime_ = rc == 0;
  if (rc != 0) {
    std::fprintf(stderr, "rvp: SCHED_FIFO %d not permitted (%s); control thread runs SCHED_OTHER\n", fifo_priority,
                 std::strerror(rc));
    rc = pthread_create(&thread_, nullptr, trampoline, s);
    if (rc != 0) {
      return Status::kIoError;
    }
  }
  running_ = true;
  return Status::kOk;
}

void ControlThread::join() noexcept {
  if (running_) {
    pthread_join(thread_, nullptr);
    running_ = false;
  }
}

}  // namespace rvp::platform::linux_os
