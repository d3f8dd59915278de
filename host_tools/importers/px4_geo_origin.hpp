// GeoOrigin: the point the imported flight's local NED frame is measured from, and the
// flat-earth conversion of PX4's geodetic positions (GPS, mission items) into it. Flat earth is
// good to centimetres over the few hundred metres of a small vehicle's flight (the error grows
// with the square of the distance: ~1 cm at 1 km). Host only.
#pragma once
#include <cmath>

namespace rvp::importers {

struct GeoOrigin {
  bool valid = false;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // AMSL
  const char* source = "none";  // "vehicle_local_position reference" | "first 3-D GPS fix"

  // NED metres of a geodetic point (down = -(alt - origin alt)).
  void ned(double lat_deg_in, double lon_deg_in, double alt_m_in, double out_m[3]) const {
    constexpr double kEarthRadiusM = 6378137.0;  // WGS-84 equatorial, as PX4's map projection
    constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
    out_m[0] = (lat_deg_in - lat_deg) * kDegToRad * kEarthRadiusM;
    out_m[1] = (lon_deg_in - lon_deg) * kDegToRad * kEarthRadiusM * std::cos(lat_deg * kDegToRad);
    out_m[2] = -(alt_m_in - alt_m);
  }
};

}  // namespace rvp::importers
