// Weighted linear least squares, y ~ X beta with weights w: the fits of
// the variability study (variability.h: d_n, d*, and the power law
// sigma = A N^b) are all of this form. Solved with Eigen.
#pragma once

#include <cstddef>
#include <vector>

namespace ppipe::physics {

struct LeastSquaresFit {
  std::vector<double> coefficients;  // beta, one per column of X
  // s^2 (X^T W X)^-1 on the diagonal, square-rooted (Draper & Smith,
  // Applied Regression Analysis, 3rd ed., Sec. 9.2), with the residual
  // variance s^2 = sum w r^2 / (n - p); empty when n = p (no residual
  // degrees of freedom).
  std::vector<double> standard_errors;
  // sum w (y - X beta)^2; exactly 0 when the residual is round-off (below
  // 16 machine epsilons of |W^1/2 y|).
  double weighted_residual_squares = 0.0;
  std::size_t degrees_of_freedom = 0;      // n - p
};

// `columns` holds X column by column (p columns of n values each). Throws
// std::invalid_argument if the sizes differ, a weight is not > 0, n < p, or
// the columns are linearly dependent (the fit has no unique solution).
LeastSquaresFit weighted_least_squares(const std::vector<std::vector<double>>& columns,
                                       const std::vector<double>& y,
                                       const std::vector<double>& weights);

}  // namespace ppipe::physics
