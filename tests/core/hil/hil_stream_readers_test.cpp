// core/hil parsers: round trip through the encoders, and truncated / corrupt / inconsistent
// streams rejected (never trusted).
#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "core/hil/hil_inputs_reader.hpp"
#include "core/hil/little_endian.hpp"
#include "core/hil/sensor_stream_reader.hpp"

namespace rvp::core::hil {
namespace {

std::vector<uint8_t> sensor_stream(uint64_t count_field, int records) {
  std::vector<uint8_t> b(kSensorStreamHeaderBytes + kSensorStreamRecordBytes * static_cast<size_t>(records), 0);
  std::memcpy(b.data(), kSensorStreamMagic, 8);
  put_u16(&b[8], 1);
  put_u16(&b[10], 112);
  put_u16(&b[12], 1);
  put_u16(&b[14], 400);
  put_u64(&b[24], count_field);
  for (int i = 0; i < records; ++i) {
    uint8_t* r = &b[kSensorStreamHeaderBytes + kSensorStreamRecordBytes * static_cast<size_t>(i)];
    put_u64(r, static_cast<uint64_t>(i) * 2500u);
    put_f32(r + 68, 1.5f * static_cast<float>(i));  // baro
    r[32] = 3;                                       // gps fresh + fix
  }
  return b;
}

Status read_all_frames(const std::vector<uint8_t>& b, int* frames) {
  MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
  SensorStreamReader r(src);
  Status st = r.open();
  *frames = 0;
  if (!ok(st)) return st;
  SensorFrame f;
  while (ok(st = r.next(&f, nullptr))) {
    EXPECT_EQ(f.t_us, static_cast<uint64_t>(*frames) * 2500u);
    EXPECT_EQ(f.baro.alt_m, 1.5f * static_cast<float>(*frames));
    EXPECT_TRUE(f.gps.fresh && f.gps.has_fix);
    ++*frames;
  }
  return st;
}

TEST(SensorStreamReader, ReadsCountedStreamToTheEnd) {
  int n = 0;
  EXPECT_EQ(read_all_frames(sensor_stream(5, 5), &n), Status::kNotFound);
  EXPECT_EQ(n, 5);
}

TEST(SensorStreamReader, TruncatedCountedStreamIsCorrupt) {
  auto b = sensor_stream(5, 5);
  b.resize(b.size() - 7);
  int n = 0;
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  EXPECT_EQ(n, 4);
}

TEST(SensorStreamReader, UnfinishedStreamYieldsWholeRecords) {
  auto b = sensor_stream(0, 3);
  b.resize(b.size() - 10);
  int n = 0;
  EXPECT_EQ(read_all_frames(b, &n), Status::kNotFound);
  EXPECT_EQ(n, 2);
}

TEST(SensorStreamReader, TrailingBytesAfterCountAreCorrupt) {
  auto b = sensor_stream(2, 3);
  int n = 0;
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  EXPECT_EQ(n, 2);
}

TEST(SensorStreamReader, BadHeaderFieldsAndTimesRejected) {
  int n = 0;
  auto b = sensor_stream(3, 3);
  b[0] = 'X';
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  b = sensor_stream(3, 3);
  put_u16(&b[10], 111);
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  b = sensor_stream(3, 3);
  put_u16(&b[12], 7);
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  b = sensor_stream(3, 3);
  put_u64(&b[kSensorStreamHeaderBytes + 2 * kSensorStreamRecordBytes], 0);  // time goes back
  EXPECT_EQ(read_all_frames(b, &n), Status::kCorrupt);
  EXPECT_EQ(n, 2);
  std::vector<uint8_t> shorty(10, 0);
  EXPECT_EQ(read_all_frames(shorty, &n), Status::kCorrupt);
}

std::vector<uint8_t> hil_inputs(const std::vector<HilCommand>& cmds, uint32_t count_field) {
  HilConfig cfg;
  cfg.model.vehicle = pb::VehicleType::kQuad;
  cfg.model.quad.thrust_mps2 = 7.25f;
  cfg.model.e_max[4] = 0.5f;
  std::strcpy(cfg.firmware_build, "rvplayer test build");
  cfg.medium.sectors = 1234;
  uint8_t c[kHilConfigMaxBytes];
  const uint32_t clen = encode_hil_config(cfg, c, sizeof c);
  EXPECT_GT(clen, 0u);
  HilInputsHeader h{kHilInputsVersion, kHilCommandBytes, 1, 400, 42, clen, count_field};
  std::vector<uint8_t> b(kHilInputsHeaderBytes);
  encode_hil_inputs_header(h, b.data());
  b.insert(b.end(), c, c + clen);
  for (const HilCommand& k : cmds) {
    uint8_t r[kHilCommandBytes];
    encode_hil_command(k, r);
    b.insert(b.end(), r, r + kHilCommandBytes);
  }
  return b;
}

std::vector<HilCommand> some_commands() {
  std::vector<HilCommand> v(4);
  v[0].kind = HilCommandKind::kMissionItem;
  v[0].item = Mission::takeoff(10.0f);
  v[1].kind = HilCommandKind::kMissionLoad;
  v[1].index = 1;
  v[2].kind = HilCommandKind::kSetMode;
  std::strcpy(v[2].name, "AUTO");
  v[3].kind = HilCommandKind::kParamSet;
  v[3].tick = 400;
  v[3].t_us = 1000000;
  std::strcpy(v[3].name, "ATC_RAT_RLL_P");
  v[3].value = 0.2f;
  return v;
}

TEST(HilInputsReader, RoundTripsConfigAndCommands) {
  const auto b = hil_inputs(some_commands(), 4);
  MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
  HilInputsReader r(src);
  ASSERT_EQ(r.open(), Status::kOk);
  EXPECT_EQ(r.config().model.quad.thrust_mps2, 7.25f);
  EXPECT_EQ(r.config().model.e_max[4], 0.5f);
  EXPECT_STREQ(r.config().firmware_build, "rvplayer test build");
  EXPECT_EQ(r.config().medium.sectors, 1234u);
  HilCommand c;
  ASSERT_EQ(r.next(&c), Status::kOk);
  EXPECT_EQ(c.kind, HilCommandKind::kMissionItem);
  EXPECT_TRUE(c.item.here);
  EXPECT_EQ(c.item.alt_m, 10.0f);
  ASSERT_EQ(r.next(&c), Status::kOk);
  ASSERT_EQ(r.next(&c), Status::kOk);
  EXPECT_STREQ(c.name, "AUTO");
  ASSERT_EQ(r.next(&c), Status::kOk);
  EXPECT_STREQ(c.name, "ATC_RAT_RLL_P");
  EXPECT_EQ(c.value, 0.2f);
  EXPECT_EQ(c.tick, 400u);
  EXPECT_EQ(r.next(&c), Status::kNotFound);
}

// Every coefficient of both vehicles and every E_max must survive the config entry, each with a
// distinct value: fields that overlap in the layout (quad's once ran into the rover's) fail here.
TEST(HilConfigFormat, RoundTripsEveryModelField) {
  HilConfig cfg;
  cfg.model.vehicle = pb::VehicleType::kQuad;
  std::array<float, model::QuadCoefficients::kCount> q{};
  for (size_t i = 0; i < q.size(); ++i) q[i] = 1.0f + static_cast<float>(i);
  std::array<float, model::RoverCoefficients::kCount> r{};
  for (size_t i = 0; i < r.size(); ++i) r[i] = 100.0f + static_cast<float>(i);
  cfg.model.quad = model::QuadCoefficients::from_array(q);
  cfg.model.rover = model::RoverCoefficients::from_array(r);
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) cfg.model.e_max[i] = 200.0f + static_cast<float>(i);
  cfg.model.coeff_digest = 0x0123456789ABCDEFull;
  ASSERT_EQ(cfg.model.model_id.assign("quad-test", 9), Status::kOk);
  uint8_t c[kHilConfigMaxBytes];
  const uint32_t clen = encode_hil_config(cfg, c, sizeof c);
  ASSERT_GT(clen, 0u);
  HilConfig back;
  ASSERT_EQ(decode_hil_config(c, clen, &back), Status::kOk);
  EXPECT_EQ(back.model.quad.to_array(), q);
  EXPECT_EQ(back.model.rover.to_array(), r);
  for (uint32_t i = 0; i < kLoggedStateCount; ++i) EXPECT_EQ(back.model.e_max[i], cfg.model.e_max[i]) << i;
  EXPECT_EQ(back.model.coeff_digest, cfg.model.coeff_digest);
  EXPECT_EQ(back.model.model_id.size(), 9u);
}

TEST(HilInputsReader, TruncatedAndCorruptStreamsRejected) {
  HilCommand c;
  auto b = hil_inputs(some_commands(), 4);
  b.resize(b.size() - 1);
  {
    MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
    HilInputsReader r(src);
    ASSERT_EQ(r.open(), Status::kOk);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(r.next(&c), Status::kOk);
    EXPECT_EQ(r.next(&c), Status::kCorrupt);
  }
  auto cmds = some_commands();
  cmds[3].tick = 0;
  cmds[2].tick = 5;  // ticks decrease
  b = hil_inputs(cmds, 4);
  {
    MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
    HilInputsReader r(src);
    ASSERT_EQ(r.open(), Status::kOk);
    for (int i = 0; i < 3; ++i) ASSERT_EQ(r.next(&c), Status::kOk);
    EXPECT_EQ(r.next(&c), Status::kCorrupt);
  }
  b = hil_inputs(some_commands(), 4);
  b[kHilInputsHeaderBytes + 4] = 9;  // model entry: vehicle 9
  {
    MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
    HilInputsReader r(src);
    EXPECT_EQ(r.open(), Status::kCorrupt);
  }
  b = hil_inputs(some_commands(), 4);
  b.resize(kHilInputsHeaderBytes + 10);  // config cut short
  {
    MemoryByteSource src(b.data(), static_cast<uint32_t>(b.size()));
    HilInputsReader r(src);
    EXPECT_EQ(r.open(), Status::kCorrupt);
  }
}

TEST(HilCommandFormat, UnknownKindAndBadNamesRejected) {
  HilCommand c = some_commands()[3];
  uint8_t r[kHilCommandBytes];
  encode_hil_command(c, r);
  HilCommand out;
  EXPECT_EQ(decode_hil_command(r, &out), Status::kOk);
  r[16] = 99;
  EXPECT_EQ(decode_hil_command(r, &out), Status::kCorrupt);
  encode_hil_command(c, r);
  r[20] = 0x07;  // unprintable name char
  EXPECT_EQ(decode_hil_command(r, &out), Status::kCorrupt);
  encode_hil_command(c, r);
  r[20 + 14] = 'X';  // char after the NUL padding began
  EXPECT_EQ(decode_hil_command(r, &out), Status::kCorrupt);
}

}  // namespace
}  // namespace rvp::core::hil
