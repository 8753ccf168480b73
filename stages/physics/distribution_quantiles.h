// Distribution functions and quantiles of the normal, chi-square and
// Student t distributions, for confidence intervals of ensemble statistics
// (thesis Appendix C.2: chi-square intervals of a standard deviation).
// Boost.Math's distributions and special functions behind the project's
// contract (std::invalid_argument on bad arguments; the upper tail used for
// p > 1/2); tests/physics compare them with tabulated values.
#pragma once

namespace ppipe::physics {

// Phi(z) = P(Z <= z) for a standard normal Z.
double normal_cdf(double z);
// z with Phi(z) = p, for p in (0, 1).
double normal_quantile(double p);

// Regularised lower incomplete gamma function P(a, x) =
// gamma(a, x) / Gamma(a), a > 0, x >= 0 (Abramowitz & Stegun 6.5.1).
double regularized_lower_gamma(double a, double x);

// Regularised incomplete beta function I_x(a, b), a, b > 0, x in [0, 1]
// (Abramowitz & Stegun 6.6.2).
double regularized_incomplete_beta(double a, double b, double x);

// Chi-square distribution with k > 0 degrees of freedom:
// F(x; k) = P(k/2, x/2) (Abramowitz & Stegun 26.4.19).
double chi_square_cdf(double x, double degrees_of_freedom);
// x with F(x; k) = p, for p in (0, 1).
double chi_square_quantile(double p, double degrees_of_freedom);

// Student t distribution with nu > 0 degrees of freedom:
// F(t; nu) = 1 - I_{nu/(nu+t^2)}(nu/2, 1/2) / 2 for t >= 0 (A&S 26.7.1, 26.5.27).
double student_t_cdf(double t, double degrees_of_freedom);
// t with F(t; nu) = p, for p in (0, 1).
double student_t_quantile(double p, double degrees_of_freedom);

}  // namespace ppipe::physics
