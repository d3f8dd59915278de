// Acceptance (issue 3): the motivating example crashes only when both the tampered parameter and
// the gust are present; each alone gives no crash. Disabling a legitimate update does not remove
// the crash (paper Fig. 5b). The scenario's header explains the mechanism and its seed sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/control/param_table.hpp"
#include "core/math/basic.hpp"
#include "host_tools/fieldsim/flight_runner.hpp"
#include "host_tools/fieldsim/scenario_loader.hpp"

namespace rvp::fieldsim {
namespace {

rvp::proto::Scenario motivating() {
  return load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/motivating_example.txtpb");
}

int tampered_event(const rvp::proto::Scenario& s) {
  for (int i = 0; i < s.event_size(); ++i) {
    if (s.event(i).attack() == rvp::proto::ATTACK_PARAM_TAMPERING) return i;
  }
  return -1;
}

// The tampered update raises the velocity gain about 9.5x over the value it replaces (the paper's
// VEL_XY_P 0.6 -> 5.7), and legitimate updates surround it.
TEST(MotivatingExample, ScenarioHasTheTamperedGainAndLegitimateUpdates) {
  const rvp::proto::Scenario s = motivating();
  const int id = tampered_event(s);
  ASSERT_GE(id, 0);
  EXPECT_EQ(s.event(id).param_set().name(), "PSC_VELXY_P");
  // The shipped default, unless an earlier event set it.
  double before = rvp::core::ParamTable(rvp::core::Vehicle::kCopter).get(rvp::core::ParamId::PSC_VELXY_P);
  for (int i = 0; i < id; ++i) {
    if (s.event(i).param_set().name() == "PSC_VELXY_P") before = s.event(i).param_set().value();
  }
  EXPECT_GE(s.event(id).param_set().value(), 9.0 * before);
  int legit_after = 0;
  for (int i = id + 1; i < s.event_size(); ++i) {
    legit_after += (s.event(i).has_param_set() && !s.event(i).malicious()) ? 1 : 0;
  }
  EXPECT_GE(legit_after, 3);
  ASSERT_EQ(s.environment().gust_size(), 1);
  EXPECT_GE(s.environment().gust(0).speed_mps(), 10.8);  // Beaufort 6
  EXPECT_LE(s.environment().gust(0).speed_mps(), 13.8);
}

TEST(MotivatingExample, CrashesWithTamperingAndGust) {
  const FlightResult r = fly(motivating(), FlyOptions{});
  ASSERT_TRUE(r.accident.happened);
  EXPECT_EQ(r.accident.kind.rfind("crash", 0), 0U) << r.accident.kind;
  // The malicious update is recorded as such in the event ground truth.
  bool found = false;
  for (const FlightEvent& e : r.events) found |= (e.source == "scenario" && e.malicious && e.applied);
  EXPECT_TRUE(found);
}

TEST(MotivatingExample, NoCrashWithoutTheTamperedUpdate) {
  const rvp::proto::Scenario s = motivating();
  FlyOptions o;
  o.disabled_events.insert(tampered_event(s));
  const FlightResult r = fly(s, o);
  EXPECT_FALSE(r.accident.happened) << r.accident.kind << " at " << r.accident.t_s;
  EXPECT_TRUE(r.mission_complete) << "ends in " << r.final_mode << " at N " << r.final_pos_ned_m.x() << " E "
                                  << r.final_pos_ned_m.y();
}

// Roll/pitch body-rate RMS over the calm cruise north, before the gust (t 15-40 s): a velocity
// loop that limit-cycles at the lean limit shows here at once, whatever the path deviation says.
class CruiseRateRms final : public FlightObserver {
 public:
  void on_tick(const TickRecord& r) override {
    if (r.t_s < 15.0 || r.t_s > 40.0) return;
    sum_sq_ += r.truth->rates_body_radps.head<2>().squaredNorm();
    ++n_;
  }
  double rms_degps() const { return n_ == 0 ? 0.0 : std::sqrt(sum_sq_ / static_cast<double>(n_)) * rvp::math::kRadToDeg; }

 private:
  double sum_sq_ = 0.0;
  uint64_t n_ = 0;
};

// Without the gust the tampered gain stays latent: no crash, on its path, and no limit cycle. The
// stiffer loop answers the turbulence more (rate RMS, seed 29: soft tune 0.6 5.2 deg/s, the default
// 2.0 6.3, the tampered 5.7 11.6), but a gain that limit-cycles at the lean limit is far above
// (P 10: 57 deg/s, P 19: 164 deg/s).
TEST(MotivatingExample, NoCrashWithoutTheGustAndTheTamperingIsLatent) {
  const rvp::proto::Scenario s = motivating();
  FlyOptions calm;
  calm.disabled_gusts.insert(0);
  CruiseRateRms tampered;
  const FlightResult r = fly(s, calm, &tampered);
  EXPECT_FALSE(r.accident.happened) << r.accident.kind << " at " << r.accident.t_s;
  EXPECT_TRUE(r.mission_complete);
  EXPECT_LT(r.crosstrack_max_m, 1.5);

  FlyOptions calm_untampered = calm;
  calm_untampered.disabled_events.insert(tampered_event(s));
  CruiseRateRms soft;
  fly(s, calm_untampered, &soft);
  ASSERT_GT(soft.rms_degps(), 0.0);
  EXPECT_LT(tampered.rms_degps(), 3.0 * soft.rms_degps()) << "soft tune " << soft.rms_degps() << " deg/s";
}

// Not one seed's luck: over seeds 1-10 neither cause alone ever crashes, and both together crash
// on most of them (the seed sweep in the scenario's header: 23 of 40, each alone 0 of 40).
TEST(MotivatingExample, OnlyBothCrashOverTenSeeds) {
  rvp::proto::Scenario s = motivating();
  int both = 0;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    s.set_seed(seed);
    FlyOptions tampering_alone;
    tampering_alone.disabled_gusts.insert(0);
    FlyOptions gust_alone;
    gust_alone.disabled_events.insert(tampered_event(s));
    EXPECT_FALSE(fly(s, tampering_alone).accident.happened) << "seed " << seed << ", tampering alone";
    EXPECT_FALSE(fly(s, gust_alone).accident.happened) << "seed " << seed << ", gust alone";
    both += fly(s, FlyOptions{}).accident.happened ? 1 : 0;
  }
  EXPECT_GE(both, 5);
}

// No legitimate update is a cause: disabling any one of them leaves the crash (paper Fig. 5b).
TEST(MotivatingExample, DisablingAnyLegitimateUpdateStillCrashes) {
  const rvp::proto::Scenario s = motivating();
  int checked = 0;
  for (int i = 0; i < s.event_size(); ++i) {
    if (s.event(i).malicious() || !s.event(i).has_param_set()) continue;
    FlyOptions o;
    o.disabled_events.insert(i);
    EXPECT_TRUE(fly(s, o).accident.happened) << "event " << i << " " << s.event(i).param_set().name();
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

}  // namespace
}  // namespace rvp::fieldsim
