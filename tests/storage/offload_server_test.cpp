// The offload protocol's frames and the vehicle's OffloadServer, on a simulated bus, with a test
// standing in for the host (the real host client is tested in tests/host_tools/offload).
#include "storage/offload_server.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "storage/crc32.hpp"
#include "storage/offload_protocol.hpp"
#include "storage/ram_block_device.hpp"
#include "tests/storage/sim_can_bus.hpp"

namespace rvp::storage::offload {
namespace {

std::vector<uint8_t> patterned_image(uint32_t sectors) {
  std::vector<uint8_t> img(sectors * kSectorBytes);
  uint32_t x = 0x12345678u;
  for (uint8_t& b : img) {
    x = x * 1664525u + 1013904223u;
    b = static_cast<uint8_t>(x >> 24);
  }
  return img;
}

TEST(OffloadProtocol, DataFramesCoverASectorExactlyOnce) {
  uint32_t sum = 0;
  for (uint32_t i = 0; i < kDataFramesPerSector; ++i) sum += data_bytes_in_frame(i);
  EXPECT_EQ(sum, kSectorBytes);
  EXPECT_EQ(kDataFramesPerSector, 86u);
}

TEST(OffloadProtocol, RequestsAndRepliesRoundTrip) {
  Request rq;
  ASSERT_TRUE(decode_request(encode_read_request(3, 0xFE, 0xA1B2C3D4u, 32), 3, &rq));
  EXPECT_EQ(rq.op, Op::kRead);
  EXPECT_EQ(rq.tag, 0xFE);
  EXPECT_EQ(rq.first_sector, 0xA1B2C3D4u);
  EXPECT_EQ(rq.count, 32);
  ASSERT_TRUE(decode_request(encode_digest_request(3, 7, 123456u), 3, &rq));
  EXPECT_EQ(rq.op, Op::kDigest);
  EXPECT_EQ(rq.digest_sectors, 123456u);
  Reply rp;
  ASSERT_TRUE(decode_reply(encode_info_reply(3, 9, 0xFFFFFFF0u), 3, &rp));
  EXPECT_EQ(rp.op, Op::kInfoReply);
  EXPECT_EQ(rp.version, kProtocolVersion);
  EXPECT_EQ(rp.sector_count, 0xFFFFFFF0u);
  ASSERT_TRUE(decode_reply(encode_error(3, 9, Op::kRead, Status::kIoError), 3, &rp));
  EXPECT_EQ(rp.failed_op, Op::kRead);
  EXPECT_EQ(rp.status, Status::kIoError);
  const std::vector<uint8_t> s = patterned_image(1);
  DataFrame d;
  ASSERT_TRUE(decode_data(encode_data(3, 5, 85, s.data()), 3, &d));
  EXPECT_EQ(d.index, 85);
  EXPECT_EQ(d.bytes[0], s[510]);
  EXPECT_EQ(d.bytes[1], s[511]);
  ASSERT_TRUE(decode_data(encode_trailer(3, 5, 0x12345, 0xCAFEBABEu), 3, &d));
  EXPECT_EQ(d.index, kTrailerIndex);
  EXPECT_EQ(d.crc, 0xCAFEBABEu);
  EXPECT_EQ(d.sector_low, 0x2345);
}

TEST(OffloadProtocol, RejectsFramesThatAreNotOurs) {
  hal::CanFrame f = encode_read_request(3, 1, 0, 4);
  Request rq;
  EXPECT_FALSE(decode_request(f, 4, &rq)) << "another node's request";
  hal::CanFrame g = f;
  g.extended = true;
  EXPECT_FALSE(decode_request(g, 3, &rq)) << "29-bit frames are DroneCAN's";
  g = f;
  g.len = 7;
  EXPECT_FALSE(decode_request(g, 3, &rq));
  g = f;
  g.data[6] = 0;
  EXPECT_FALSE(decode_request(g, 3, &rq)) << "a burst of 0 sectors";
  g.data[6] = kMaxBurstSectors + 1;
  EXPECT_FALSE(decode_request(g, 3, &rq));
  g = f;
  g.data[0] = 0x55;
  EXPECT_FALSE(decode_request(g, 3, &rq)) << "unknown opcode";
  DataFrame d;
  hal::CanFrame h = encode_trailer(3, 0, 0, 0);
  h.data[1] = 86;
  EXPECT_FALSE(decode_data(h, 3, &d)) << "data index past the sector";
  Reply rp;
  EXPECT_FALSE(decode_reply(encode_read_request(3, 1, 0, 4), 3, &rp)) << "a request on the reply id";
}

// A stand-in host on the bus: sends requests, collects what the server answers.
struct Rig {
  explicit Rig(uint32_t sectors, size_t vehicle_tx = 3)
      : image(patterned_image(sectors)),
        medium(image.data(), sectors),
        vehicle(bus.add_port(vehicle_tx, 8)),
        host(bus.add_port(3, 100000)),
        server(&medium, &vehicle, 2, sectors) {}
  void run(int polls) {
    for (int i = 0; i < polls; ++i) {
      server.poll();
      bus.step(4);
    }
  }
  std::vector<hal::CanFrame> take() {
    std::vector<hal::CanFrame> out;
    hal::CanFrame f;
    while (host.receive(&f)) out.push_back(f);
    return out;
  }
  std::vector<uint8_t> image;
  RamBlockDevice medium;
  test::SimCanBus bus;
  test::SimCanBus::Port& vehicle;
  test::SimCanBus::Port& host;
  OffloadServer server;
};

TEST(OffloadServer, StreamsABurstOfSectorsWithTheirCrcAndTags) {
  Rig r(10);
  ASSERT_EQ(r.host.send(encode_read_request(2, 40, 3, 2)), Status::kOk);
  r.run(200);
  const std::vector<hal::CanFrame> got = r.take();
  ASSERT_EQ(got.size(), 2 * (kDataFramesPerSector + 1));
  for (uint32_t k = 0; k < 2; ++k) {
    std::vector<uint8_t> sector;
    for (uint32_t i = 0; i <= kDataFramesPerSector; ++i) {
      DataFrame d;
      ASSERT_TRUE(decode_data(got[k * (kDataFramesPerSector + 1) + i], 2, &d));
      EXPECT_EQ(d.tag, 40 + k);
      if (i < kDataFramesPerSector) {
        EXPECT_EQ(d.index, i) << "frames in order";
        sector.insert(sector.end(), d.bytes, d.bytes + data_bytes_in_frame(i));
      } else {
        EXPECT_EQ(d.index, kTrailerIndex);
        EXPECT_EQ(d.sector_low, 3 + k);
        EXPECT_EQ(d.crc, crc32(sector.data(), sector.size()));
      }
    }
    const uint8_t* want = r.image.data() + (3 + k) * kSectorBytes;
    EXPECT_TRUE(std::equal(sector.begin(), sector.end(), want)) << "sector " << 3 + k;
  }
  EXPECT_FALSE(r.server.busy());
  EXPECT_EQ(r.server.stats().sectors_sent, 2u);
}

TEST(OffloadServer, AFullTransmitQueueDelaysFramesButSkipsNone) {
  Rig r(2, /*vehicle_tx=*/1);
  ASSERT_EQ(r.host.send(encode_read_request(2, 0, 0, 2)), Status::kOk);
  // The bus moves one frame per poll: almost every poll finds the queue full.
  for (int i = 0; i < 1000; ++i) {
    r.server.poll();
    r.bus.step(1);
  }
  EXPECT_GT(r.server.stats().send_refused, 100u);
  const std::vector<hal::CanFrame> got = r.take();
  ASSERT_EQ(got.size(), 2 * (kDataFramesPerSector + 1));
  for (uint32_t i = 0; i < got.size(); ++i) {
    DataFrame d;
    ASSERT_TRUE(decode_data(got[i], 2, &d));
    EXPECT_EQ(d.index, i % (kDataFramesPerSector + 1) == kDataFramesPerSector ? kTrailerIndex : i % (kDataFramesPerSector + 1));
  }
}

TEST(OffloadServer, BusOffHoldsTheStreamAndResumesItAfterRecovery) {
  Rig r(1);
  ASSERT_EQ(r.host.send(encode_read_request(2, 0, 0, 1)), Status::kOk);
  r.run(3);
  r.vehicle.set_bus_off(true);
  r.run(50);
  const size_t before = r.take().size();
  EXPECT_LT(before, kDataFramesPerSector + 1u);
  r.vehicle.set_bus_off(false);
  r.run(100);
  EXPECT_EQ(before + r.take().size(), kDataFramesPerSector + 1u) << "no frame lost or repeated";
}

TEST(OffloadServer, InfoDigestAndErrors) {
  Rig r(20);
  ASSERT_EQ(r.host.send(encode_info_request(2, 1)), Status::kOk);
  ASSERT_EQ(r.host.send(encode_digest_request(2, 2, 20)), Status::kOk);
  r.run(50);
  std::vector<hal::CanFrame> got = r.take();
  // The DIGEST replaced the INFO only if it arrived before the INFO reply went out; here the
  // requests are taken in one poll, so only the DIGEST is answered.
  ASSERT_FALSE(got.empty());
  Reply rp;
  ASSERT_TRUE(decode_reply(got.back(), 2, &rp));
  EXPECT_EQ(rp.op, Op::kDigestReply);
  EXPECT_EQ(rp.crc, crc32(r.image.data(), r.image.size()));
  ASSERT_EQ(r.host.send(encode_info_request(2, 3)), Status::kOk);
  r.run(5);
  got = r.take();
  ASSERT_EQ(got.size(), 1u);
  ASSERT_TRUE(decode_reply(got[0], 2, &rp));
  EXPECT_EQ(rp.sector_count, 20u);
  EXPECT_EQ(rp.tag, 3);
  ASSERT_EQ(r.host.send(encode_read_request(2, 4, 19, 2)), Status::kOk);
  ASSERT_EQ(r.host.send(encode_digest_request(2, 5, 21)), Status::kOk);
  r.run(5);
  got = r.take();
  ASSERT_EQ(got.size(), 1u) << "the READ past the end was replaced by the DIGEST before it was answered";
  ASSERT_TRUE(decode_reply(got[0], 2, &rp));
  EXPECT_EQ(rp.op, Op::kError);
  EXPECT_EQ(rp.failed_op, Op::kDigest);
  EXPECT_EQ(rp.status, Status::kInvalidArgument);
  ASSERT_EQ(r.host.send(encode_read_request(2, 6, 19, 2)), Status::kOk);
  r.run(5);
  got = r.take();
  ASSERT_EQ(got.size(), 1u);
  ASSERT_TRUE(decode_reply(got[0], 2, &rp));
  EXPECT_EQ(rp.failed_op, Op::kRead);
  EXPECT_EQ(rp.tag, 6);
}

// A card whose read of one sector fails (a worn block), the others as a RamBlockDevice.
class OneBadSector final : public hal::BlockDevice {
 public:
  OneBadSector(RamBlockDevice& inner, uint32_t bad) : inner_(inner), bad_(bad) {}
  uint32_t sector_count() const noexcept override { return inner_.sector_count(); }
  uint32_t preferred_write_sectors() const noexcept override { return inner_.preferred_write_sectors(); }
  Status read(uint32_t first, uint8_t* dst, uint32_t count) noexcept override {
    if (first <= bad_ && bad_ < first + count) return Status::kIoError;
    return inner_.read(first, dst, count);
  }
  Status write(uint32_t first, const uint8_t* src, uint32_t count) noexcept override {
    return inner_.write(first, src, count);
  }
  Status sync() noexcept override { return inner_.sync(); }

