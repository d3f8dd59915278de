// PlannedPath: the horizontal polyline the mission asks for (home, then each waypoint in order),
// and the distance of a position from it (cross-track error). Host only; used by the accident
// definition ("deviation beyond a distance") and by evaluation (cross-track RMS).
//
// Complexity O(segments) per query; allocates at construction only.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "scenario.pb.h"

namespace rvp::fieldsim {

class PlannedPath {
 public:
  PlannedPath() = default;
  explicit PlannedPath(const rvp::proto::Mission& mission);

  // Horizontal distance from (north, east) to the nearest point of the path.
  double distance_m(double north_m, double east_m) const;
  const std::vector<Eigen::Vector2d>& vertices() const { return pts_; }

 private:
  std::vector<Eigen::Vector2d> pts_;
};

}  // namespace rvp::fieldsim
