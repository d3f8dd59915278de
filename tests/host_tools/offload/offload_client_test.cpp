// Vehicle OffloadServer <-> host OffloadClient over a simulated CAN bus: the pulled image must be
// the medium byte for byte through frame loss, bus-off, a receiver restart mid-transfer (with a
// torn file tail) and a receiver that cannot keep up; and it must refuse what it cannot verify.
#include "host_tools/offload/offload_client.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "storage/offload_server.hpp"
#include "storage/ram_block_device.hpp"
#include "tests/storage/sim_can_bus.hpp"

namespace rvp::offload {
namespace {

namespace so = rvp::storage::offload;
constexpr uint8_t kNode = 5;
constexpr uint64_t kStepUs = 125;  // one classic frame at 1 Mbit/s, roughly

std::vector<uint8_t> patterned_image(uint32_t sectors, uint32_t seed) {
  std::vector<uint8_t> img(sectors * so::kSectorBytes);
  uint32_t x = seed;
  for (uint8_t& b : img) {
    x = x * 1103515245u + 12345u;
    b = static_cast<uint8_t>(x >> 16);
  }
  return img;
}

// The vehicle (a RAM medium behind an OffloadServer) and the host's port on one bus.
struct Vehicle {
  Vehicle(test::SimCanBus& bus, uint32_t sectors, uint32_t seed)
      : image(patterned_image(sectors, seed)),
        medium(image.data(), sectors),
        port(bus.add_port(3, 6)),  // bxCAN: 3 mailboxes, 2 x 3 FIFO entries
        server(&medium, &port, kNode, sectors) {}
  std::vector<uint8_t> image;
  storage::RamBlockDevice medium;
  test::SimCanBus::Port& port;
  so::OffloadServer server;
};

// Runs until the client is done or `max_steps` pass; `each` is called every step.
template <typename Each>
uint64_t run(test::SimCanBus& bus, Vehicle& v, OffloadClient& c, uint64_t max_steps, Each each,
             uint64_t* now_us) {
  uint64_t steps = 0;
  for (; steps < max_steps && !c.done(); ++steps) {
    each(steps);
    v.server.poll();
    bus.step(1);
    c.poll(*now_us);
    *now_us += kStepUs;
  }
  return steps;
}

uint64_t run(test::SimCanBus& bus, Vehicle& v, OffloadClient& c, uint64_t max_steps, uint64_t* now_us) {
  return run(bus, v, c, max_steps, [](uint64_t) {}, now_us);
}

OffloadClientConfig config() {
  OffloadClientConfig cfg;
  cfg.node = kNode;
  return cfg;
}

TEST(OffloadClient, PullsTheMediumByteForByteOnACleanBus) {
  test::SimCanBus bus;
  Vehicle v(bus, 300, 1);
  auto& host = bus.add_port(3, 4096);
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  run(bus, v, c, 2000000, &now);
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(sink.bytes(), v.image);
  EXPECT_EQ(c.progress().retries, 0u);
  EXPECT_EQ(c.progress().sectors_failed, 0u);
  // Efficiency: 87 frames per sector, plus one request per burst and the INFO / DIGEST pairs.
  EXPECT_LT(bus.frames_on_wire(), 300u * 87u + 300u / 16u + 30u);
}

TEST(OffloadClient, SurvivesRandomFrameLoss) {
  for (const double p : {0.001, 0.01, 0.05}) {
    test::SimCanBus bus(static_cast<uint64_t>(p * 1e6));
    bus.set_drop_probability(p);
    Vehicle v(bus, 120, 2);
    auto& host = bus.add_port(3, 4096);
    MemorySectorSink sink;
    OffloadClientConfig cfg = config();
    cfg.burst_sectors = 8;
    OffloadClient c(&host, &sink, cfg);
    uint64_t now = 0;
    run(bus, v, c, 5000000, &now);
    ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << "loss " << p << ": " << c.error();
    EXPECT_EQ(sink.bytes(), v.image) << "loss " << p;
    EXPECT_GT(bus.frames_dropped(), 0u);
    EXPECT_GT(c.progress().retries, 0u) << "loss " << p;
  }
}

TEST(OffloadClient, RidesOutTheVehicleGoingBusOff) {
  test::SimCanBus bus;
  Vehicle v(bus, 64, 3);
  auto& host = bus.add_port(3, 4096);
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  // Three bus-off spells of 0.05, 0.4 and 2 s (the last longer than the data timeout).
  run(bus, v, c, 3000000, [&](uint64_t s) {
        if (s == 5000 || s == 15000 || s == 30000) v.port.set_bus_off(true);
        if (s == 5400 || s == 18200 || s == 46000) v.port.set_bus_off(false);
      }, &now);
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(sink.bytes(), v.image);
  EXPECT_GT(v.server.stats().send_refused, 0u);
}

TEST(OffloadClient, ASlowReceiverLosesFramesButNotSectors) {
  test::SimCanBus bus;
  Vehicle v(bus, 40, 4);
  auto& host = bus.add_port(3, 16);  // a small socket buffer...
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  uint64_t steps = 0;
  // ...read only every 20th step, so it overflows.
  while (!c.done() && steps < 5000000) {
    v.server.poll();
    bus.step(1);
    if (steps % 20 == 0) c.poll(now);
    now += kStepUs;
    ++steps;
  }
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(sink.bytes(), v.image);
  EXPECT_GT(host.rx_overflows(), 0u);
}

TEST(OffloadClient, AStalledReaderMakesTheBurstShrinkUntilItFitsItsBuffer) {
  test::SimCanBus bus;
  Vehicle v(bus, 200, 8);
  auto& host = bus.add_port(3, 300);  // room for 3 sectors' frames
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  for (uint64_t step = 0; !c.done() && step < 20000000; ++step) {
    v.server.poll();
    bus.step(1);
    if (step % 400 == 0) c.poll(now);  // a busy host: it reads its socket every 50 ms only
    now += kStepUs;
  }
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(sink.bytes(), v.image);
  EXPECT_LE(c.progress().min_burst_sectors, 3u) << "a 16-sector burst (1392 frames) cannot fit";
  // Once small enough, little is lost: the wire carries less than twice the image's frames.
  EXPECT_LT(bus.frames_on_wire(), 2u * 200u * 87u);
}

class OffloadClientFile : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (std::filesystem::temp_directory_path() /
             ("rvp_offload_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".img"))
                .string();
    std::filesystem::remove(path_);
  }
  void TearDown() override { std::filesystem::remove(path_); }
  std::vector<uint8_t> file_bytes() const {
    std::ifstream in(path_, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
  }
  std::string path_;
};

TEST_F(OffloadClientFile, AReceiverRestartedMidTransferResumesWhereItStopped) {
  test::SimCanBus bus;
  Vehicle v(bus, 200, 5);
  auto& host = bus.add_port(3, 4096);
  uint64_t now = 0;
  uint32_t kept = 0;
  {
    FileSectorSink sink(path_, /*resume=*/false);
    OffloadClient c(&host, &sink, config());
    while (!c.done() && c.progress().have_sectors < 90) {
      v.server.poll();
      bus.step(1);
      c.poll(now);
      now += kStepUs;
    }
    kept = c.progress().have_sectors;
    sink.flush();
  }  // the receiver dies here, mid-burst
  {
    std::ofstream torn(path_, std::ios::binary | std::ios::app);
    torn << std::string(200, 'x');  // and its last write was torn
  }
  const uint64_t wire_before = bus.frames_on_wire();
  FileSectorSink sink(path_, /*resume=*/true);
  EXPECT_EQ(sink.sectors(), kept) << "the torn tail is cut";
  OffloadClient c(&host, &sink, config());
  run(bus, v, c, 3000000, &now);
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(c.progress().resumed_from, kept);
  EXPECT_FALSE(c.progress().prefix_rejected);
  EXPECT_EQ(file_bytes(), v.image);
  // Only the rest was transferred (the abandoned burst's tail still drains at first).
  EXPECT_LT(bus.frames_on_wire() - wire_before, (200u - kept + 20u) * 87u);
}

TEST_F(OffloadClientFile, AFileFromAnotherVehicleIsNotTakenAsAPrefix) {
  test::SimCanBus bus;
  Vehicle v(bus, 50, 6);
  auto& host = bus.add_port(3, 4096);
  const std::vector<uint8_t> other = patterned_image(20, 99);
  {
    std::ofstream out(path_, std::ios::binary);
    out.write(reinterpret_cast<const char*>(other.data()), static_cast<std::streamsize>(other.size()));
  }
  uint64_t now = 0;
  {
    // The file may be the only copy of that other flight: the pull fails and leaves it as it was.
    FileSectorSink sink(path_, /*resume=*/true);
    OffloadClient c(&host, &sink, config());
    run(bus, v, c, 2000000, &now);
    ASSERT_EQ(c.phase(), OffloadClient::Phase::kFailed);
    EXPECT_TRUE(c.progress().prefix_rejected);
    EXPECT_NE(c.error().find("not a prefix of this vehicle's medium"), std::string::npos) << c.error();
    EXPECT_NE(c.error().find("--fresh"), std::string::npos) << c.error();
  }
  EXPECT_EQ(file_bytes(), other);
  // Overwriting is the user's explicit choice (`--fresh` opens the sink empty).
  FileSectorSink sink(path_, /*resume=*/false);
  OffloadClient c(&host, &sink, config());
  run(bus, v, c, 2000000, &now);
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kDone) << c.error();
  EXPECT_EQ(c.progress().resumed_from, 0u);
  EXPECT_EQ(file_bytes(), v.image);
}

TEST_F(OffloadClientFile, AFileLongerThanTheVehiclesMediumIsLeftUntouched) {
  test::SimCanBus bus;
  Vehicle v(bus, 10, 6);
  auto& host = bus.add_port(3, 4096);
  const std::vector<uint8_t> longer = patterned_image(30, 6);  // 30 sectors, the vehicle has 10
  {
    std::ofstream out(path_, std::ios::binary);
    out.write(reinterpret_cast<const char*>(longer.data()), static_cast<std::streamsize>(longer.size()));
  }
  {
    FileSectorSink sink(path_, /*resume=*/true);
    OffloadClient c(&host, &sink, config());
    uint64_t now = 0;
    run(bus, v, c, 2000000, &now);
    ASSERT_EQ(c.phase(), OffloadClient::Phase::kFailed);
    EXPECT_TRUE(c.progress().prefix_rejected);
    EXPECT_NE(c.error().find("has only 10"), std::string::npos) << c.error();
  }
  EXPECT_EQ(file_bytes(), longer);
}

TEST(OffloadClient, AMediumThatChangesDuringThePullFailsVerification) {
  test::SimCanBus bus;
  Vehicle v(bus, 40, 7);
  auto& host = bus.add_port(3, 4096);
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  run(bus, v, c, 2000000, [&](uint64_t) {
        if (c.progress().have_sectors == 30) v.image[5 * 512 + 7] ^= 0x40;  // the logger wrote on
      }, &now);
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kFailed);
  EXPECT_NE(c.error().find("changed during the pull"), std::string::npos) << c.error();
}

TEST(OffloadClient, NoVehicleGivesUpWithAClearError) {
  test::SimCanBus bus;
  auto& host = bus.add_port(3, 64);
  MemorySectorSink sink;
  OffloadClientConfig cfg = config();
  cfg.max_retries = 3;
  OffloadClient c(&host, &sink, cfg);
  uint64_t now = 0;
  for (int i = 0; i < 100000 && !c.done(); ++i) {
    bus.step(1);
    c.poll(now);
    now += 1000;
  }
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kFailed);
  EXPECT_NE(c.error().find("no answer from the vehicle (node 5)"), std::string::npos) << c.error();
  EXPECT_EQ(c.progress().retries, 4u);
}

