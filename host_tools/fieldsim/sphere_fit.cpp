#include "host_tools/fieldsim/sphere_fit.hpp"

#include <cmath>

#include <Eigen/QR>

namespace rvp::fieldsim {

SphereFitResult fit_sphere(const std::vector<Eigen::Vector3d>& points) {
  SphereFitResult r;
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 4) return r;
  Eigen::MatrixXd a(n, 4);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Vector3d& x = points[static_cast<size_t>(i)];
    a.row(i) << 2.0 * x.x(), 2.0 * x.y(), 2.0 * x.z(), 1.0;
    b(i) = x.squaredNorm();
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(a);
  if (qr.rank() < 4) return r;  // the points do not span 3-D: the centre is not determined
  const Eigen::Vector4d s = qr.solve(b);
  r.centre = s.head<3>();
  const double r2 = s(3) + r.centre.squaredNorm();
  if (!(r2 > 0.0)) return r;
  r.radius = std::sqrt(r2);
  double sum2 = 0.0;
  for (const Eigen::Vector3d& x : points) {
    const double e = (x - r.centre).norm() - r.radius;
    sum2 += e * e;
  }
  r.rms_residual = std::sqrt(sum2 / static_cast<double>(n));
  r.ok = true;
  return r;
}

}  // namespace rvp::fieldsim
