// Shared profile flights for the sysid tests: flown once per test binary (in-process, the same
// fly_to_directory `rvplayer fly --profile-trace` uses), shortened to keep the suite fast.
// Truth (truth.csv) is read only to CHECK what sysid recovers, never passed to it.
#pragma once
#include <string>
#include <vector>

#include "host_tools/sysid/profile_trace.hpp"

namespace rvp::sysid::test {

// This test process's scratch directory under the system temp dir (created on first use). It is
// removed with everything in it when the process exits: the profile flights alone are ~44 MB, and a
// developer machine running the suite many times must not fill up.
std::string scratch_dir();

// Directory of the flight of scenarios/profile/<scenario>.txtpb with `seed`, flown for
// `duration_s` (cached per process). The scenario's vehicle decides the rate.
std::string profile_dir(const std::string& scenario, uint64_t seed, double duration_s);

struct TruthRow {
  double vel_ned[3];
  double euler[3];
  double motor[4];
  double wind_ned[3];
  double battery_v;
};
std::vector<TruthRow> read_truth(const std::string& dir);

}  // namespace rvp::sysid::test
