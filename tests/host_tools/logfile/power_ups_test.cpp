// A card that holds several power-ups (storage appends across power cycles, each with a new boot
// id and a clock from 0): the log reader keeps them apart and reads the flight by default.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "host_tools/logfile/log_file.hpp"
#include "host_tools/logfile/memory_block_device.hpp"
#include "log.pb.h"
#include "storage/log_store.hpp"

namespace rvp::logfile {
namespace {

rvp::proto::LogRecord boot_record(uint32_t loop_rate_hz) {
  rvp::proto::LogRecord r;
  r.mutable_boot()->set_loop_rate_hz(loop_rate_hz);
  return r;
}

rvp::proto::LogRecord state_at(uint64_t t_us) {
  rvp::proto::LogRecord r;
  r.mutable_state()->set_t_us(t_us);
  return r;
}

rvp::proto::LogRecord arming_at(uint64_t t_us) {
  rvp::proto::LogRecord r;
  r.mutable_event()->set_t_us(t_us);
  r.mutable_event()->mutable_arm()->set_armed(true);
  return r;
}

// One power-up: mounts the store on the card (recovery picks the next boot id) and commits
// `records` in order.
void power_up(MemoryBlockDevice& card, const std::vector<rvp::proto::LogRecord>& records) {
  rvp::storage::StaticLogStore<2> store(card, rvp::storage::LogStoreConfig{});
  ASSERT_EQ(store.mount(), rvp::Status::kOk);
  for (const rvp::proto::LogRecord& r : records) {
    const std::string bytes = r.SerializeAsString();
    ASSERT_EQ(store.append(reinterpret_cast<const uint8_t*>(bytes.data()), static_cast<uint32_t>(bytes.size())),
              rvp::Status::kOk);
  }
  ASSERT_EQ(store.sync(), rvp::Status::kOk);
}

std::vector<uint64_t> state_times(const LogFile& log) {
  std::vector<uint64_t> t;
  for (const LogEntry& e : log.records) {
    if (e.record.has_state()) t.push_back(e.t_us);
  }
  return t;
}

// The flight (boot 1: armed, 400 Hz) and then the wreck powered up on the ground (boot 2: never
// armed, 50 Hz so its Boot record is told apart), whose clock restarts and interleaves in time.
MemoryBlockDevice flight_then_ground_power_up() {
  MemoryBlockDevice card(64);
  power_up(card, {boot_record(400), arming_at(500000), state_at(1000000), state_at(1500000), state_at(2000000)});
  power_up(card, {boot_record(50), state_at(1250000), state_at(1750000)});
  return card;
}

TEST(PowerUps, TheFlightIsReadByDefaultAndNotMixedWithALaterPowerUp) {
  const MemoryBlockDevice card = flight_then_ground_power_up();
  const LogFile log = decode_log_image(card.image(), "card");
  ASSERT_EQ(log.power_ups.size(), 2u);
  EXPECT_TRUE(log.power_ups[0].armed);
  EXPECT_FALSE(log.power_ups[1].armed);
  EXPECT_EQ(log.boot_id, log.power_ups[0].boot_id);
  EXPECT_EQ(state_times(log), (std::vector<uint64_t>{1000000, 1500000, 2000000}));
  EXPECT_EQ(log.boot.loop_rate_hz(), 400u) << "the selected power-up's Boot record";
  EXPECT_EQ(log.power_ups[1].records, 3u);
  EXPECT_EQ(log.power_ups[1].t_first_us, 0u);  // a Boot record without t_us
  EXPECT_EQ(log.power_ups[1].t_last_us, 1750000u);
}

TEST(PowerUps, AnotherPowerUpIsReadWhenAskedFor) {
  const MemoryBlockDevice card = flight_then_ground_power_up();
  LoadOptions opt;
  opt.pick_boot = true;
  opt.boot_id = decode_log_image(card.image(), "card").power_ups[1].boot_id;
  const LogFile log = decode_log_image(card.image(), "card", opt);
  EXPECT_EQ(state_times(log), (std::vector<uint64_t>{1250000, 1750000}));
  EXPECT_EQ(log.boot.loop_rate_hz(), 50u);
  opt.boot_id = 99;
  try {
    (void)decode_log_image(card.image(), "card", opt);
    FAIL() << "a boot id the card does not hold";
  } catch (const LogFileError& e) {
    EXPECT_NE(std::string(e.what()).find("no power-up with boot id 99"), std::string::npos) << e.what();
  }
}

TEST(PowerUps, OfTwoFlightsTheLastIsReadAndWithoutAnyTheLastPowerUp) {
  MemoryBlockDevice two_flights(64);
  power_up(two_flights, {boot_record(400), arming_at(500000), state_at(1000000)});
  power_up(two_flights, {boot_record(50), arming_at(700000), state_at(1200000)});
  EXPECT_EQ(state_times(decode_log_image(two_flights.image(), "card")), (std::vector<uint64_t>{1200000}));
  MemoryBlockDevice ground_only(64);
  power_up(ground_only, {boot_record(400), state_at(1000000)});
  power_up(ground_only, {boot_record(50), state_at(1200000)});
  EXPECT_EQ(state_times(decode_log_image(ground_only.image(), "card")), (std::vector<uint64_t>{1200000}));
}

}  // namespace
}  // namespace rvp::logfile
