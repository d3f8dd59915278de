// The hex vectors in proto/SPEC.md ("Test vectors"), read from the file itself so that the SPEC
// and the code cannot drift: each is decoded with libprotobuf's delimited reader and its fields
// checked against the values the SPEC states, and our encoder must produce exactly those bytes.
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "core/proto/log_encoder.hpp"
#include "log.pb.h"

#ifndef RVP_PROTO_SPEC_PATH
#error "RVP_PROTO_SPEC_PATH must name proto/SPEC.md"
#endif

namespace {

namespace pb = rvp::core::pb;
namespace lp = rvp::proto;
using rvp::Status;

// "# vector: <name>" inside a fenced block, then whitespace-separated hex bytes up to the fence.
std::map<std::string, std::vector<uint8_t>> read_vectors() {
  std::ifstream in(RVP_PROTO_SPEC_PATH);
  EXPECT_TRUE(in.good()) << RVP_PROTO_SPEC_PATH;
  std::map<std::string, std::vector<uint8_t>> out;
  std::string line;
  std::string name;
  while (std::getline(in, line)) {
    const std::string tag = "# vector: ";
    if (line.rfind(tag, 0) == 0) {
      name = line.substr(tag.size());
      out[name];
      continue;
    }
    if (line.rfind("```", 0) == 0) {
      name.clear();
      continue;
    }
    if (name.empty()) continue;
    std::istringstream words(line);
    std::string w;
    while (words >> w) {
      EXPECT_EQ(w.size(), 2U) << name << ": " << w;
      out[name].push_back(static_cast<uint8_t>(std::stoul(w, nullptr, 16)));
    }
  }
  return out;
}

std::string hex(const uint8_t* p, size_t n) {
  std::ostringstream s;
  for (size_t i = 0; i < n; ++i) {
    s << std::hex << (p[i] >> 4U) << (p[i] & 15U) << ((i % 16U) == 15U ? "\n" : " ");
  }
  return s.str();
}

template <class Record>
void expect_encodes_to(const Record& r, const std::vector<uint8_t>& want) {
  uint8_t buf[pb::kMaxFramedRecordBytes];
  pb::Writer w(buf, sizeof(buf));
  ASSERT_EQ(pb::encode(r, w), Status::kOk);
  EXPECT_EQ(std::vector<uint8_t>(buf, buf + w.size()), want) << "ours:\n" << hex(buf, w.size());
}

lp::LogRecord decode(const std::vector<uint8_t>& bytes) {
  google::protobuf::io::ArrayInputStream in(bytes.data(), static_cast<int>(bytes.size()));
  lp::LogRecord rec;
  bool eof = false;
  EXPECT_TRUE(google::protobuf::util::ParseDelimitedFromZeroCopyStream(&rec, &in, &eof));
  lp::LogRecord extra;
  EXPECT_FALSE(google::protobuf::util::ParseDelimitedFromZeroCopyStream(&extra, &in, &eof));
  EXPECT_TRUE(eof) << "trailing bytes after the record";
  return rec;
}

class SpecVectors : public ::testing::Test {
 protected:
  std::vector<uint8_t> vec(const std::string& name) {
    static const auto all = read_vectors();
    const auto it = all.find(name);
    EXPECT_NE(it, all.end()) << "vector " << name << " missing from SPEC.md";
    return it == all.end() ? std::vector<uint8_t>{} : it->second;
  }
};

TEST_F(SpecVectors, Boot) {
  const auto bytes = vec("boot");
  pb::BootRecord r{};
  r.format_version = 1;
  r.vehicle = pb::VehicleType::kQuad;
  ASSERT_EQ(r.model_id.assign("quad-v1"), Status::kOk);
  r.model_digest = 0x0123456789ABCDEFULL;
  r.loop_rate_hz = 400;
  r.state_rate_hz = 2.0F;
  ASSERT_EQ(r.firmware_build.assign("rvplayer 0.1.0"), Status::kOk);
  r.boot_id = 7;
  r.t_us = 1500;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.has_boot());
  const lp::Boot& b = rec.boot();
  EXPECT_EQ(b.format_version(), 1U);
  EXPECT_EQ(b.vehicle(), lp::VEHICLE_QUAD);
  EXPECT_EQ(b.model_id(), "quad-v1");
  EXPECT_EQ(b.model_digest(), 0x0123456789ABCDEFULL);
  EXPECT_EQ(b.loop_rate_hz(), 400U);
  EXPECT_EQ(b.state_rate_hz(), 2.0F);
  EXPECT_EQ(b.firmware_build(), "rvplayer 0.1.0");
  EXPECT_EQ(b.boot_id(), 7U);
  EXPECT_EQ(b.t_us(), 1500U);

}

