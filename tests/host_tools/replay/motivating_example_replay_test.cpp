// The paper's motivating example end to end (§II-B, Fig. 4-5): the field simulator flies
// scenarios/motivating_example.txtpb with the on-board logger riding along; the replayer sees
// only that log and a model identified by sysid from profile flights. Vanilla replay reproduces
// the crash; disabling the tampered PSC_VELXY_P update, or the disturbances, removes it;
// disabling any one of the legitimate updates does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <string>

#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/forensics/diagnosis.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/replay/recorded_flight.hpp"
#include "host_tools/replay/replay_executor.hpp"
#include "host_tools/sysid/sysid_run.hpp"
#include "tests/host_tools/sysid/profile_flights.hpp"

namespace rvp::replay {
namespace {

rvp::core::LoggerModel identified_quad_model() {
  rvp::sysid::SysidRequest r;
  r.vehicle = rvp::proto::VEHICLE_QUAD;
  r.fit = {rvp::sysid::test::profile_dir("profile_quad_steps", 1, 30.0),
           rvp::sysid::test::profile_dir("profile_quad_turns", 2, 30.0)};
  return rvp::logfile::logger_model_from(rvp::sysid::run_sysid(r).file);
}

// The log's parameter set of NAME; with a value, the one that set exactly it (the scenario sets
// PSC_VELXY_P twice: the soft tune before arming, then the tampered value).
int param_event(const ReplayInput& in, const std::string& name, std::optional<float> value = std::nullopt) {
  for (size_t i = 0; i < in.events.size(); ++i) {
    const ReplayEvent& e = in.events[i];
    if (e.kind == ReplayEventKind::kParamSet && e.name == name && (!value || e.value == *value)) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

float tampered_value(const rvp::proto::Scenario& sc) {
  for (const auto& e : sc.event()) {
    if (e.malicious()) return static_cast<float>(e.param_set().value());
  }
  return 0.0f;
}

TEST(MotivatingExampleReplay, CrashReproducedAndRootCauseWhatIfs) {
  const rvp::proto::Scenario sc =
      rvp::fieldsim::load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/motivating_example.txtpb");
  const RecordedFlight f = record_flight(sc, identified_quad_model());
  // The field simulator's own acceptance (tests/host_tools/fieldsim/motivating_example_test.cpp).
  ASSERT_TRUE(f.result.accident.happened) << "motivating_example does not crash in the field simulator";
  const int tampered = param_event(f.input, "PSC_VELXY_P", tampered_value(sc));
  ASSERT_GE(tampered, 0);
  std::vector<int> legitimate;  // the scenario's legitimate updates, as the log holds them
  for (const auto& e : sc.event()) {
    if (e.malicious() || !e.has_param_set()) continue;
    legitimate.push_back(param_event(f.input, e.param_set().name(), static_cast<float>(e.param_set().value())));
    ASSERT_GE(legitimate.back(), 0) << e.param_set().name();
  }
  ASSERT_GE(legitimate.size(), 3U);

  // Vanilla replay as the diagnosis runs it (replaying a little past the log's end).
  const ReplayOptions vo = rvp::forensics::diagnosis_replay_options();
  const ReplayOutcome vanilla = replay_all(f.input, {ReplayPolicy{}}, vo).front();
  EXPECT_TRUE(vanilla.accident.happened) << vanilla.policy;
  EXPECT_TRUE(vanilla.reproduced.value_or(false)) << vanilla.accident.kind << " vs " << f.result.accident.kind;
  EXPECT_TRUE(vanilla.normal_matched) << vanilla.pre_accident.mean_pos_m << " m";

  // What-ifs leave the recorded path, so they synchronise by the vanilla replay's corrections
  // rather than by the recorded states (which would drag them back onto the crash), and run on
  // past the log (whatif_semantics.hpp), as the diagnosis' search does.
  std::vector<ReplayPolicy> ps(2 + legitimate.size());
  for (ReplayPolicy& p : ps) p.sync_source = SyncSource::kCorrection;
  ps[0].disabled_events = {tampered};
  ps[1].disturbances = false;
  for (size_t i = 0; i < legitimate.size(); ++i) ps[2 + i].disabled_events = {legitimate[i]};
  ReplayOptions wo = rvp::forensics::diagnosis_replay_options();
  wo.extra_s = std::max(wo.extra_s, rvp::forensics::kWhatIfHorizon_s);
  wo.corrections = &vanilla.corrections;
  const std::vector<ReplayOutcome> o = replay_all(f.input, ps, wo);

  EXPECT_FALSE(o[0].accident.happened) << o[0].policy << ": " << o[0].accident.kind << " at " << o[0].accident.t_s;
  EXPECT_FALSE(o[1].accident.happened) << o[1].policy << ": " << o[1].accident.kind << " at " << o[1].accident.t_s;
  for (size_t i = 2; i < o.size(); ++i) EXPECT_TRUE(o[i].accident.happened) << o[i].policy;
}

}  // namespace
}  // namespace rvp::replay
