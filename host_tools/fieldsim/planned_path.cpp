#include "host_tools/fieldsim/planned_path.hpp"

#include <algorithm>
#include <limits>

namespace rvp::fieldsim {

PlannedPath::PlannedPath(const rvp::proto::Mission& mission) {
  pts_.emplace_back(0.0, 0.0);
  for (const auto& w : mission.waypoint()) pts_.emplace_back(w.north_m(), w.east_m());
}

double PlannedPath::distance_m(double north_m, double east_m) const {
  const Eigen::Vector2d p(north_m, east_m);
  if (pts_.size() == 1) return (p - pts_[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < pts_.size(); ++i) {
    const Eigen::Vector2d a = pts_[i];
    const Eigen::Vector2d ab = pts_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + u * ab)).norm());
  }
  return best;
}

}  // namespace rvp::fieldsim
