// GeoOrigin: the point the imported flight's local NED frame is measured from, and the
// flat-earth conversion of PX4's geodetic positions (GPS, mission items) into it. Flat earth is
// good to centimetres over the few hundred metres of a small vehicle's flight (the error grows
// with the square of the distance: ~1 cm at 1 km). Host only.
#pragma once
#include "host_tools/importers/flat_earth.hpp"

namespace rvp::importers {

struct GeoOrigin {
  bool valid = false;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double alt_m = 0.0;  // AMSL
  const char* source = "none";  // "vehicle_local_position reference" | "first 3-D GPS fix"

  // NED metres of a geodetic point (down = -(alt - origin alt)).
  void ned(double lat_deg_in, double lon_deg_in, double alt_m_in, double out_m[3]) const {
    flat_earth_ned(lat_deg, lon_deg, alt_m, lat_deg_in, lon_deg_in, alt_m_in, out_m);
  }
};

}  // namespace rvp::importers
