// CrashState: the genuine accident as the physical world sees it (not as the autopilot believes).
// Host only.
#pragma once
#include <Eigen/Core>

namespace rvp::fieldsim {

enum class CrashKind {
  kNone,
  kImpact,    // hit the ground faster than the airframe survives
  kTipOver,   // attitude beyond the limit close to the ground (props strike)
  kObstacle,  // contact with an obstacle (quad: any contact; rover: collision)
};

const char* crash_kind_name(CrashKind k);

struct CrashState {
  CrashKind kind = CrashKind::kNone;
  double t_s = 0.0;
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  double speed_mps = 0.0;
  int obstacle = -1;  // index of the obstacle hit, if any
  bool crashed() const { return kind != CrashKind::kNone; }
};

}  // namespace rvp::fieldsim
