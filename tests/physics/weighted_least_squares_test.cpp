// Weighted least squares (stages/physics/weighted_least_squares.h) against a
// fit worked by hand, and its refusals.
#include "stages/physics/weighted_least_squares.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ppipe::physics {
namespace {

// y = a + b x through (0, 1), (1, 3), (2, 4) with weights 1, 1, 2 (Draper &
// Smith Sec. 9.2, by hand): sum w = 4, xbar = 5/4, ybar = 3, S_xx = 11/4,
// S_xy = 4, so b = 16/11 and a = ybar - b xbar = 13/11; the residuals
// -2/11, 4/11, -1/11 give sum w r^2 = (4 + 16 + 2) / 121 = 2/11 on one
// degree of freedom; se(b)^2 = s^2 / S_xx = 8/121 and
// se(a)^2 = s^2 (1/sum w + xbar^2 / S_xx) = (2/11)(9/11) = 18/121.
TEST(WeightedLeastSquares, StraightLineWorkedByHand) {
  const LeastSquaresFit fit =
      weighted_least_squares({{1, 1, 1}, {0, 1, 2}}, {1, 3, 4}, {1, 1, 2});
  ASSERT_EQ(fit.coefficients.size(), 2u);
  EXPECT_NEAR(fit.coefficients[0], 13.0 / 11.0, 1e-14);
  EXPECT_NEAR(fit.coefficients[1], 16.0 / 11.0, 1e-14);
  EXPECT_NEAR(fit.weighted_residual_squares, 2.0 / 11.0, 1e-14);
  EXPECT_EQ(fit.degrees_of_freedom, 1u);
  ASSERT_EQ(fit.standard_errors.size(), 2u);
  EXPECT_NEAR(fit.standard_errors[0], std::sqrt(18.0) / 11.0, 1e-14);
  EXPECT_NEAR(fit.standard_errors[1], std::sqrt(8.0) / 11.0, 1e-14);
}

// Through the origin: d = sum w o m / sum w m^2 = (2 + 2*2*3) / (1 + 2*4)
// = 14/9 for o = (2, 3), m = (1, 2), w = (1, 2).
TEST(WeightedLeastSquares, ThroughTheOriginAndNoResidualFreedom) {
  const LeastSquaresFit fit = weighted_least_squares({{1, 2}}, {2, 3}, {1, 2});
  EXPECT_NEAR(fit.coefficients[0], 14.0 / 9.0, 1e-14);
  EXPECT_EQ(fit.degrees_of_freedom, 1u);
  const LeastSquaresFit exact = weighted_least_squares({{1, 1}, {0, 1}}, {1, 3}, {1, 1});
  EXPECT_NEAR(exact.coefficients[1], 2.0, 1e-14);
  EXPECT_EQ(exact.degrees_of_freedom, 0u);
  EXPECT_TRUE(exact.standard_errors.empty());
}

// y = 3 x exactly: the residual is round-off, reported as none, so no
// standard error says the data scatter.
TEST(WeightedLeastSquares, AnExactFitHasNoResidual) {
  const LeastSquaresFit fit = weighted_least_squares({{0.1, 0.2, 0.7}}, {0.3, 0.6, 2.1}, {1, 2, 3});
  EXPECT_NEAR(fit.coefficients[0], 3.0, 1e-14);
  EXPECT_EQ(fit.weighted_residual_squares, 0.0);
  ASSERT_EQ(fit.standard_errors.size(), 1u);
  EXPECT_EQ(fit.standard_errors[0], 0.0);
}

TEST(WeightedLeastSquares, RefusesWhatHasNoUniqueFit) {
  // Two equal x: the line through them is not determined.
  EXPECT_THROW(weighted_least_squares({{1, 1}, {2, 2}}, {1, 3}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(weighted_least_squares({{1}, {2}}, {1}, {1}), std::invalid_argument);
  EXPECT_THROW(weighted_least_squares({{1, 2}}, {1, 2}, {1, 0}), std::invalid_argument);
  EXPECT_THROW(weighted_least_squares({{1, 2}}, {1, 2, 3}, {1, 1, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace ppipe::physics
