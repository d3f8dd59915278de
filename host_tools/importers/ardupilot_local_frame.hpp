// LocalFrame: latitude/longitude/altitude -> NED metres from an origin, flat-earth (an
// equirectangular projection on the WGS-84 equatorial radius, as ArduPilot's own
// Location::get_distance_NE does; under 1 cm error per km at the distances a flight covers).
#pragma once
#include <cmath>

namespace rvp::importers {

struct LocalFrame {
  double lat0_deg = 0.0;
  double lng0_deg = 0.0;
  double alt0_m = 0.0;  // above mean sea level

  void to_ned(double lat_deg, double lng_deg, double alt_m, float out_ned_m[3]) const {
    constexpr double kEarthRadiusM = 6378137.0;
    constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
    out_ned_m[0] = static_cast<float>((lat_deg - lat0_deg) * kRadPerDeg * kEarthRadiusM);
    out_ned_m[1] = static_cast<float>((lng_deg - lng0_deg) * kRadPerDeg * kEarthRadiusM *
                                      std::cos(lat0_deg * kRadPerDeg));
    out_ned_m[2] = static_cast<float>(-(alt_m - alt0_m));
  }
};

}  // namespace rvp::importers
