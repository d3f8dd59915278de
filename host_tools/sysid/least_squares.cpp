#include "host_tools/sysid/least_squares.hpp"

#include <Eigen/Dense>
#include <stdexcept>

namespace rvp::sysid {

double LeastSquaresResult::sum_unexplained() const {
  double s = 0.0;
  for (size_t i = 0; i < sse.size(); ++i) s += 1.0 - r2(i);
  return s;
}

void LeastSquares::add_row(size_t block, const double* a, double b) {
  a_.insert(a_.end(), a, a + cols_);
  b_.push_back(b);
  block_.push_back(block);
}

LeastSquaresResult LeastSquares::solve(const std::vector<std::string>& names) const {
  const auto n = static_cast<Eigen::Index>(b_.size());
  const auto c = static_cast<Eigen::Index>(cols_);
  if (n < 10 * c) {
    throw std::runtime_error("too few valid samples for the fit (" + std::to_string(n) +
                             " rows for " + std::to_string(c) + " coefficients): fly a longer profile");
  }
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> a(a_.data(), n, c);
  const Eigen::Map<const Eigen::VectorXd> b(b_.data(), n);
  // Scale columns to unit norm so the rank threshold is meaningful across units.
  Eigen::VectorXd scale = a.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < c; ++j) {
    if (!(scale[j] > 0.0)) {
      throw std::runtime_error("coefficient '" + names[static_cast<size_t>(j)] +
                               "' is not excited by the profile (its regressor is all zero)");
    }
  }
  const Eigen::MatrixXd as = a * scale.cwiseInverse().asDiagonal();
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(as);
  qr.setThreshold(1e-9);
  if (qr.rank() < c) {
    throw std::runtime_error("the profile does not separate the coefficients (rank " +
                             std::to_string(qr.rank()) + " of " + std::to_string(c) +
                             "): add varied manoeuvres");
  }
  const Eigen::VectorXd x = qr.solve(b).cwiseQuotient(scale);
  const Eigen::VectorXd res = b - a * x;
  LeastSquaresResult r;
  r.x.assign(x.data(), x.data() + c);
  r.sse.assign(blocks_, 0.0);
  r.sst.assign(blocks_, 0.0);
  r.rows.assign(blocks_, 0);
  std::vector<double> mean(blocks_, 0.0);
  for (Eigen::Index i = 0; i < n; ++i) {
    mean[block_[static_cast<size_t>(i)]] += b[i];
    ++r.rows[block_[static_cast<size_t>(i)]];
  }
  for (size_t k = 0; k < blocks_; ++k) mean[k] = r.rows[k] > 0 ? mean[k] / static_cast<double>(r.rows[k]) : 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const size_t k = block_[static_cast<size_t>(i)];
    r.sse[k] += res[i] * res[i];
    r.sst[k] += (b[i] - mean[k]) * (b[i] - mean[k]);
  }
  return r;
}

}  // namespace rvp::sysid
