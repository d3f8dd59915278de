// SocketCanPort on a real SocketCAN interface (RVP_CAN_IFACE, default vcan0): byte-exact exchange of
// standard and extended frames, acceptance filters, non-blocking receive and send under a flood,
// bus-state tracking from error frames; and send on an interface that is down (RVP_CAN_DOWN_IFACE,
// default vcan2). Without the interfaces (a kernel without CAN, as on the build host) those tests
// skip; scripts/vm_can.sh runs this binary in a guest that has them.
// Argument checks, a missing interface and the state machine run everywhere.
#include "platform/linux/socketcan_port.hpp"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {

using namespace rvp;
using namespace rvp::platform::linux_os;
using hal::CanBusState;
using hal::CanFrame;

constexpr uint64_t kWaitUs = 1000000;  // generous: under TCG emulation a frame can take a while

const char* iface() {
  const char* env = std::getenv("RVP_CAN_IFACE");
  return env != nullptr && env[0] != '\0' ? env : "vcan0";
}

CanFrame make_frame(uint32_t id, bool extended, uint8_t len, uint8_t seed) {
  CanFrame f;
  f.id = id;
  f.extended = extended;
  f.len = len;
  for (uint8_t i = 0; i < len; ++i) {
    f.data[i] = static_cast<uint8_t>(seed * 31u + i * 7u + 1u);
  }
  return f;
}

void expect_same(const CanFrame& a, const CanFrame& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.extended, b.extended);
  ASSERT_EQ(a.len, b.len);
  EXPECT_EQ(std::memcmp(a.data, b.data, a.len), 0);
  for (uint8_t i = a.len; i < 8; ++i) {
    EXPECT_EQ(b.data[i], 0u) << "bytes past len must not carry stale data";
  }
}

bool interface_is_up(const char* name) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ifreq req{};
  std::strncpy(req.ifr_name, name, IFNAMSIZ - 1);
  const bool up = fd >= 0 && ::ioctl(fd, SIOCGIFFLAGS, &req) == 0 && (req.ifr_flags & IFF_UP) != 0;
  if (fd >= 0) ::close(fd);
  return up;
}

// true when `p` has the kernel's filters, error frames and drop counts. Only an emulator lacks them
// (qemu-arm running the Cortex-A7 build); where the ctest says the kernel is real
// (RVP_CAN_REAL_KERNEL=1, the VM entry) their absence is a failure, not a reason to skip.
bool full_support(const SocketCanPort& p) {
  if (p.full_kernel_support()) return true;
  const char* real = std::getenv("RVP_CAN_REAL_KERNEL");
  EXPECT_FALSE(real != nullptr && real[0] == '1') << "a real kernel refused a CAN socket option";
  return false;
}

// Waits for and takes one frame; false if none arrived in kWaitUs.
bool take(SocketCanPort& p, CanFrame* out) { return p.wait_readable(kWaitUs) && p.receive(out); }

TEST(SocketCanPort, MissingInterfaceIsNotFound) {
  SocketCanPort p;
  EXPECT_EQ(p.open("rvpnosuch0"), Status::kNotFound);
  EXPECT_FALSE(p.is_open());
  CanFrame f;
  EXPECT_FALSE(p.receive(&f));
  EXPECT_EQ(p.send(f), Status::kInvalidArgument) << "send on a port that is not open";
}

TEST(SocketCanPort, OpenRejectsBadArguments) {
  SocketCanPort p;
  EXPECT_EQ(p.open(nullptr), Status::kInvalidArgument);
  EXPECT_EQ(p.open(""), Status::kInvalidArgument);
  EXPECT_EQ(p.open("an-interface-name-too-long"), Status::kInvalidArgument);
  CanFilter many[SocketCanPort::kMaxFilters + 1]{};
  EXPECT_EQ(p.open(iface(), many, SocketCanPort::kMaxFilters + 1), Status::kInvalidArgument);
  const CanFilter wide{0x800, 0x7FF, false};  // 12-bit id in an 11-bit filter
  EXPECT_EQ(p.open(iface(), &wide, 1), Status::kInvalidArgument);
  EXPECT_EQ(p.open(iface(), nullptr, 1), Status::kInvalidArgument);
}

