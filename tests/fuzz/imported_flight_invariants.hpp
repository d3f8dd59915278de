// What every import must give, whatever the bytes (the importers' fuzz targets abort on a break):
// ticks on the loop grid - consecutive ticks one period apart, or more than kMaxImuGapUs apart
// where the grid restarted after an IMU gap (tick_grid.hpp) - and events in time order.
#pragma once
#include <cstddef>
#include <cstdint>

#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/tick_grid.hpp"

namespace rvp::fuzz {

inline bool imported_flight_is_well_formed(const rvp::importers::ImportedFlight& f) {
  const uint64_t period_us = static_cast<uint64_t>(1e6 / f.loop_rate_hz + 0.5);
  for (size_t k = 1; k < f.ticks.size(); ++k) {
    const uint64_t a = f.ticks[k - 1].frame.t_us, b = f.ticks[k].frame.t_us;
    if (b <= a) return false;
    if (b - a != period_us && b - a <= rvp::importers::kMaxImuGapUs) return false;
  }
  for (size_t i = 1; i < f.events.size(); ++i) {
    if (f.events[i].t_us < f.events[i - 1].t_us) return false;
  }
  return true;
}

}  // namespace rvp::fuzz
