// The parallel executor gives the same bits for the same policy, whatever the thread count
// and completion order.
#include "host_tools/replay/replay_executor.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/host_tools/replay/synthetic_input.hpp"

namespace rvp::replay {
namespace {

std::vector<ReplayPolicy> policies() {
  std::vector<ReplayPolicy> ps(7);
  ps[1].disabled_events = {3};
  ps[2].disabled_events = {4};
  ps[3].disturbances = false;
  ps[4].sync_every = 2;
  ps[5].thresholds["PSC_VELXY_P"] = 1.0f;
  ps[6] = ps[0];  // the same policy twice
  return ps;
}

TEST(ReplayExecutor, SameBitsForAnyThreadCount) {
  const ReplayInput in = testing::quad_mission_input(11.0);
  const std::vector<ReplayPolicy> ps = policies();
  const std::vector<ReplayOutcome> one = replay_all(in, ps, {}, 1);
  ASSERT_EQ(one.size(), ps.size());
  for (unsigned threads : {2u, 3u, 7u}) {
    const std::vector<ReplayOutcome> many = replay_all(in, ps, {}, threads);
    ASSERT_EQ(many.size(), ps.size());
    for (size_t i = 0; i < ps.size(); ++i) {
      EXPECT_EQ(many[i].digest, one[i].digest) << "policy " << i << " threads " << threads;
      EXPECT_EQ(many[i].policy, to_string(ps[i]));
      ASSERT_EQ(many[i].trace.size(), one[i].trace.size());
      EXPECT_EQ(0, std::memcmp(&many[i].trace.back().state, &one[i].trace.back().state,
                               sizeof(rvp::core::VehicleState)));
    }
  }
  EXPECT_EQ(one[6].digest, one[0].digest);
  // The policies do change the replay (otherwise equal digests would prove nothing).
  EXPECT_NE(one[1].digest, one[0].digest);
  EXPECT_NE(one[3].digest, one[0].digest);
  EXPECT_NE(one[5].digest, one[0].digest);
}

TEST(ReplayExecutor, RethrowsAReplayError) {
  const ReplayInput in = testing::passive_rover_input(0.5);
  std::vector<ReplayPolicy> ps(3);
  ps[1].controller_variant = "bogus";
  EXPECT_THROW(replay_all(in, ps, {}, 2), std::invalid_argument);
}

}  // namespace
}  // namespace rvp::replay
