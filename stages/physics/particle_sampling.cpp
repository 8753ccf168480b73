#include "stages/physics/particle_sampling.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace ppipe::physics {
namespace {

double sphere_volume(double d) { return M_PI / 6.0 * d * d * d; }

void check_request(const SamplingRequest& request) {
  if (request.components.empty()) throw std::invalid_argument("no components to sample");
  bool any_positive = false;
  for (size_t k = 0; k < request.components.size(); ++k) {
    const auto& c = request.components[k];
    if (c.target_fraction < 0.0) {
      throw std::invalid_argument("component " + std::to_string(k) + " has a negative fraction");
    }
    if (c.target_fraction == 0.0) continue;  // absent from this blend: never drawn
    any_positive = true;
    // A mean or spread whose squares overflow or underflow gives NaN or
    // infinite parameters, whose every draw is rejected.
    if (!std::isfinite(c.diameter.mu) || !std::isfinite(c.diameter.sigma)) {
      throw std::invalid_argument("component " + std::to_string(k) +
                                  ": the mean and standard deviation give no finite lognormal "
                                  "(mu " + std::to_string(c.diameter.mu) + ", sigma " +
                                  std::to_string(c.diameter.sigma) + ")");
    }
    if (!(lognormal_interval_probability(c.diameter, c.lower_um, c.upper_um) >=
          kMinIntervalProbability)) {
      throw std::invalid_argument("component " + std::to_string(k) +
                                  ": the truncation interval holds (almost) no particles");
    }
  }
  if (!any_positive) throw std::invalid_argument("no component has a positive fraction");
  // Known before the first draw: fail now rather than after max_count draws.
  std::uint64_t fixed = 0;
  for (const auto& c : request.components) fixed += c.fixed_count;
  if (request.target_count > request.max_count || fixed > request.max_count) {
    throw std::invalid_argument("the sample would hold more than " +
                                std::to_string(request.max_count) + " particles");
  }
}

// Fills the achieved fractions and errors from the drawn particles.
void summarise(const SamplingRequest& request, ParticleSample& sample) {
  const size_t K = request.components.size();
  std::vector<double> mass(K, 0.0);
  for (size_t i = 0; i < sample.diameters_um.size(); ++i) {
    const auto k = static_cast<size_t>(sample.components[i]);
    mass[k] += request.components[k].density_kg_m3 * sphere_volume(sample.diameters_um[i]);
  }
  const double total_mass = std::accumulate(mass.begin(), mass.end(), 0.0);
  const double total_count = static_cast<double>(sample.diameters_um.size());
  sample.mass_fraction_per_component.assign(K, 0.0);
  sample.number_fraction_per_component.assign(K, 0.0);
  sample.relative_error_per_component.assign(K, 0.0);
  sample.max_relative_error = 0.0;
  for (size_t k = 0; k < K; ++k) {
    sample.mass_fraction_per_component[k] = total_mass > 0 ? mass[k] / total_mass : 0.0;
    sample.number_fraction_per_component[k] =
        total_count > 0 ? static_cast<double>(sample.count_per_component[k]) / total_count : 0.0;
    const double achieved = request.rule == SamplingRule::MassFractionBalance
                                ? sample.mass_fraction_per_component[k]
                                : sample.number_fraction_per_component[k];
    const double target = request.components[k].target_fraction;
    if (target == 0.0) continue;
    sample.relative_error_per_component[k] = std::abs(achieved - target) / target;
    sample.max_relative_error =
        std::max(sample.max_relative_error, sample.relative_error_per_component[k]);
  }
  sample.tolerance_reached = sample.max_relative_error < request.relative_tolerance;
}

void draw_one(const SamplingRequest& request, size_t k, RandomStream& stream,
              ParticleSample& sample) {
  const auto& c = request.components[k];
  sample.diameters_um.push_back(draw_lognormal(stream, c.diameter, c.lower_um, c.upper_um));
  sample.components.push_back(static_cast<std::int32_t>(k));
  ++sample.count_per_component[k];
}

// Appendix B.3, with the two corrections of docs/sampling.md: mass
// fractions are normalised by the total mass (tau_k = rho_k V_k / sum rho V),
// and the stopping rule uses the absolute relative error
// max_k |tau~_k - tau_k| / tau~_k < eps. The component drawn next is
// argmax_k (tau~_k - tau_k) / tau~_k, the one lagging its target most.
void balance_mass_fractions(const SamplingRequest& request, RandomStream& stream,
                            ParticleSample& sample) {
  const size_t K = request.components.size();
  std::vector<double> mass(K, 0.0);
  double total_mass = 0.0;
  std::uint64_t n = 0;
  for (size_t k = 0; k < K; ++k) {
    for (std::uint64_t i = 0; i < request.components[k].fixed_count; ++i, ++n) {
      draw_one(request, k, stream, sample);
      const double m = request.components[k].density_kg_m3 * sphere_volume(sample.diameters_um.back());
      mass[k] += m;
      total_mass += m;
    }
  }
  for (;; ++n) {
    size_t next = K;
    double largest_lag = -std::numeric_limits<double>::infinity();
    double largest_error = 0.0;
    for (size_t k = 0; k < K; ++k) {
      const double target = request.components[k].target_fraction;
      if (target == 0.0) continue;
      const double achieved = total_mass > 0 ? mass[k] / total_mass : 0.0;
      const double lag = (target - achieved) / target;
      largest_error = std::max(largest_error, std::abs(lag));
      if (request.components[k].fixed_count > 0) continue;  // never drawn again
      if (lag > largest_lag) {
        largest_lag = lag;
        next = k;
      }
    }
    const bool count_done = request.target_count > 0 && n >= request.target_count;
    const bool tolerance_done =
        request.target_count == 0 && n > 0 && largest_error < request.relative_tolerance;
    if (count_done || tolerance_done) return;
    if (next == K || (request.target_count == 0 && largest_lag <= 0.0)) {
      // Only components with a fixed count lag behind: drawing any other
      // would push them further from their targets.
      throw std::invalid_argument(
          "the fixed particle counts are too small to reach the mass-fraction tolerance " +
          std::to_string(request.relative_tolerance) + " (largest relative error " +
          std::to_string(largest_error) + "); raise the count or the tolerance");
    }
    if (n >= request.max_count) {
      throw std::invalid_argument(
          "the mass-fraction tolerance " + std::to_string(request.relative_tolerance) +
          " was not reached within " + std::to_string(request.max_count) +
          " particles (largest relative error " + std::to_string(largest_error) + ")");
    }
    draw_one(request, next, stream, sample);
    const double m = request.components[next].density_kg_m3 *
                     sphere_volume(sample.diameters_um.back());
    mass[next] += m;
    total_mass += m;
  }
}

void draw_number_fractions(const SamplingRequest& request, RandomStream& stream,
                           ParticleSample& sample) {
  if (request.target_count == 0) {
    throw std::invalid_argument("number-fraction sampling needs a target particle count");
  }
  std::vector<double> fractions;
  for (const auto& c : request.components) fractions.push_back(c.target_fraction);
  const auto counts = split_count(request.target_count, fractions);
  for (size_t k = 0; k < counts.size(); ++k) {
    for (std::uint64_t n = 0; n < counts[k]; ++n) draw_one(request, k, stream, sample);
  }
}

}  // namespace