TEST(SocketCanPortState, FollowsErrorFrameClasses) {
  EXPECT_EQ(next_bus_state(CanBusState::kActive, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING), CanBusState::kActive);
  EXPECT_EQ(next_bus_state(CanBusState::kActive, CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE), CanBusState::kPassive);
  EXPECT_EQ(next_bus_state(CanBusState::kActive, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE), CanBusState::kPassive);
  EXPECT_EQ(next_bus_state(CanBusState::kPassive, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_WARNING), CanBusState::kActive)
      << "passive -> warning is back to error-active";
  EXPECT_EQ(next_bus_state(CanBusState::kPassive, CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE), CanBusState::kActive);
  EXPECT_EQ(next_bus_state(CanBusState::kPassive, CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW), CanBusState::kPassive)
      << "an overflow report says nothing about the error counters";
  EXPECT_EQ(next_bus_state(CanBusState::kPassive, CAN_ERR_BUSOFF | CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE), CanBusState::kBusOff);
  EXPECT_EQ(next_bus_state(CanBusState::kBusOff, CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW), CanBusState::kBusOff);
  EXPECT_EQ(next_bus_state(CanBusState::kBusOff, CAN_ERR_RESTARTED, 0), CanBusState::kActive);
}

// Two ports (and optionally a filtered third) on the interface under test; skips without it.
class OnInterface : public ::testing::Test {
 protected:
  void SetUp() override {
    const Status s = a_.open(iface());
    if (s != Status::kOk) {
      GTEST_SKIP() << "no usable CAN interface '" << iface() << "' (" << to_string(s)
                   << "); run under scripts/vm_can.sh or set RVP_CAN_IFACE";
    }
    ASSERT_EQ(b_.open(iface()), Status::kOk);
  }

  SocketCanPort a_;
  SocketCanPort b_;
};

TEST_F(OnInterface, ExchangesStandardAndExtendedFramesByteExactly) {
  for (bool extended : {false, true}) {
    for (uint8_t len = 0; len <= 8; ++len) {
      const uint32_t id = extended ? 0x1ABCDE00u + len : 0x700u + len;
      const CanFrame sent = make_frame(id, extended, len, static_cast<uint8_t>(len + (extended ? 9 : 0)));
      ASSERT_EQ(a_.send(sent), Status::kOk);
      CanFrame got;
      std::memset(got.data, 0xEE, sizeof got.data);  // stale bytes the port must clear
      ASSERT_TRUE(take(b_, &got)) << "len " << int{len} << " extended " << extended;
      expect_same(sent, got);
      // And back, so both directions of the same socket pair are covered.
      ASSERT_EQ(b_.send(got), Status::kOk);
      CanFrame echo;
      ASSERT_TRUE(take(a_, &echo));
      expect_same(sent, echo);
    }
  }
  // The widest ids of each format survive; a port does not receive its own frames.
  for (const CanFrame& edge : {make_frame(0x7FF, false, 8, 1), make_frame(0x1FFFFFFF, true, 8, 2), make_frame(0, true, 1, 3)}) {
    ASSERT_EQ(a_.send(edge), Status::kOk);
    CanFrame got;
    ASSERT_TRUE(take(b_, &got));
    expect_same(edge, got);
  }
  CanFrame none;
  EXPECT_FALSE(a_.receive(&none));
}

