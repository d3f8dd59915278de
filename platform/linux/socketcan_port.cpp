#include "platform/linux/socketcan_port.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <initializer_list>

namespace rvp::platform::linux_os {

namespace {

constexpr uint32_t kSffMax = CAN_SFF_MASK;  // 0x7FF
constexpr uint32_t kEffMax = CAN_EFF_MASK;  // 0x1FFFFFFF

bool id_fits(uint32_t id, bool extended) noexcept { return id <= (extended ? kEffMax : kSffMax); }

// A CAN_RAW socket bound to interface index `ifindex`, non-blocking, close-on-exec; -errno on
// failure.
int bound_socket(int ifindex) noexcept {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) {
    return -errno;
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifindex;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    const int e = errno;
    ::close(fd);
    return -e;
  }
  return fd;
}

Status status_from_socket_errno(int e) noexcept {
  switch (e) {
    case EAFNOSUPPORT:
    case EPROTONOSUPPORT: return Status::kUnsupported;
    case ENODEV: return Status::kNotFound;
    default: return Status::kIoError;
  }
}

// A socket option every Linux kernel with CAN_RAW has, refused only by an emulator (qemu-user
// 7.2 knows none of SOL_CAN_RAW's options nor SO_RXQ_OVFL and answers ENOPROTOOPT).
enum class OptionResult : uint8_t { kSet, kNotEmulated, kFailed };

OptionResult set_option(int fd, int level, int name, const void* value, socklen_t len) noexcept {
  if (::setsockopt(fd, level, name, value, len) == 0) {
    return OptionResult::kSet;
  }
  return errno == ENOPROTOOPT ? OptionResult::kNotEmulated : OptionResult::kFailed;
}

// Kernel filters for the data socket. The format flag and the RTR flag are always part of the
// mask, so a standard filter never matches an extended frame (or the reverse) nor a remote frame.
OptionResult set_data_filters(int fd, const CanFilter* filters, uint32_t count) noexcept {
  if (count == 0) {
    return OptionResult::kSet;  // the socket's default: one filter that accepts everything
  }
  can_filter kf[SocketCanPort::kMaxFilters]{};
  for (uint32_t i = 0; i < count; ++i) {
    const uint32_t fmt = filters[i].extended ? CAN_EFF_FLAG : 0u;
    kf[i].can_id = (filters[i].id & filters[i].mask) | fmt;
    kf[i].can_mask = filters[i].mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
  }
  return set_option(fd, SOL_CAN_RAW, CAN_RAW_FILTER, kf, static_cast<socklen_t>(count * sizeof(can_filter)));
}

// The error socket receives no data frames (an empty filter list) and only the error classes
// that change the bus state.
OptionResult make_error_only(int fd) noexcept {
  const can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  const OptionResult r = set_option(fd, SOL_CAN_RAW, CAN_RAW_FILTER, nullptr, 0);
  return r != OptionResult::kSet ? r : set_option(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask);
}

bool matches(const CanFilter& f, uint32_t id, bool extended) noexcept {
  return f.extended == extended && (id & f.mask) == (f.id & f.mask);
}

bool valid_filters(const CanFilter* filters, uint32_t count) noexcept {
  if (count > SocketCanPort::kMaxFilters || (count > 0 && filters == nullptr)) {
    return false;
  }
  for (uint32_t i = 0; i < count; ++i) {
    if (!id_fits(filters[i].id, filters[i].extended) || !id_fits(filters[i].mask, filters[i].extended)) {
      return false;
    }
  }
  return true;
}

}  // namespace

hal::CanBusState next_bus_state(hal::CanBusState state, uint32_t error_class, uint8_t controller_status) noexcept {
  if ((error_class & CAN_ERR_BUSOFF) != 0) {
    return hal::CanBusState::kBusOff;
  }
  if ((error_class & CAN_ERR_RESTARTED) != 0) {
    return hal::CanBusState::kActive;
  }
  if ((error_class & CAN_ERR_CRTL) != 0) {
    if ((controller_status & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) != 0) {
      return hal::CanBusState::kPassive;
    }
    // The kernel reports a fall from passive to warning with the warning bits alone; warning is
    // still error-active.
    if ((controller_status & (CAN_ERR_CRTL_ACTIVE | CAN_ERR_CRTL_RX_WARNING | CAN_ERR_CRTL_TX_WARNING)) != 0) {
      return hal::CanBusState::kActive;
    }
  }
  return state;  // overflow reports and the like say nothing about the state
}

SocketCanPort::~SocketCanPort() { close(); }

