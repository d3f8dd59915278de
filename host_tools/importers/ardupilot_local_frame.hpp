// LocalFrame: latitude/longitude/altitude -> NED metres from an ArduPilot log's origin (EKF
// origin or first 3-D fix), flat-earth (flat_earth.hpp).
#pragma once
#include "host_tools/importers/flat_earth.hpp"

namespace rvp::importers {

struct LocalFrame {
  double lat0_deg = 0.0;
  double lng0_deg = 0.0;
  double alt0_m = 0.0;  // above mean sea level

  void to_ned(double lat_deg, double lng_deg, double alt_m, float out_ned_m[3]) const {
    double ned[3];
    flat_earth_ned(lat0_deg, lng0_deg, alt0_m, lat_deg, lng_deg, alt_m, ned);
    for (int i = 0; i < 3; ++i) out_ned_m[i] = static_cast<float>(ned[i]);
  }
};

}  // namespace rvp::importers
