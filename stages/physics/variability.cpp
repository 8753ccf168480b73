#include "stages/physics/variability.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "stages/physics/distribution_quantiles.h"
#include "stages/physics/sampling_statistics.h"
#include "stages/physics/weighted_least_squares.h"

namespace ppipe::physics {
namespace {

void require_points(std::size_t a, std::size_t b, std::size_t c, const char* what) {
  if (a == 0) throw std::invalid_argument(std::string(what) + ": no points");
  if (a != b || a != c) throw std::invalid_argument(std::string(what) + ": lengths differ");
}

double replicate_weight(std::size_t replicates, FitWeighting weighting) {
  if (replicates < 2) throw std::invalid_argument("a standard deviation needs >= 2 replicates");
  return weighting == FitWeighting::Relative ? static_cast<double>(replicates - 1) : 1.0;
}

// A uniform index in [0, n) from 53 random bits; the bias of the floor is
// below 1e-12 for the pool sizes used here.
std::size_t uniform_index(RandomStream& stream, std::size_t n) {
  return std::min(n - 1, static_cast<std::size_t>(stream.uniform01() * static_cast<double>(n)));
}

}  // namespace

// Thesis Sec. 4.2, Fig. 4.14: d_n = argmin_d |sigma^sim - d / sqrt(N)| and
// d* = argmin_d |sigma^sim - d sigma^LMPM|, here as weighted least squares
// through the origin: d = sum w o m / sum w m^2, se(d) = s / sqrt(sum w m^2)
// with s^2 = sum w (o - d m)^2 / (n - 1).
ScaleFactorFit fit_scale_factor(const std::vector<double>& observed,
                                const std::vector<double>& model,
                                const std::vector<std::size_t>& replicates, FitWeighting weighting,
                                double confidence) {
  require_points(observed.size(), model.size(), replicates.size(), "scale-factor fit");
  std::vector<double> weights;
  for (std::size_t i = 0; i < observed.size(); ++i) {
    if (!(model[i] > 0.0))
      throw std::invalid_argument("scale-factor fit: model values must be > 0");
    double w = replicate_weight(replicates[i], weighting);
    if (weighting == FitWeighting::Relative) w /= model[i] * model[i];
    weights.push_back(w);
  }
  // One column, the model: the fit through the origin.
  const LeastSquaresFit wls = weighted_least_squares({model}, observed, weights);
  ScaleFactorFit fit;
  fit.points = observed.size();
  fit.factor = wls.coefficients[0];
  if (!wls.standard_errors.empty()) {
    const double dof = static_cast<double>(wls.degrees_of_freedom);
    fit.standard_error = wls.standard_errors[0];
    // No interval from residuals that are all zero (as fit_power_law).
    if (fit.standard_error > 0.0) {
      fit.has_interval = true;
      fit.confidence_interval = t_interval(fit.factor, fit.standard_error, dof, confidence);
    }
  }
  return fit;
}

std::vector<double> inverse_square_roots(const std::vector<double>& particle_counts) {
  std::vector<double> model;
  for (double n : particle_counts) model.push_back(1.0 / std::sqrt(n));
  return model;
}

// Weighted least squares of y = ln sigma on x = ln N (Draper & Smith,
// Sec. 9.2; weighted_least_squares.h): b = S_xy / S_xx about the weighted
// means, ln A = ybar - b xbar, residual variance
// s^2 = sum w (y - ln A - b x)^2 / (n - 2), se(b) = s / sqrt(S_xx).
PowerLawFit fit_power_law(const std::vector<double>& particle_counts,
                          const std::vector<double>& sigma,
                          const std::vector<std::size_t>& replicates, FitWeighting weighting,
                          double confidence, double reference_exponent) {
  require_points(particle_counts.size(), sigma.size(), replicates.size(), "power-law fit");
  if (particle_counts.size() < 2) throw std::invalid_argument("power-law fit: needs >= 2 points");
  std::vector<double> x, y, w;
  for (std::size_t i = 0; i < sigma.size(); ++i) {
    if (!(particle_counts[i] > 0.0 && sigma[i] > 0.0)) {
      throw std::invalid_argument("power-law fit: N and sigma must be > 0");
    }
    x.push_back(std::log(particle_counts[i]));
    y.push_back(std::log(sigma[i]));
    w.push_back(replicate_weight(replicates[i], weighting));
  }
  // Columns 1 and ln N: ln sigma = ln A + b ln N.
  const std::vector<double> ones(x.size(), 1.0);
  bool two_different = false;
  for (double value : x) two_different = two_different || value != x.front();
  if (!two_different) throw std::invalid_argument("power-law fit: needs two different N");
  const LeastSquaresFit wls = weighted_least_squares({ones, x}, y, w);
  PowerLawFit fit;
  fit.points = x.size();
  fit.exponent = wls.coefficients[1];
  fit.prefactor = std::exp(wls.coefficients[0]);
  fit.reference_exponent = reference_exponent;
  if (!wls.standard_errors.empty()) {
    const double dof = static_cast<double>(wls.degrees_of_freedom);
    fit.exponent_standard_error = wls.standard_errors[1];
    if (fit.exponent_standard_error > 0.0) {
      fit.has_interval = true;
      fit.exponent_confidence_interval =
          t_interval(fit.exponent, fit.exponent_standard_error, dof, confidence);
      fit.t_statistic = (fit.exponent - reference_exponent) / fit.exponent_standard_error;
      fit.p_value = 2.0 * (1.0 - student_t_cdf(std::abs(fit.t_statistic), dof));
    }
  }
  return fit;
}

double particles_for_target_spread(double factor, double target_sigma) {
  if (!(target_sigma > 0.0)) throw std::invalid_argument("target spread must be > 0");
  return (factor / target_sigma) * (factor / target_sigma);
}

// Thesis Sec. 4.2: "d* is unique to each realization of sigma^LMPM|N and so
// has some distribution. By resampling and recalculating d* repeatedly this
// distribution can be studied."
ScaleFactorDistribution scale_factor_distribution(const std::vector<double>& observed,
                                                  const std::vector<std::vector<double>>& pools,
                                                  const std::vector<std::size_t>& replicates,
                                                  std::size_t realisations, FitWeighting weighting,
                                                  RandomStream& stream) {
  require_points(observed.size(), pools.size(), replicates.size(), "d* distribution");
  if (realisations < 2) throw std::invalid_argument("d* distribution: needs >= 2 realisations");
  const std::size_t points = observed.size();
  for (std::size_t i = 0; i < points; ++i) {
    if (replicates[i] < 2 || pools[i].size() < replicates[i]) {
      throw std::invalid_argument("d* distribution: point " + std::to_string(i) + " needs " +
                                  std::to_string(replicates[i]) + " >= 2 resampled values, has " +
                                  std::to_string(pools[i].size()));
    }
  }
  ScaleFactorDistribution result;
  std::vector<std::vector<double>> scaled(points);
  std::vector<double> sigma(points);
  std::vector<std::vector<double>> shuffled = pools;
  for (std::size_t b = 0; b < realisations; ++b) {
    for (std::size_t i = 0; i < points; ++i) {
      // The first M of a partial Fisher-Yates shuffle (Durstenfeld 1964):
      // M distinct values, every subset equally likely.
      std::vector<double>& pool = shuffled[i];
      const std::size_t m = replicates[i];
      for (std::size_t j = 0; j < m; ++j) {
        std::swap(pool[j], pool[j + uniform_index(stream, pool.size() - j)]);
      }
      sigma[i] =
          sample_statistics(std::vector<double>(pool.begin(), pool.begin() + m)).standard_deviation;
    }
    const double factor = fit_scale_factor(observed, sigma, replicates, weighting, 0.95).factor;
    result.factors.push_back(factor);
    for (std::size_t i = 0; i < points; ++i) scaled[i].push_back(factor * sigma[i]);
  }
  result.statistics = sample_statistics(result.factors);
  result.coefficient_of_variation = result.statistics.standard_deviation / result.statistics.mean;
  result.percentile_2_5 = quantile(result.factors, 0.025);
  result.percentile_97_5 = quantile(result.factors, 0.975);
  for (std::size_t i = 0; i < points; ++i) {
    const SampleStatistics s = sample_statistics(scaled[i]);
    result.scaled_model_mean.push_back(s.mean);
    result.scaled_model_std.push_back(s.standard_deviation);
  }
  return result;
}

// The project's one type-7 quantile is percentile() (sampling_statistics.h).
double quantile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("quantile of no values");
  return percentile(std::move(values), 100.0 * std::clamp(p, 0.0, 1.0));
}

}  // namespace ppipe::physics