TEST_F(SpecVectors, State) {
  const auto bytes = vec("state");
  pb::StateRecord r{};
  r.t_us = 1000000;
  r.pos_ned_m[0] = 1.0F;
  r.pos_ned_m[1] = -2.0F;
  r.pos_ned_m[2] = -10.5F;
  r.vel_ned_mps[0] = 0.5F;
  r.euler_rad[2] = -0.0F;
  r.rates_body_radps[2] = 0.25F;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.has_state());
  const lp::State& s = rec.state();
  EXPECT_EQ(s.t_us(), 1000000U);
  ASSERT_EQ(s.pos_ned_m_size(), 3);
  EXPECT_EQ(s.pos_ned_m(0), 1.0F);
  EXPECT_EQ(s.pos_ned_m(1), -2.0F);
  EXPECT_EQ(s.pos_ned_m(2), -10.5F);
  ASSERT_EQ(s.vel_ned_mps_size(), 3);
  EXPECT_EQ(s.vel_ned_mps(0), 0.5F);
  ASSERT_EQ(s.euler_rad_size(), 3);
  EXPECT_TRUE(std::signbit(s.euler_rad(2)));  // -0.0 yaw survives
  ASSERT_EQ(s.rates_body_radps_size(), 3);
  EXPECT_EQ(s.rates_body_radps(2), 0.25F);

}

TEST_F(SpecVectors, Disturbance) {
  const auto bytes = vec("disturbance");
  pb::DisturbanceRecord r{};
  r.t_us = 1002500;
  r.lin_accel_ned_mps2[0] = 0.75F;
  r.ang_accel_body_radps2[1] = -4.0F;
  r.alpha = 1.0F;
  r.rate_hz = 400.0F;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.has_disturbance());
  const lp::Disturbance& d = rec.disturbance();
  EXPECT_EQ(d.t_us(), 1002500U);
  EXPECT_EQ(d.lin_accel_ned_mps2(0), 0.75F);
  EXPECT_EQ(d.ang_accel_body_radps2(1), -4.0F);
  EXPECT_EQ(d.alpha(), 1.0F);
  EXPECT_EQ(d.rate_hz(), 400.0F);
  EXPECT_EQ(d.pred_err_size(), 0);

}

TEST_F(SpecVectors, ParamSetEvent) {
  const auto bytes = vec("param_set");
  pb::EventRecord r{};
  r.t_us = 62000000;
  r.kind = pb::EventKind::kParamSet;
  ASSERT_EQ(r.param_set.name.assign("ATC_RAT_RLL_P"), Status::kOk);
  r.param_set.old_value = 0.125F;
  r.param_set.new_value = 2.5F;
  r.param_set.source = pb::EventSource::kGcs;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.has_event());
  ASSERT_TRUE(rec.event().has_param_set());
  const lp::ParamSetEvent& p = rec.event().param_set();
  EXPECT_EQ(rec.event().t_us(), 62000000U);
  EXPECT_EQ(p.name(), "ATC_RAT_RLL_P");
  EXPECT_EQ(p.old_value(), 0.125F);
  EXPECT_EQ(p.new_value(), 2.5F);
  EXPECT_EQ(p.source(), lp::SOURCE_GCS);

}

TEST_F(SpecVectors, MissionItemEvent) {
  const auto bytes = vec("mission_item");
  pb::EventRecord r{};
  r.t_us = 30000000;
  r.kind = pb::EventKind::kMissionItem;
  r.mission_item = pb::MissionItemEvent{};
  r.mission_item.seq = 2;
  r.mission_item.command = 16;
  r.mission_item.frame = 1;
  r.mission_item.x = 250000;
  r.mission_item.y = -125000;
  r.mission_item.z = -10.0F;
  r.mission_item.total = 5;
  r.mission_item.started = true;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.event().has_mission_item());
  const lp::MissionItemEvent& m = rec.event().mission_item();
  EXPECT_EQ(m.seq(), 2U);
  EXPECT_EQ(m.command(), 16U);
  EXPECT_EQ(m.frame(), 1U);
  EXPECT_EQ(m.x(), 250000);
  EXPECT_EQ(m.y(), -125000);
  EXPECT_EQ(m.z(), -10.0F);
  EXPECT_EQ(m.total(), 5U);
  EXPECT_TRUE(m.started());

}

TEST_F(SpecVectors, Gap) {
  const auto bytes = vec("gap");
  pb::GapRecord r{};
  r.t_first_us = 80000000;
  r.t_last_us = 80497500;
  r.reason = pb::GapReason::kStorageStall;
  r.disturbances = 200;
  r.raw_sensors = 200;
  expect_encodes_to(r, bytes);

  const lp::LogRecord rec = decode(bytes);
  ASSERT_TRUE(rec.has_gap());
  const lp::Gap& g = rec.gap();
  EXPECT_EQ(g.t_first_us(), 80000000U);
  EXPECT_EQ(g.t_last_us(), 80497500U);
  EXPECT_EQ(g.reason(), lp::GAP_STORAGE_STALL);
  EXPECT_EQ(g.disturbances(), 200U);
  EXPECT_EQ(g.raw_sensors(), 200U);
  EXPECT_EQ(g.events(), 0U);

}

}  // namespace
