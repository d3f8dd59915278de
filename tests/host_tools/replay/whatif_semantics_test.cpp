// What-if semantics (host_tools/replay/whatif_semantics.hpp) as replay() applies them to every
// correction-synchronised replay, so a what-if tried by hand (`rvplayer replay --sync-source
// correction`) replays as the diagnosis' search does.
#include "host_tools/replay/whatif_semantics.hpp"

#include <gtest/gtest.h>

#include "host_tools/replay/replayer.hpp"
#include "tests/host_tools/replay/synthetic_input.hpp"

namespace rvp::replay {
namespace {

using testing::passive_rover_input;

// A passive rover pushed by a held 1 m/s/s disturbance from 1 s to the log's end at 2 s, replayed
// 1 s past the end.
ReplayInput pushed_to_the_end() {
  ReplayInput in = passive_rover_input(2.0);
  testing::push_disturbance_n(&in, 1000000, 1.0f);
  return in;
}

float vel_n_at(const ReplayOutcome& o, uint64_t t_us) {
  for (const ReplaySample& s : o.trace) {
    if (s.t_us >= t_us) return s.state.vel_ned_mps[0];
  }
  return -1.0f;
}

ReplayOptions past_the_end() {
  ReplayOptions o;
  o.extra_s = 1.0;
  o.stop_at_accident = false;
  return o;
}

TEST(WhatIfSemantics, AWhatIfOfALogEndingInItsAccidentHoldsNoDisturbancePastTheEnd) {
  ReplayInput in = pushed_to_the_end();
  in.accident.recorded_happened = true;
  in.accident.recorded_kind = "deviation";
  in.accident.recorded_t_s = 2.0;
  ReplayPolicy whatif;
  whatif.sync_source = SyncSource::kCorrection;
  const ReplayOutcome w = replay(in, whatif, past_the_end());
  const ReplayOutcome v = replay(in, ReplayPolicy{}, past_the_end());
  EXPECT_NEAR(vel_n_at(w, 2000000), 1.0f, 0.03f);
  EXPECT_NEAR(vel_n_at(w, 2900000), vel_n_at(w, 2000000), 0.03f) << "the what-if coasts past the end";
  EXPECT_GT(vel_n_at(v, 2900000), 1.8f) << "the vanilla replay still holds the last d^";
}

TEST(WhatIfSemantics, WithoutARecordedAccidentTheLastDisturbanceIsHeld) {
  const ReplayInput in = pushed_to_the_end();  // e.g. the replay-fidelity flights
  ReplayPolicy whatif;
  whatif.sync_source = SyncSource::kCorrection;
  EXPECT_TRUE(holds_disturbance_past_end(in));
  EXPECT_GT(vel_n_at(replay(in, whatif, past_the_end()), 2900000), 1.8f);
}

TEST(WhatIfSemantics, AnOscillationsWhatIfsKeepOnlyTheCorrectionsBeforeItsOnset) {
  ReplayInput in = passive_rover_input(10.0);
  for (int k = 0; k < 10; ++k) {
    StateSample s;
    s.t_us = static_cast<uint64_t>(k) * 1000000u;
    in.states.push_back(s);
  }
  std::vector<SyncCorrection> vanilla(10);
  for (size_t k = 0; k < vanilla.size(); ++k) vanilla[k].record_index = k;
  in.accident.recorded_happened = true;
  in.accident.recorded_kind = "oscillation";
  in.accident.recorded_t_s = 8.0;
  in.accident.definition.set_oscillation_window_s(1.5);  // confirmed 1.5 s after its onset
  EXPECT_EQ(accident_onset_us(in), 6500000u);
  const std::vector<SyncCorrection> kept = whatif_corrections(in, vanilla);
  ASSERT_EQ(kept.size(), 7u);  // records at 0..6 s
  EXPECT_EQ(kept.back().record_index, 6u);
  in.accident.recorded_kind = "collision";  // other accidents keep them all
  EXPECT_EQ(whatif_corrections(in, vanilla).size(), 10u);
}

}  // namespace
}  // namespace rvp::replay