 private:
  RamBlockDevice& inner_;
  uint32_t bad_;
};

TEST(OffloadServer, AReadFailingMidBurstIsAnsweredWithTheRequestsTag) {
  // The host matches an ERROR to the request it waits on by its tag (OFFLOAD.md §4): sector 5,
  // the third of a burst from 3 tagged 40, fails; the ERROR must say 40, not 42 (that sector's
  // data tag), or the host would ignore it and only learn of the failure after its timeout.
  std::vector<uint8_t> image = patterned_image(10);
  RamBlockDevice ram(image.data(), 10);
  OneBadSector medium(ram, 5);
  test::SimCanBus bus;
  test::SimCanBus::Port& vehicle = bus.add_port(3, 8);
  test::SimCanBus::Port& host = bus.add_port(3, 100000);
  OffloadServer server(&medium, &vehicle, 2, 10);
  ASSERT_EQ(host.send(encode_read_request(2, 40, 3, 4)), Status::kOk);
  for (int i = 0; i < 400; ++i) {
    server.poll();
    bus.step(4);
  }
  std::vector<hal::CanFrame> got;
  hal::CanFrame f;
  while (host.receive(&f)) got.push_back(f);
  ASSERT_EQ(got.size(), 2 * (kDataFramesPerSector + 1) + 1) << "sectors 3 and 4, then the ERROR";
  Reply rp;
  ASSERT_TRUE(decode_reply(got.back(), 2, &rp));
  EXPECT_EQ(rp.op, Op::kError);
  EXPECT_EQ(rp.failed_op, Op::kRead);
  EXPECT_EQ(rp.status, Status::kIoError);
  EXPECT_EQ(rp.tag, 40);
  EXPECT_EQ(server.stats().read_errors, 1u);
}

TEST(OffloadServer, AReadCanStartLateInItsFirstSector) {
  Rig r(3);
  ASSERT_EQ(r.host.send(encode_read_request(2, 7, 1, 2, 80)), Status::kOk);
  r.run(100);
  const std::vector<hal::CanFrame> got = r.take();
  // Frames 80..85 and the trailer of sector 1, then all of sector 2.
  ASSERT_EQ(got.size(), (kDataFramesPerSector - 80 + 1) + (kDataFramesPerSector + 1));
  DataFrame d;
  ASSERT_TRUE(decode_data(got[0], 2, &d));
  EXPECT_EQ(d.index, 80);
  EXPECT_EQ(d.bytes[0], r.image[512 + 480]);
  ASSERT_TRUE(decode_data(got[6], 2, &d));
  EXPECT_EQ(d.index, kTrailerIndex);
  EXPECT_EQ(d.crc, crc32(r.image.data() + 512, 512)) << "the trailer covers the whole sector";
  ASSERT_TRUE(decode_data(got[7], 2, &d));
  EXPECT_EQ(d.index, 0);
  EXPECT_EQ(d.tag, 8);
  ASSERT_EQ(r.host.send(encode_read_request(2, 9, 0, 1, kDataFramesPerSector)), Status::kOk);
  r.run(10);
  ASSERT_EQ(r.take().size(), 1u) << "first frame 86: the trailer alone";
}

TEST(OffloadServer, ANewRequestReplacesTheBurstInProgress) {
  Rig r(40);
  ASSERT_EQ(r.host.send(encode_read_request(2, 10, 0, 30)), Status::kOk);
  r.run(10);
  ASSERT_EQ(r.host.send(encode_read_request(2, 100, 35, 1)), Status::kOk);
  r.run(400);
  const std::vector<hal::CanFrame> got = r.take();
  DataFrame d;
  ASSERT_TRUE(decode_data(got.back(), 2, &d));
  EXPECT_EQ(d.tag, 100);
  EXPECT_EQ(d.sector_low, 35);
  EXPECT_LT(got.size(), 5 * (kDataFramesPerSector + 1)) << "the old burst stopped";
}

TEST(OffloadServer, OtherTrafficOnTheBusIsIgnored) {
  Rig r(4);
  hal::CanFrame other = encode_read_request(3, 0, 0, 1);  // node 3's request
  ASSERT_EQ(r.host.send(other), Status::kOk);
  hal::CanFrame dronecan;
  dronecan.id = 0x1E0A2B01;
  dronecan.extended = true;
  dronecan.len = 8;
  ASSERT_EQ(r.host.send(dronecan), Status::kOk);
  r.run(20);
  EXPECT_TRUE(r.take().empty());
  EXPECT_EQ(r.server.stats().requests, 0u);
}

}  // namespace
}  // namespace rvp::storage::offload
