#include "host_tools/fieldsim/obstacle_map.hpp"

#include <algorithm>
#include <cmath>

namespace rvp::fieldsim {

const char* obstacle_kind_name(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::kWall: return "wall";
    case ObstacleKind::kCone: return "cone";
    case ObstacleKind::kPerson: return "person";
  }
  return "obstacle";
}

Contact ObstacleMap::query(const Eigen::Vector3d& p, double radius_m) const {
  Contact best;
  best.normal_ned = Eigen::Vector3d::UnitX();
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const ObstacleShape& s = shapes_[i];
    // Closest point of the solid to p, in the obstacle's horizontal frame.
    const double dn = p.x() - s.north_m;
    const double de = p.y() - s.east_m;
    const double c = std::cos(s.yaw_rad);
    const double sn = std::sin(s.yaw_rad);
    const double lx = c * dn + sn * de;
    const double ly = -sn * dn + c * de;
    const double up = -p.z();  // height above ground
    double qx = 0.0;
    double qy = 0.0;
    if (s.kind == ObstacleKind::kCone) {
      const double r = 0.5 * s.size_x_m;
      const double d = std::hypot(lx, ly);
      const double k = d > r ? r / d : 1.0;
      qx = lx * k;
      qy = ly * k;
    } else {
      qx = std::clamp(lx, -0.5 * s.size_x_m, 0.5 * s.size_x_m);
      qy = std::clamp(ly, -0.5 * s.size_y_m, 0.5 * s.size_y_m);
    }
    const double qz = std::clamp(up, 0.0, s.height_m);
    const double ex = lx - qx;
    const double ey = ly - qy;
    const double ez = up - qz;
    const double dist = std::sqrt(ex * ex + ey * ey + ez * ez);
    double depth = radius_m - dist;
    Eigen::Vector3d n_local(1.0, 0.0, 0.0);
    if (dist > 1e-9) {
      n_local = Eigen::Vector3d(ex, ey, ez) / dist;
    } else {
      // Centre inside the solid: push out horizontally along the shorter way.
      depth = radius_m;
      n_local = Eigen::Vector3d(lx >= 0.0 ? 1.0 : -1.0, 0.0, 0.0);
    }
    if (depth > 0.0 && depth > best.depth_m) {
      best.touching = true;
      best.obstacle = static_cast<int>(i);
      best.depth_m = depth;
      // Back to NED: rotate horizontal part by +yaw; local "up" is NED -down.
      best.normal_ned = Eigen::Vector3d(c * n_local.x() - sn * n_local.y(),
                                        sn * n_local.x() + c * n_local.y(), -n_local.z());
    }
  }
  return best;
}

}  // namespace rvp::fieldsim