std::vector<std::uint64_t> split_count(std::uint64_t total, const std::vector<double>& fractions) {
  const double sum = std::accumulate(fractions.begin(), fractions.end(), 0.0);
  std::vector<std::uint64_t> counts(fractions.size());
  std::vector<std::pair<double, size_t>> remainders;
  std::uint64_t assigned = 0;
  for (size_t k = 0; k < fractions.size(); ++k) {
    const double exact = static_cast<double>(total) * fractions[k] / sum;
    counts[k] = static_cast<std::uint64_t>(std::floor(exact));
    assigned += counts[k];
    remainders.emplace_back(exact - std::floor(exact), k);
  }
  // Largest remainders first; ties go to the earlier component.
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t r = 0; assigned < total; ++r, ++assigned) ++counts[remainders[r].second];
  return counts;
}

ParticleSample sample_particles(const SamplingRequest& request, RandomStream& stream) {
  check_request(request);
  ParticleSample sample;
  sample.count_per_component.assign(request.components.size(), 0);
  if (request.target_count > 0) {
    sample.diameters_um.reserve(request.target_count);
    sample.components.reserve(request.target_count);
  }
  if (request.rule == SamplingRule::MassFractionBalance) {
    balance_mass_fractions(request, stream, sample);
  } else {
    draw_number_fractions(request, stream, sample);
  }
  summarise(request, sample);
  return sample;
}

}  // namespace ppipe::physics
