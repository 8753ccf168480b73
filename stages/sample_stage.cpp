#include "stages/sample_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "stages/blend_sampling.h"
#include "stages/physics/particle_sampling.h"

namespace ppipe::stages {

using nlohmann::json;

namespace {

// What the sampler would refuse only after it started: a component whose
// mean and spread give no finite lognormal, or whose truncation interval
// holds (almost) nothing, so that every draw is rejected.
void check_distributions(const json& scene_params) {
  const physics::SamplingRequest request = sampling_request_from_params(scene_params);
  const json& components = scene_params.at("components");
  for (std::size_t k = 0; k < request.components.size(); ++k) {
    const auto& c = request.components[k];
    if (c.target_fraction == 0.0) continue;  // never drawn
    const std::string prefix = "components." + components[k].at("name").get<std::string>() + ".";
    if (!std::isfinite(c.diameter.mu) || !std::isfinite(c.diameter.sigma)) {
      throw ParamError({prefix + "mean_um", prefix + "std_um", "components"},
                       fmt::format("component '{}': mean_um = {} and std_um = {} give no finite "
                                   "lognormal (Eqs. 2.1-2.2)", components[k].at("name").get<std::string>(),
                                   components[k].at("mean_um").get<double>(),
                                   components[k].at("std_um").get<double>()));
    }
    if (!(physics::lognormal_interval_probability(c.diameter, c.lower_um, c.upper_um) >=
          physics::kMinIntervalProbability)) {
      throw ParamError({prefix + "truncate_min_um", prefix + "truncate_max_um", "components"},
                       fmt::format("component '{}': the truncation interval holds (almost) none "
                                   "of the size distribution",
                                   components[k].at("name").get<std::string>()));
    }
  }
  std::uint64_t fixed = 0;
  for (const auto& c : request.components) fixed += c.fixed_count;
  if (request.target_count > request.max_count || fixed > request.max_count) {
    throw ParamError({"sampling.target_n", "components"},
                     fmt::format("the sample would hold more than {} particles, the sampler's "
                                 "limit", request.max_count));
  }
}

}  // namespace

SampleStage::SampleStage() {
  spec_.name = "sample";
  spec_.version = 1;
  spec_.section = "sampling";
  spec_.summary = "lognormal diameters per component, balanced on mass or number fraction";
  spec_.extra_reads = {"components"};
  spec_.provides = {"sample"};
  spec_.uses_seed = true;
  spec_.params = {
      {.name = "tolerance",
       .type = ParamType::Float,
       .default_value = 1e-3,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1.0,
       .max_inclusive = false,
       .doc = "largest relative mass-fraction error allowed (Appendix B.3; Sec. 4.1 uses 1e-3)"},
      {.name = "target_n",
       .type = ParamType::Int,
       .min = 1.0,
       .unit = "particles",
       .doc = "draw exactly this many particles (needed with number fractions)"},
  };
  spec_.validate = check_distributions;
}

StageResult SampleStage::run(const StageContext& context) const {
  const physics::SamplingRequest request = sampling_request_from_params(context.params);
  std::vector<std::string> names;
  for (const auto& c : context.params.at("components")) {
    names.push_back(c.at("name").get<std::string>());
  }

  physics::RandomStream stream(context.seed);
  physics::ParticleSample sample;
  try {
    sample = physics::sample_particles(request, stream);
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }

  const auto [min_it, max_it] =
      std::minmax_element(sample.diameters_um.begin(), sample.diameters_um.end());
  const double d_min_um = *min_it;
  const double d_max_um = *max_it;
  std::vector<double> normalised(sample.diameters_um.size());
  for (std::size_t i = 0; i < normalised.size(); ++i) {
    normalised[i] = sample.diameters_um[i] / d_min_um;
  }

  store::Hdf5Writer out(context.output_dir / kSampleFileName, context.identity);
  const std::uint64_t n = normalised.size();
  out.write("diameters", normalised, {n});
  out.write("diameters_um", sample.diameters_um, {n});
  out.write("components", sample.components, {n});
  out.write("component_names", names);
  out.write_attribute("d_min_um", d_min_um);
  out.close();

  StageResult result;
  result.add("n_total", static_cast<double>(n), "particles");
  result.add("polydispersity", d_max_um / d_min_um);
  result.add("d_min_um", d_min_um, "um");
  result.add("d_max_um", d_max_um, "um");
  result.add("max_relative_fraction_error", sample.max_relative_error);
  result.add("tolerance_reached", sample.tolerance_reached ? 1.0 : 0.0);
  for (std::size_t k = 0; k < request.components.size(); ++k) {
    const int c = static_cast<int>(k);
    double sum = 0, sum_sq = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (sample.components[i] != c) continue;
      sum += sample.diameters_um[i];
      sum_sq += sample.diameters_um[i] * sample.diameters_um[i];
    }
    const double count = static_cast<double>(sample.count_per_component[k]);
    const double mean = count > 0 ? sum / count : 0.0;
    const double variance = count > 1 ? (sum_sq - count * mean * mean) / (count - 1) : 0.0;
    result.add_component(c, "n", count, "particles");
    result.add_component(c, "mass_fraction", sample.mass_fraction_per_component[k]);
    result.add_component(c, "number_fraction", sample.number_fraction_per_component[k]);
    result.add_component(c, "relative_fraction_error", sample.relative_error_per_component[k]);
    result.add_component(c, "mean_um", mean, "um");
    result.add_component(c, "std_um", std::sqrt(std::max(0.0, variance)), "um");
  }
  return result;
}

}  // namespace ppipe::stages