// A medium whose reads fail from sector 10 on (a dying card).
class FailingMedium final : public hal::BlockDevice {
 public:
  uint32_t sector_count() const noexcept override { return 32; }
  uint32_t preferred_write_sectors() const noexcept override { return 1; }
  Status read(uint32_t first, uint8_t* dst, uint32_t count) noexcept override {
    if (first + count > 10) return Status::kIoError;
    for (uint32_t i = 0; i < count * 512; ++i) dst[i] = static_cast<uint8_t>(first + i);
    return Status::kOk;
  }
  Status write(uint32_t, const uint8_t*, uint32_t) noexcept override { return Status::kUnsupported; }
  Status sync() noexcept override { return Status::kOk; }
};

TEST(OffloadClient, AVehicleReadErrorEndsThePullWithTheVehiclesStatus) {
  test::SimCanBus bus;
  FailingMedium medium;
  auto& vport = bus.add_port(3, 6);
  so::OffloadServer server(&medium, &vport, kNode, 32);
  auto& host = bus.add_port(3, 4096);
  MemorySectorSink sink;
  OffloadClient c(&host, &sink, config());
  uint64_t now = 0;
  for (int i = 0; i < 2000000 && !c.done(); ++i) {
    server.poll();
    bus.step(1);
    c.poll(now);
    now += kStepUs;
  }
  ASSERT_EQ(c.phase(), OffloadClient::Phase::kFailed);
  EXPECT_NE(c.error().find("refused READ: I/O error"), std::string::npos) << c.error();
  // Sectors 0..9 arrived verified before the failing read: they stay, so a later pull resumes.
  ASSERT_EQ(c.progress().have_sectors, 10u);
  std::vector<uint8_t> sector9(512);
  ASSERT_EQ(medium.read(9, sector9.data(), 1), Status::kOk);
  EXPECT_TRUE(std::equal(sector9.begin(), sector9.end(), sink.bytes().begin() + 9 * 512));
}

}  // namespace
}  // namespace rvp::offload
