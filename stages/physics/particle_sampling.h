// Drawing the particle diameters of a multi-component blend
// (thesis Sec. 3.1 and Appendix B.3).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "stages/physics/lognormal.h"
#include "stages/physics/random_stream.h"

namespace ppipe::physics {

struct ComponentDistribution {
  LognormalParameters diameter;  // of the diameter in micrometres
  double density_kg_m3 = 1.0;
  double target_fraction = 0.0;  // mass or number fraction, by SamplingRule
  double lower_um = 0.0;         // truncation limits; 0 and +inf: none
  double upper_um = std::numeric_limits<double>::infinity();
  // Mass-fraction balancing only: draw exactly this many of this
  // component first and balance the others against it (0: no fixed count).
  // Thesis Table E.6 fixes the largest component's count this way (2500,
  // 10000, 3000, 500 particles), which sets the sample's size.
  std::uint64_t fixed_count = 0;
};

enum class SamplingRule {
  // Appendix B.3: always draw from the component whose mass fraction lags
  // its target most, until every relative mass-fraction error is below the
  // tolerance (or until target_count particles are drawn).
  MassFractionBalance,
  // Exact counts N_k = target_fraction_k * N (largest remainder rounding),
  // as for the equal-number bimodal blends of Sec. 4.2.
  NumberFraction,
};

struct SamplingRequest {
  std::vector<ComponentDistribution> components;
  SamplingRule rule = SamplingRule::MassFractionBalance;
  double relative_tolerance = 1e-3;
  std::uint64_t target_count = 0;  // 0: stop on the tolerance alone
  std::uint64_t max_count = 50'000'000;
};

struct ParticleSample {
  std::vector<double> diameters_um;
  std::vector<std::int32_t> components;  // index into the request's components
  std::vector<std::uint64_t> count_per_component;
  std::vector<double> mass_fraction_per_component;
  std::vector<double> number_fraction_per_component;
  // |achieved - target| / target per component, for the rule's fraction.
  std::vector<double> relative_error_per_component;
  double max_relative_error = 0.0;
  bool tolerance_reached = false;
};

// The least probability a truncation interval may hold: below it a draw
// takes over a million rejections on average, and a draw must succeed
// within kMaxDrawAttempts.
inline constexpr double kMinIntervalProbability = 1e-6;

// Throws std::invalid_argument on an impossible request (no components,
// fractions <= 0, a truncation interval without probability mass, or the
// tolerance not reached within max_count particles).
ParticleSample sample_particles(const SamplingRequest& request, RandomStream& stream);

// Largest-remainder split of `total` by `fractions` (sums to `total` exactly).
std::vector<std::uint64_t> split_count(std::uint64_t total, const std::vector<double>& fractions);

}  // namespace ppipe::physics
