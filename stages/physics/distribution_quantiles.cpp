#include "stages/physics/distribution_quantiles.h"

#include <boost/math/distributions/chi_squared.hpp>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

// The functions are Boost.Math's (its distributions and the regularised
// incomplete gamma and beta functions); this file keeps the project's
// contract around them: bad arguments throw std::invalid_argument with a
// message naming the function, and a probability near 1 is taken through
// the complement so that it keeps its digits.
namespace ppipe::physics {
namespace {

void require_probability(double p, const char* what) {
  if (!(p > 0.0 && p < 1.0)) {
    throw std::invalid_argument(std::string(what) + ": probability must lie in (0, 1), got " +
                                std::to_string(p));
  }
}

void require_degrees_of_freedom(double k, const char* what) {
  if (!(k > 0.0) || !std::isfinite(k)) {
    throw std::invalid_argument(std::string(what) + ": degrees of freedom must be > 0, got " +
                                std::to_string(k));
  }
}

// The quantile of `distribution` at p, from the upper tail for p > 1/2.
template <typename Distribution>
double quantile_keeping_digits(const Distribution& distribution, double p) {
  return p > 0.5 ? boost::math::quantile(boost::math::complement(distribution, 1.0 - p))
                 : boost::math::quantile(distribution, p);
}

}  // namespace

double normal_cdf(double z) { return boost::math::cdf(boost::math::normal_distribution<>(), z); }

double normal_quantile(double p) {
  require_probability(p, "normal quantile");
  return quantile_keeping_digits(boost::math::normal_distribution<>(), p);
}

double regularized_lower_gamma(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0))
    throw std::invalid_argument("incomplete gamma: need a > 0, x >= 0");
  return boost::math::gamma_p(a, x);
}

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("incomplete beta: need a, b > 0 and x in [0, 1]");
  }
  return boost::math::ibeta(a, b, x);
}

double chi_square_cdf(double x, double k) {
  require_degrees_of_freedom(k, "chi-square");
  if (!(x > 0.0)) return 0.0;
  return boost::math::cdf(boost::math::chi_squared_distribution<>(k), x);
}

double chi_square_quantile(double p, double k) {
  require_probability(p, "chi-square quantile");
  require_degrees_of_freedom(k, "chi-square quantile");
  return quantile_keeping_digits(boost::math::chi_squared_distribution<>(k), p);
}

double student_t_cdf(double t, double nu) {
  require_degrees_of_freedom(nu, "Student t");
  return boost::math::cdf(boost::math::students_t_distribution<>(nu), t);
}

double student_t_quantile(double p, double nu) {
  require_probability(p, "Student t quantile");
  require_degrees_of_freedom(nu, "Student t quantile");
  return quantile_keeping_digits(boost::math::students_t_distribution<>(nu), p);
}

}  // namespace ppipe::physics