Status SocketCanPort::open(const char* ifname, const CanFilter* filters, uint32_t filter_count) noexcept {
  close();
  if (ifname == nullptr || ifname[0] == '\0' || std::strlen(ifname) >= IF_NAMESIZE || !valid_filters(filters, filter_count)) {
    return Status::kInvalidArgument;
  }
  // Resolved before creating a CAN socket so a wrong name says kNotFound even on a kernel without
  // CAN (if_nametoindex needs no CAN support).
  const unsigned ifindex = ::if_nametoindex(ifname);
  if (ifindex == 0) {
    return errno == ENODEV || errno == ENXIO ? Status::kNotFound : Status::kIoError;
  }
  const int data = bound_socket(static_cast<int>(ifindex));
  if (data < 0) {
    return status_from_socket_errno(-data);
  }
  const int err = bound_socket(static_cast<int>(ifindex));
  if (err < 0) {
    ::close(data);
    return status_from_socket_errno(-err);
  }
  const int on = 1;
  const OptionResult filtered = set_data_filters(data, filters, filter_count);
  const OptionResult errors_only = make_error_only(err);
  const OptionResult counted = set_option(data, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  if (filtered == OptionResult::kFailed || errors_only == OptionResult::kFailed || counted == OptionResult::kFailed) {
    ::close(data);
    ::close(err);
    return Status::kIoError;
  }
  // Under an emulator without these options: filter in receive(), and drop the error socket (it
  // would receive every data frame and no error frame), so state() stays kActive.
  if (errors_only != OptionResult::kSet) {
    ::close(err);
  }
  data_fd_ = data;
  error_fd_ = errors_only == OptionResult::kSet ? err : -1;
  soft_filter_ = filtered != OptionResult::kSet;
  full_support_ = filtered == OptionResult::kSet && errors_only == OptionResult::kSet && counted == OptionResult::kSet;
  filter_count_ = static_cast<uint8_t>(filter_count);
  for (uint32_t i = 0; i < filter_count; ++i) {
    filters_[i] = filters[i];
  }
  dropped_ = 0;
  state_ = hal::CanBusState::kActive;
  return Status::kOk;
}

bool SocketCanPort::accepted(uint32_t id, bool extended) const noexcept {
  if (!soft_filter_ || filter_count_ == 0) {
    return true;
  }
  for (uint32_t i = 0; i < filter_count_; ++i) {
    if (matches(filters_[i], id, extended)) {
      return true;
    }
  }
  return false;
}

void SocketCanPort::close() noexcept {
  for (int* fd : {&data_fd_, &error_fd_}) {
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
  }
}

void SocketCanPort::drain_error_frames() const noexcept {
  if (error_fd_ < 0) {
    return;
  }
  can_frame kf{};
  for (;;) {
    const ssize_t n = ::recv(error_fd_, &kf, sizeof kf, MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n != static_cast<ssize_t>(sizeof kf)) {
      return;  // EAGAIN: nothing (more) pending
    }
    if ((kf.can_id & CAN_ERR_FLAG) != 0) {
      state_ = next_bus_state(state_, kf.can_id & CAN_ERR_MASK, kf.data[1]);
    }
  }
}

hal::CanBusState SocketCanPort::state() const noexcept {
  drain_error_frames();
  return state_;
}

Status SocketCanPort::send(const hal::CanFrame& f) noexcept {
  if (data_fd_ < 0 || f.len > CAN_MAX_DLEN || !id_fits(f.id, f.extended)) {
    return Status::kInvalidArgument;
  }
  if (state() == hal::CanBusState::kBusOff) {
    return Status::kIoError;
  }
  can_frame kf{};
  kf.can_id = f.extended ? (f.id | CAN_EFF_FLAG) : f.id;
  kf.can_dlc = f.len;
  std::memcpy(kf.data, f.data, f.len);
  for (;;) {
    const ssize_t n = ::send(data_fd_, &kf, sizeof kf, MSG_DONTWAIT);
    if (n == static_cast<ssize_t>(sizeof kf)) {
      return Status::kOk;
    }
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
      return Status::kNoSpace;
    }
    return Status::kIoError;  // ENETDOWN, ENXIO (interface gone), short write
  }
}

bool SocketCanPort::receive(hal::CanFrame* out) noexcept {
  if (data_fd_ < 0 || out == nullptr) {
    return false;
  }
  for (;;) {
    can_frame kf{};
    iovec iov{&kf, sizeof kf};
    alignas(cmsghdr) char control[CMSG_SPACE(sizeof(uint32_t))];
    msghdr msg{};
    msg.msg_iov = &iov;
    msg.msg_iovlen = 1;
    msg.msg_control = control;
    msg.msg_controllen = sizeof control;
    const ssize_t n = ::recvmsg(data_fd_, &msg, MSG_DONTWAIT);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n < 0) {
      return false;  // EAGAIN: empty; ENETDOWN etc.: nothing to hand out either
    }
    for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
      if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) {
        std::memcpy(&dropped_, CMSG_DATA(c), sizeof dropped_);
      }
    }
    // Error frames only reach this socket if someone widened its error mask; remote frames cannot
    // be represented. Skip both rather than hand out something that is not data.
    if (n != static_cast<ssize_t>(sizeof kf) || (kf.can_id & (CAN_ERR_FLAG | CAN_RTR_FLAG)) != 0) {
      continue;
    }
    const bool extended = (kf.can_id & CAN_EFF_FLAG) != 0;
    const uint32_t id = kf.can_id & (extended ? CAN_EFF_MASK : CAN_SFF_MASK);
    if (!accepted(id, extended)) {
      continue;
    }
    out->extended = extended;
    out->id = id;
    out->len = kf.can_dlc > CAN_MAX_DLEN ? static_cast<uint8_t>(CAN_MAX_DLEN) : kf.can_dlc;
    std::memset(out->data, 0, sizeof out->data);
    std::memcpy(out->data, kf.data, out->len);
    return true;
  }
}

bool SocketCanPort::wait_readable(uint64_t timeout_us) noexcept {
  if (data_fd_ < 0) {
    return false;
  }
  pollfd p{data_fd_, POLLIN, 0};
  // Clamped so a huge timeout cannot overflow a 32-bit time_t (Cortex-A7): ~68 years is forever.
  constexpr uint64_t kMaxSeconds = 0x7FFFFFFFu;
  const uint64_t seconds = timeout_us / 1000000u;
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(seconds > kMaxSeconds ? kMaxSeconds : seconds);
  ts.tv_nsec = static_cast<long>((timeout_us % 1000000u) * 1000u);
  return ::ppoll(&p, 1, &ts, nullptr) > 0 && (p.revents & POLLIN) != 0;
}

}  // namespace rvp::platform::linux_os
