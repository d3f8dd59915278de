// SphereFit: least-squares centre and radius of points that lie on a sphere, the core of both
// pre-flight calibrations (preflight_calibration.hpp). A hard-iron compass offset shifts the
// field readings of every orientation by one vector, so they lie on a sphere (radius = the earth
// field) centred on the offset; an accelerometer offset does the same to the still-standing
// specific force (radius = gravity). ArduPilot's calibrators fit the same model (the compass one
// then refines an ellipsoid for soft iron, which the simulated sensors do not have).
//
// Linear formulation: |x - c|^2 = r^2  <=>  x.x = 2 x.c + (r^2 - |c|^2), linear in (c, d); solved
// by QR on the normal rows. White noise in x adds its variance to d only, not to the centre.
// Host only. Complexity O(n); allocates the design matrix.
#pragma once
#include <vector>

#include <Eigen/Core>

namespace rvp::fieldsim {

struct SphereFitResult {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
  double rms_residual = 0.0;  // of |x - c| - r over the points
  bool ok = false;            // false: fewer than 4 points or degenerate (all in one plane)
};

SphereFitResult fit_sphere(const std::vector<Eigen::Vector3d>& points);

}  // namespace rvp::fieldsim