TEST_F(OnInterface, FilterAcceptsOnlyItsIds) {
  const CanFilter filters[] = {{0x120, 0x7F0, false}, {0x18DA00F1, 0x1FFFFFFF, true}};
  SocketCanPort c;
  ASSERT_EQ(c.open(iface(), filters, 2), Status::kOk);
  const CanFrame others[] = {make_frame(0x130, false, 2, 1),     make_frame(0x123, true, 2, 2),
                             make_frame(0x18DA00F2, true, 2, 3), make_frame(0x0F1, false, 2, 4)};
  const CanFrame wanted[] = {make_frame(0x12F, false, 3, 5), make_frame(0x18DA00F1, true, 4, 6)};
  for (const CanFrame& f : others) {
    ASSERT_EQ(a_.send(f), Status::kOk);
  }
  for (const CanFrame& f : wanted) {
    ASSERT_EQ(a_.send(f), Status::kOk);
  }
  // One sender's frames arrive in order, so the wanted ones (sent last) are the first c sees.
  for (const CanFrame& f : wanted) {
    CanFrame got;
    ASSERT_TRUE(take(c, &got));
    expect_same(f, got);
  }
  CanFrame extra;
  EXPECT_FALSE(c.receive(&extra)) << "a filtered-out frame got through: id " << extra.id;
  // The unfiltered port saw all six.
  int seen = 0;
  while (take(b_, &extra)) {
    ++seen;
    if (seen == 6) break;
  }
  EXPECT_EQ(seen, 6);
}

TEST_F(OnInterface, EmptyReceiveReturnsAtOnce) {
  CanFrame f;
  EXPECT_FALSE(b_.receive(&f));
  EXPECT_FALSE(b_.wait_readable(1000)) << "nothing was sent";
  EXPECT_FALSE(b_.receive(&f));
}

TEST_F(OnInterface, SendRejectsInvalidFrames) {
  CanFrame f = make_frame(0x100, false, 8, 1);
  f.len = 9;
  EXPECT_EQ(a_.send(f), Status::kInvalidArgument);
  EXPECT_EQ(a_.send(make_frame(0x800, false, 1, 1)), Status::kInvalidArgument) << "12-bit standard id";
  EXPECT_EQ(a_.send(make_frame(0x20000000, true, 1, 1)), Status::kInvalidArgument) << "30-bit extended id";
  CanFrame none;
  EXPECT_FALSE(b_.wait_readable(1000)) << "a rejected frame reached the bus";
  EXPECT_FALSE(b_.receive(&none));
}

// The sender outruns a receiver that does not read: the kernel drops frames (counted in dropped())
// or the sender gets kNoSpace; nothing blocks, and what does arrive is in order.
TEST_F(OnInterface, FloodWithoutReadingDropsButNeverBlocks) {
  constexpr uint32_t kFrames = 20000;
  uint32_t accepted = 0;
  uint32_t refused = 0;
  for (uint32_t i = 0; i < kFrames; ++i) {
    CanFrame f = make_frame(0x321, false, 4, 0);
    std::memcpy(f.data, &accepted, 4);
    const Status s = a_.send(f);
    ASSERT_TRUE(s == Status::kOk || s == Status::kNoSpace) << to_string(s);
    (s == Status::kOk ? accepted : refused) += 1;
  }
  uint32_t received = 0;
  uint32_t last = 0;
  CanFrame got;
  while (b_.wait_readable(200000) && b_.receive(&got)) {
    uint32_t n = 0;
    std::memcpy(&n, got.data, 4);
    if (received > 0) {
      ASSERT_GT(n, last) << "frames arrived out of order";
    }
    last = n;
    ++received;
  }
  // The kernel reports drops with the next frame it does queue: one more frame, once there is room.
  const CanFrame marker = make_frame(0x322, false, 1, 9);
  ASSERT_EQ(a_.send(marker), Status::kOk);
  ASSERT_TRUE(take(b_, &got));
  expect_same(marker, got);
  std::printf("flood: %u sent, %u refused (kNoSpace), %u received, %u dropped by the kernel\n", accepted, refused,
              received, b_.dropped());
  RecordProperty("received", static_cast<int>(received));
  EXPECT_GT(received, 0u);
  EXPECT_TRUE(received < accepted || refused > 0) << "neither a drop nor kNoSpace: the flood was too small";
  if (!full_support(b_)) {
    GTEST_SKIP() << "emulated sockets count no drops";
  }
  EXPECT_LE(received + b_.dropped(), accepted);
  if (received < accepted) {
    EXPECT_GT(b_.dropped(), 0u) << "frames were lost but dropped() did not count them";
  }
}

