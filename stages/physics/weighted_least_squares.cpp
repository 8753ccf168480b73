#include "stages/physics/weighted_least_squares.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ppipe::physics {

LeastSquaresFit weighted_least_squares(const std::vector<std::vector<double>>& columns,
                                       const std::vector<double>& y,
                                       const std::vector<double>& weights) {
  const std::size_t n = y.size();
  const std::size_t p = columns.size();
  if (weights.size() != n) {
    throw std::invalid_argument("least squares: weights and values differ in number");
  }
  for (const auto& column : columns) {
    if (column.size() != n) {
      throw std::invalid_argument("least squares: a column of another length");
    }
  }
  if (p == 0 || n < p) throw std::invalid_argument("least squares: fewer points than coefficients");
  // Rows scaled by sqrt(w): minimising |W^1/2 (y - X beta)|^2 is then an
  // ordinary least-squares problem, solved by a rank-revealing QR.
  Eigen::MatrixXd x(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(p));
  Eigen::VectorXd b(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!(weights[i] > 0.0)) throw std::invalid_argument("least squares: weights must be > 0");
    const double root = std::sqrt(weights[i]);
    for (std::size_t k = 0; k < p; ++k) {
      x(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = root * columns[k][i];
    }
    b(static_cast<Eigen::Index>(i)) = root * y[i];
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
  if (qr.rank() < static_cast<Eigen::Index>(p)) {
    throw std::invalid_argument("least squares: the columns are linearly dependent");
  }
  const Eigen::VectorXd beta = qr.solve(b);
  LeastSquaresFit fit;
  fit.coefficients.assign(beta.data(), beta.data() + p);
  // A fit exact up to round-off has no residual: the QR leaves ~1e-16 of
  // |y| behind where exact arithmetic leaves 0, and a standard error (and
  // an interval) made of round-off would say the data scatter.
  const double residual_norm = (b - x * beta).norm();
  const double round_off = 16.0 * std::numeric_limits<double>::epsilon() * b.norm();
  fit.weighted_residual_squares = residual_norm <= round_off ? 0.0 : residual_norm * residual_norm;
  fit.degrees_of_freedom = n - p;
  if (fit.degrees_of_freedom > 0) {
    const double variance =
        fit.weighted_residual_squares / static_cast<double>(fit.degrees_of_freedom);
    const Eigen::MatrixXd normal_inverse = (x.transpose() * x).inverse();
    for (std::size_t k = 0; k < p; ++k) {
      const auto kk = static_cast<Eigen::Index>(k);
      fit.standard_errors.push_back(std::sqrt(variance * normal_inverse(kk, kk)));
    }
  }
  return fit;
}

}  // namespace ppipe::physics
