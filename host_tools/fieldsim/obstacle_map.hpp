// ObstacleMap: static obstacles of the world (walls, traffic cones, person-sized boxes) and the
// contact query the plants use. Host only.
//
// Boxes are oriented in yaw about their centre and stand on the ground (down = 0) up to their
// height; cones are vertical cylinders. A vehicle is a sphere (quad) or a circle at ground level
// (rover) of a given radius.
//
// Complexity O(number of obstacles) per query; allocates nothing after construction.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace rvp::fieldsim {

enum class ObstacleKind { kWall, kCone, kPerson };

struct ObstacleShape {
  ObstacleKind kind = ObstacleKind::kWall;
  double north_m = 0.0;
  double east_m = 0.0;
  double size_x_m = 1.0;  // cone: diameter
  double size_y_m = 1.0;
  double height_m = 1.0;
  double yaw_rad = 0.0;
};

struct Contact {
  bool touching = false;
  int obstacle = -1;             // index into the map
  double depth_m = 0.0;          // penetration depth (> 0 when touching)
  Eigen::Vector3d normal_ned;    // unit vector from the obstacle towards the vehicle
};

const char* obstacle_kind_name(ObstacleKind k);

class ObstacleMap {
 public:
  ObstacleMap() = default;
  explicit ObstacleMap(std::vector<ObstacleShape> shapes) : shapes_(std::move(shapes)) {}

  // Deepest contact of a sphere of `radius_m` centred at `pos_ned_m` with any obstacle.
  Contact query(const Eigen::Vector3d& pos_ned_m, double radius_m) const;

  const std::vector<ObstacleShape>& shapes() const { return shapes_; }
  bool empty() const { return shapes_.empty(); }

 private:
  std::vector<ObstacleShape> shapes_;
};

}  // namespace rvp::fieldsim