// Error frames are injected with a raw socket (vcan passes them on like any frame), as a
// controller driver would raise them.
class ErrorInjector {
 public:
  explicit ErrorInjector(const char* ifname) {
    fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_CLOEXEC, CAN_RAW);
    sockaddr_can addr{};
    addr.can_family = AF_CAN;
    addr.can_ifindex = static_cast<int>(::if_nametoindex(ifname));
    if (fd_ >= 0 && ::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~ErrorInjector() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  bool inject(uint32_t error_class, uint8_t controller_status) {
    can_frame f{};
    f.can_id = CAN_ERR_FLAG | error_class;
    f.can_dlc = CAN_ERR_DLC;
    f.data[1] = controller_status;
    return ::send(fd_, &f, sizeof f, 0) == static_cast<ssize_t>(sizeof f);
  }

 private:
  int fd_{-1};
};

// Polls state() until it reads `want` (bounded: 5000 x 1 ms); returns the last state read.
CanBusState settle(const SocketCanPort& p, CanBusState want) {
  CanBusState s = p.state();
  for (int i = 0; i < 5000 && s != want; ++i) {
    ::usleep(1000);
    s = p.state();
  }
  return s;
}

TEST_F(OnInterface, ErrorFramesDriveStateAndAreNeverReceived) {
  if (!full_support(a_)) {
    GTEST_SKIP() << "emulated sockets deliver no error frames";
  }
  ErrorInjector inj(iface());
  ASSERT_TRUE(inj.ok());
  EXPECT_EQ(a_.state(), CanBusState::kActive);
  ASSERT_TRUE(inj.inject(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE));
  EXPECT_EQ(settle(a_, CanBusState::kPassive), CanBusState::kPassive);
  EXPECT_EQ(a_.send(make_frame(0x10, false, 1, 1)), Status::kOk) << "error-passive still sends";
  ASSERT_TRUE(inj.inject(CAN_ERR_BUSOFF, 0));
  EXPECT_EQ(settle(a_, CanBusState::kBusOff), CanBusState::kBusOff);
  EXPECT_EQ(a_.send(make_frame(0x11, false, 1, 2)), Status::kIoError) << "bus-off must not accept frames";
  ASSERT_TRUE(inj.inject(CAN_ERR_RESTARTED, 0));
  EXPECT_EQ(settle(a_, CanBusState::kActive), CanBusState::kActive);
  const CanFrame after = make_frame(0x12, false, 2, 3);
  EXPECT_EQ(a_.send(after), Status::kOk);
  // b saw the injected error frames' traffic too, but receive() hands out only the two data frames.
  CanFrame got;
  ASSERT_TRUE(take(b_, &got));
  expect_same(make_frame(0x10, false, 1, 1), got);
  ASSERT_TRUE(take(b_, &got));
  expect_same(after, got);
  EXPECT_FALSE(b_.receive(&got));
}

// An interface that exists but is down (vm_can.sh makes vcan2 so): open works, send is kIoError.
TEST(SocketCanPortDown, SendOnADownInterfaceIsIoError) {
  const char* env = std::getenv("RVP_CAN_DOWN_IFACE");
  const char* name = env != nullptr && env[0] != '\0' ? env : "vcan2";
  SocketCanPort p;
  const Status s = p.open(name);
  if (s != Status::kOk || interface_is_up(name)) {
    GTEST_SKIP() << "no CAN interface '" << name << "' that is down (" << to_string(s) << ")";
  }
  EXPECT_EQ(p.send(make_frame(0x55, false, 2, 1)), Status::kIoError);
  CanFrame f;
  EXPECT_FALSE(p.receive(&f));
}

}  // namespace
