// LeastSquares: an equation-error linear least-squares problem A·x ≈ b whose rows belong to named
// blocks (axes), solved with Eigen's column-pivoting Householder QR (rank-revealing, no normal
// equations: the thrust and drag columns are strongly correlated near hover). Reports the residual
// and total sum of squares per block, i.e. R² per axis. Deterministic: rows are kept in insertion
// order and Eigen runs single-threaded. Host only.
// Complexity O(rows · cols²) / Allocates the matrix / one instance per thread.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace rvp::sysid {

struct LeastSquaresResult {
  std::vector<double> x;
  std::vector<double> sse;  // per block
  std::vector<double> sst;  // per block, about the block's mean target
  std::vector<size_t> rows;
  double r2(size_t block) const { return sst[block] > 0.0 ? 1.0 - sse[block] / sst[block] : 0.0; }
  double sum_unexplained() const;  // Σ over blocks of 1 − R²
};

class LeastSquares {
 public:
  LeastSquares(size_t cols, size_t blocks) : cols_(cols), blocks_(blocks) {}
  void add_row(size_t block, const double* a, double b);
  size_t rows() const { return b_.size(); }
  // Throws std::runtime_error when there are fewer rows than columns or the columns are
  // rank-deficient (the profile did not excite a coefficient).
  LeastSquaresResult solve(const std::vector<std::string>& column_names) const;

 private:
  size_t cols_;
  size_t blocks_;
  std::vector<double> a_;  // row-major
  std::vector<double> b_;
  std::vector<size_t> block_;
};

}  // namespace rvp::sysid
