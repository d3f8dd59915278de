// TraceError: distance between a replayed trace and a reference trace (recorded states, or the
// field simulator's ground truth): mean and max position error (3-D, m) and attitude error (the
// angle of the rotation between the two attitudes, degrees) over the reference samples in a
// time window. Host only. Complexity O(reference + replay).
#pragma once
#include <cstdint>
#include <vector>

#include "core/control/vehicle_state.hpp"
#include "host_tools/replay/replay_input.hpp"

namespace rvp::replay {

struct TraceError {
  double mean_pos_m = 0.0;
  double max_pos_m = 0.0;
  double mean_att_deg = 0.0;
  double max_att_deg = 0.0;
  uint64_t samples = 0;
};

// Accumulates per-sample errors; finish() turns sums into means.
class TraceErrorAccumulator {
 public:
  void add(const rvp::core::VehicleState& replayed, const rvp::core::VehicleState& reference);
  TraceError finish() const;

 private:
  double sum_pos_ = 0.0, sum_att_ = 0.0;
  TraceError e_;
};

double position_error_m(const rvp::core::VehicleState& a, const rvp::core::VehicleState& b);
double attitude_error_deg(const rvp::core::VehicleState& a, const rvp::core::VehicleState& b);

// Compares each reference sample with t_from_us <= t_us <= t_to_us against the replayed sample
// at the latest t_us <= the reference's (both sorted by time; any types with `t_us` and
// `state` members, e.g. StateSample, ReplaySample). Reference samples more than 0.1 s after the
// replay's end are not compared.
template <typename Replayed, typename Reference>
TraceError trace_error(const std::vector<Replayed>& replayed, const std::vector<Reference>& reference,
                       uint64_t t_from_us, uint64_t t_to_us) {
  TraceErrorAccumulator acc;
  size_t j = 0;
  for (const Reference& ref : reference) {
    if (ref.t_us < t_from_us || ref.t_us > t_to_us) continue;
    while (j + 1 < replayed.size() && replayed[j + 1].t_us <= ref.t_us) ++j;
    if (replayed.empty() || replayed[j].t_us > ref.t_us) continue;
    if (j + 1 == replayed.size() && replayed[j].t_us + 100000 < ref.t_us) break;
    acc.add(replayed[j].state, ref.state);
  }
  return acc.finish();
}

}  // namespace rvp::replay
