#include "tests/host_tools/forensics/attack_case_support.hpp"

#include <gtest/gtest.h>

#include "host_tools/fieldsim/scenario_loader.hpp"
#include "host_tools/logfile/model_file.hpp"
#include "host_tools/sysid/sysid_run.hpp"
#include "tests/host_tools/sysid/profile_flights.hpp"

namespace rvp::forensics::test {

rvp::core::LoggerModel identified_model(rvp::proto::VehicleType vehicle, const std::string& prefix) {
  rvp::sysid::SysidRequest r;
  r.vehicle = vehicle;
  r.fit = {rvp::sysid::test::profile_dir(prefix + "_steps", 1, 30.0),
           rvp::sysid::test::profile_dir(prefix + "_turns", 2, 30.0)};
  return rvp::logfile::logger_model_from(rvp::sysid::run_sysid(r).file);
}

rvp::proto::Scenario attack_case(const std::string& name, double duration_s) {
  rvp::proto::Scenario sc =
      rvp::fieldsim::load_scenario_file(std::string(RVP_SCENARIO_DIR) + "/attacks/" + name + ".txtpb");
  sc.set_duration_s(duration_s);
  return sc;
}

std::vector<std::string> malicious_params(const rvp::proto::Scenario& sc) {
  std::vector<std::string> out;
  for (const auto& e : sc.event()) {
    if (e.malicious() && e.has_param_set()) out.push_back(e.param_set().name());
  }
  return out;
}

std::string tampered_param(const rvp::proto::Scenario& sc) {
  const std::vector<std::string> all = malicious_params(sc);
  return all.empty() ? std::string() : all.back();
}

void fly_tampering_case(const std::string& name, double duration_s, rvp::proto::VehicleType vehicle,
                        rvp::replay::RecordedFlight* flight, std::string* tampered) {
  const rvp::proto::Scenario sc = attack_case(name, duration_s);
  const char* prefix = vehicle == rvp::proto::VEHICLE_ROVER ? "profile_rover" : "profile_quad";
  *flight = rvp::replay::record_flight(sc, identified_model(vehicle, prefix));
  ASSERT_TRUE(flight->result.accident.happened) << "the flight itself must have its accident";
  *tampered = tampered_param(sc);
  ASSERT_FALSE(tampered->empty());
}

void expect_root_cause_among(const Diagnosis& d, const std::vector<std::string>& malicious) {
  ASSERT_EQ(d.kind, DiagnosisKind::kRootCause) << d.verdict;
  ASSERT_FALSE(d.search.minimal.empty());
  auto is_malicious = [&](const std::string& text) {
    for (const std::string& m : malicious) {
      if (text == m || text.find(m + " ") != std::string::npos) return true;
    }
    return false;
  };
  bool named = false;
  for (const RootCauseSolution& s : d.search.minimal) {
    for (size_t i : s.changed_thresholds) named = named || is_malicious(d.thresholds[i].name);
    for (size_t i : s.disabled_events) {
      const bool hit = is_malicious(d.events[i].label);
      EXPECT_TRUE(hit) << "disables a genuine event: " << d.events[i].label;
      named = named || hit;
    }
  }
  EXPECT_TRUE(named) << d.verdict;
}

void expect_root_cause_is(const Diagnosis& d, const std::string& tampered) {
  expect_root_cause_among(d, {tampered});
  EXPECT_NE(d.verdict.find(tampered), std::string::npos) << d.verdict;
}

}  // namespace rvp::forensics::test
