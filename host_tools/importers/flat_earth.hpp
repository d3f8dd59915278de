// Flat-earth (equirectangular) conversion of a geodetic point into NED metres from an origin, on
// the WGS-84 equatorial radius, as ArduPilot's Location::get_distance_NE and PX4's map projection
// do at short range: ~1 cm error per km, growing with the square of the distance. Host only.
#pragma once
#include <cmath>

namespace rvp::importers {

// out_ned_m = (north, east, down) of (lat, lng, alt AMSL) from (lat0, lng0, alt0 AMSL).
inline void flat_earth_ned(double lat0_deg, double lng0_deg, double alt0_m, double lat_deg, double lng_deg,
                           double alt_m, double out_ned_m[3]) {
  constexpr double kEarthRadiusM = 6378137.0;
  constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
  out_ned_m[0] = (lat_deg - lat0_deg) * kRadPerDeg * kEarthRadiusM;
  out_ned_m[1] = (lng_deg - lng0_deg) * kRadPerDeg * kEarthRadiusM * std::cos(lat0_deg * kRadPerDeg);
  out_ned_m[2] = -(alt_m - alt0_m);
}

}  // namespace rvp::importers
