#include "stages/variability_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "stages/blend_sampling.h"
#include "stages/confidence_param.h"
#include "stages/group_inputs.h"
#include "stages/lmpm_stage.h"
#include "stages/physics/ensemble_statistics.h"
#include "stages/physics/lmpm_resampling.h"
#include "stages/physics/master_curve_lookup.h"
#include "stages/physics/variability.h"

namespace ppipe::stages {

using nlohmann::json;
using ColumnType = ColumnSpec::Type;

namespace {

constexpr const char* kSweptCount = "sampling.target_n";
constexpr const char* kMasterCurveFile = "master_curve.h5";

// The replicates at one N.
struct CountPoint {
  long long particles = 0;
  std::size_t members = 0;
  std::vector<double> phi;             // of the usable replicates
  const GroupMember* blend = nullptr;  // any member: they share the blend
};

// A seed for one purpose, from the group's seed (splitmix64 finaliser,
// Steele, Lea & Flood 2014), so that the samples at one N do not depend on
// which other N the sweep has.
std::uint64_t derived_seed(std::uint64_t seed, std::uint64_t salt) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (salt + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}
constexpr std::uint64_t kScaleFactorSalt = 0xD57A5ULL << 40;  // apart from any N

physics::FitWeighting weighting_from_name(const std::string& name) {
  if (name == "relative") return physics::FitWeighting::Relative;
  if (name == "uniform") return physics::FitWeighting::Uniform;
  throw StageFailure("unknown fit weighting " + name);
}

std::map<long long, CountPoint> points_by_count(const std::vector<GroupMember>& members) {
  std::map<long long, CountPoint> points;
  for (const GroupMember& member : members) {
    const auto n = target_particle_count(member);
    if (!n) {
      throw StageFailure("variability needs sampling.target_n: each N of the sweep is one point");
    }
    CountPoint& point = points[*n];
    point.particles = *n;
    ++point.members;
    if (!point.blend) point.blend = &member;
    if (!member.ok) continue;
    const auto phi = find_scalar(read_stage_result(member.inputs.at("packing")), "phi");
    if (phi) point.phi.push_back(*phi);
  }
  return points;
}

std::vector<physics::MasterCurvePoint> pooled_master_curve(const std::vector<GroupMember>& members,
                                                           bool volume_weighted) {
  std::vector<physics::MasterCurvePoint> points;
  for (const GroupMember& member : members) {
    if (!member.ok) continue;
    store::Hdf5Reader in(member.inputs.at("master_curve") / kMasterCurveFile);
    const auto a3 = in.read_doubles("bins/normalised_volume");
    const auto e = in.read_doubles(volume_weighted ? "bins/volume_weighted_specific_volume"
                                                   : "bins/specific_volume");
    for (std::size_t b = 0; b < a3.size() && b < e.size(); ++b) {
      if (a3[b] > 0.0 && e[b] > 0.0) points.push_back({a3[b], e[b]});
    }
  }
  return points;
}

// A model's spread over the R resamplings, or 0 when it is rounding: a
// blend whose classes all lie within the LMPM's interaction cut-off, or a
// single component, gives one phi for every sample, and its computed
// spread is then ~1e-15 rather than 0. Spreads below 1e-12 of the mean are
// counted as none, so that no scale factor or exponent is fitted to noise.
double model_spread(const std::vector<double>& values) {
  const physics::SampleStatistics s = physics::sample_statistics(values);
  return s.standard_deviation > 1e-12 * std::abs(s.mean) ? s.standard_deviation : 0.0;
}

json nullable(bool present, double value) { return present ? json(value) : json(); }

void add_interval(StageResult& result, const std::string& name, const physics::Interval& interval) {
  result.add(name + "_ci_low", interval.low);
  result.add(name + "_ci_high", interval.high);
}

// d* of sigma_sim against a model spread, with its interval, under `name`.
// Returns false (and reports nothing) when the model has no spread at some N.
bool add_scale_factor(StageResult& result, const std::string& name,
                      const std::vector<double>& observed, const std::vector<double>& model,
                      const std::vector<std::size_t>& replicates, physics::FitWeighting weighting,
                      double confidence, physics::ScaleFactorFit* fit_out = nullptr) {
  if (std::any_of(model.begin(), model.end(), [](double m) { return !(m > 0.0); })) return false;
  const physics::ScaleFactorFit fit =
      physics::fit_scale_factor(observed, model, replicates, weighting, confidence);
  result.add(name, fit.factor);
  if (fit.has_interval) add_interval(result, name, fit.confidence_interval);
  if (fit_out) *fit_out = fit;
  return true;
}

// The resampled phi of each N as (N values, R) matrices: PREFIX + n_particles
// and PREFIX + resampled/... ("" : the simulated N; "extrapolation/": beyond).
void write_resampled(store::Hdf5Writer& out, const std::string& prefix,
                     const std::vector<double>& counts,
                     const std::vector<physics::ResampledPackingFractions>& resampled,
                     std::size_t resamplings) {
  const std::uint64_t p = counts.size();
  std::vector<double> lmpm_matrix, bins_matrix, mc_matrix;
  for (const auto& r : resampled) {
    lmpm_matrix.insert(lmpm_matrix.end(), r.lmpm_components.begin(), r.lmpm_components.end());
    bins_matrix.insert(bins_matrix.end(), r.lmpm_bins.begin(), r.lmpm_bins.end());
    mc_matrix.insert(mc_matrix.end(), r.master_curve.begin(), r.master_curve.end());
  }
  const std::string group = prefix.empty() ? "resampled/" : prefix;
  out.write(prefix + "n_particles", counts, {p});
  out.write(group + "lmpm_components", lmpm_matrix, {p, resamplings});
  out.write(group + "lmpm_bins", bins_matrix, {p, resamplings});
  out.write(group + "master_curve", mc_matrix, {p, resamplings});
}

}  // namespace

VariabilityStage::VariabilityStage() {
  spec_.name = "variability";
  // 2: rounding-level spreads count as none; excluded adds lone-replicate N.
  // 3: the binned LMPM's bins follow lmpm.bin_rule and lmpm.bin_diameter.
  // 4: the model spreads at N beyond the simulated ones (Fig. 4.15), table
  // variability_extrapolation.
  spec_.version = 4;
  spec_.section = "variability";
  spec_.summary = "sigma_phi against N: simulations, LMPM and master-curve resamplings, d_n, d*";
  spec_.inputs = {"packing", "master_curve"};
  spec_.provides = {"variability"};
  spec_.extra_reads = {"lmpm"};
  spec_.uses_seed = true;
  spec_.group.enabled = true;
  spec_.group.across = {kSweptCount};
  spec_.params = {
      {.name = "resamplings",
       .type = ParamType::Int,
       .default_value = 1000,
       .min = 2.0,
       .unit = "samples",
       .doc = "R: fresh samples of N particles per N for sigma_lmpm and sigma_mc (Fig. 4.13: "
              "1000); at least the replicates per N"},
      {.name = "realisations",
       .type = ParamType::Int,
       .default_value = 1000,
       .min = 2.0,
       .doc = "realisations of sigma_lmpm for the distribution of d* (Fig. 4.14: 1000)"},
      confidence_param("confidence level of every interval"),
      {.name = "fit_weighting",
       .type = ParamType::String,
       .default_value = "relative",
       .choices = {"relative", "uniform"},
       .doc = "relative: each N weighted by the precision of its sigma (replicates - 1); "
              "uniform: the thesis's plain distance"},
      {.name = "target_sigma_phi",
       .type = ParamType::Float,
       .default_value = 1e-3,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "the spread of phi wanted: n_for_target_sigma is the N at which d_n / sqrt(N) "
              "reaches it"},
      {.name = "master_curve_specific_volume",
       .type = ParamType::String,
       .default_value = "mean",
       .choices = {"mean", "volume_weighted"},
       .doc = "which specific volume of the master curve predicts phi: the bin mean e_i (the "
              "thesis) or sum V_cell / sum V_p"},
      {.name = "extrapolation_factor",
       .type = ParamType::Float,
       .default_value = 10.0,
       .min = 1.0,
       .max = 1e4,
       .doc = "the model spreads are resampled beyond the simulated N, up to this multiple of "
              "the largest (Fig. 4.15; resampling needs no simulation); 1: none"},
      {.name = "extrapolation_points",
       .type = ParamType::Int,
       .default_value = 3,
       .min = 0.0,
       .max = 20.0,
       .unit = "N values",
       .doc = "N values beyond the largest simulated one, spread evenly in log N up to "
              "extrapolation_factor times it (0: none)"},
      {.name = "master_curve_nodes",
       .type = ParamType::Int,
       .default_value = 200,
       .min = 1.0,
       .unit = "nodes",
       .doc = "nodes of the master curve pooled from the group's packings"},
  };
  spec_.tables = {
      {"variability",
       {{"point", ColumnType::Text, "", "the blend's swept values (all but N), JSON"},
        {"n_particles", ColumnType::Integer, "particles", "N, sampling.target_n"},
        {"replicates", ColumnType::Integer, "", "replicates with a packing fraction"},
        {"excluded", ColumnType::Integer, "", "replicates excluded (failed, invalid, no phi)"},
        {"phi_mean", ColumnType::Real, "", "mean simulated phi"},
        {"sigma_sim", ColumnType::Real, "", "standard deviation of the simulated phi"},
        {"sigma_sim_ci_low", ColumnType::Real, "", "chi-square interval of sigma_sim, low"},
        {"sigma_sim_ci_high", ColumnType::Real, "", "chi-square interval of sigma_sim, high"},
        {"sqrt_n_sigma_sim", ColumnType::Real, "", "sqrt(N) sigma_sim (Fig. 4.13 right)"},
        {"phi_lmpm_mean", ColumnType::Real, "", "mean LMPM phi of the R samples, component means"},
        {"sigma_lmpm", ColumnType::Real, "", "std of the LMPM phi, component means"},
        {"phi_lmpm_bins_mean", ColumnType::Real, "", "mean LMPM phi, size bins"},
        {"sigma_lmpm_bins", ColumnType::Real, "", "std of the LMPM phi, size bins"},
        {"phi_mc_mean", ColumnType::Real, "", "mean master-curve phi over the R samples"},
        {"sigma_mc", ColumnType::Real, "", "std of the master-curve phi over the R samples"},
        {"dn_over_sqrt_n", ColumnType::Real, "", "the fit d_n / sqrt(N)"},
        {"power_law_sigma", ColumnType::Real, "", "the fit A N^b"},
        {"dstar_sigma_lmpm", ColumnType::Real, "", "d* sigma_lmpm"},
        {"dstar_sigma_lmpm_mean", ColumnType::Real, "",
         "mean of d*_b sigma_lmpm,b over the realisations (Fig. 4.14 left)"},
        {"dstar_sigma_lmpm_std", ColumnType::Real, "", "their standard deviation"},
        {"dstar_sigma_lmpm_bins", ColumnType::Real, "", "d*_bins sigma_lmpm_bins"}},
       "one row per N of the blend: the spreads and the fits"},
      {"variability_dstar",
       {{"point", ColumnType::Text, "", "the blend's swept values (all but N), JSON"},
        {"classes", ColumnType::Text, "", "components or bins"},
        {"realisation", ColumnType::Integer, "", "from 1"},
        {"d_star", ColumnType::Real, "", "d* of this realisation of sigma_lmpm"}},
       "the distribution of d* (Fig. 4.14 right, Figs. C.10-C.12)"},
      {"variability_extrapolation",
       {{"point", ColumnType::Text, "", "the blend's swept values (all but N), JSON"},
        {"n_particles", ColumnType::Integer, "particles", "N beyond the simulated ones"},
        {"phi_lmpm_mean", ColumnType::Real, "", "mean LMPM phi of the R samples, component means"},
        {"sigma_lmpm", ColumnType::Real, "", "std of the LMPM phi, component means"},
        {"sigma_lmpm_bins", ColumnType::Real, "", "std of the LMPM phi, size bins"},
        {"sigma_mc", ColumnType::Real, "", "std of the master-curve phi over the R samples"},
        {"sqrt_n_sigma_lmpm", ColumnType::Real, "", "sqrt(N) sigma_lmpm: constant if sigma_lmpm ~ N^-1/2"},
        {"dn_over_sqrt_n", ColumnType::Real, "", "the fit d_n / sqrt(N) at this N"},
        {"power_law_sigma", ColumnType::Real, "", "the fit A N^b at this N"},
        {"dstar_sigma_lmpm", ColumnType::Real, "",
         "d* sigma_lmpm: the simulations' spread predicted from the LMPM (Sec. 4.2)"}},
       "the model spreads resampled at N beyond the simulated ones (Fig. 4.15)"},
  };
}

StageResult VariabilityStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  const json& lmpm = context.params.at("lmpm");
  const double confidence = section.at("confidence").get<double>();
  const physics::FitWeighting weighting =
      weighting_from_name(section.at("fit_weighting").get<std::string>());
  const std::size_t resamplings = section.at("resamplings").get<std::size_t>();
  const std::size_t realisations = section.at("realisations").get<std::size_t>();
  const double target_sigma = section.at("target_sigma_phi").get<double>();

  const std::map<long long, CountPoint> by_count = points_by_count(context.members);
  std::vector<const CountPoint*> points;  // N with >= 2 replicates, ascending
  std::size_t excluded = 0;  // scenes whose phi enters no spread
  for (const auto& [n, point] : by_count) {
    // An N with a single usable replicate has no spread: its scene is
    // excluded too, so that members = sum of replicates + excluded.
    excluded += point.phi.size() >= 2 ? point.members - point.phi.size() : point.members;
    if (point.phi.size() >= 2) points.push_back(&point);
    if (point.phi.size() > resamplings) {
      throw StageFailure(fmt::format(
          "variability.resamplings ({}) must be at least the replicates per N ({} at N = {})",
          resamplings, point.phi.size(), n));
    }
  }
  if (points.size() < 2) {
    throw StageFailure(
        fmt::format("variability needs at least two N with two replicates each; "
                    "{} of {} N qualify",
                    points.size(), by_count.size()));
  }

  const auto curve_points = pooled_master_curve(
      context.members,
      section.at("master_curve_specific_volume").get<std::string>() == "volume_weighted");
  if (curve_points.empty()) throw StageFailure("no usable master curve among the group's packings");
  const physics::MasterCurveLookup curve(curve_points,
                                         section.at("master_curve_nodes").get<std::size_t>());

  physics::ResamplingSettings settings;
  settings.resamplings = resamplings;
  settings.initial_porosity = lmpm.at("n0").get<double>();
  settings.bins = lmpm.at("bins").get<std::size_t>();
  settings.class_diameter = bin_diameter_from_name(lmpm.at("class_diameter").get<std::string>());
  settings.bin_diameter = bin_diameter_from_name(lmpm.at("bin_diameter").get<std::string>());
  try {
    settings.bin_rule = physics::bin_rule_from_name(lmpm.at("bin_rule").get<std::string>());
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }
  settings.options.unmixed_volume =
      unmixed_volume_from_name(lmpm.at("unmixed_volume").get<std::string>());
  settings.master_curve = &curve;

  // R fresh samples of the blend at N particles, from a stream of N's own.
  const auto resample = [&](const GroupMember& blend, long long n) {
    context.report_progress(fmt::format("resampling {} samples of N={}", resamplings, n));
    physics::SamplingRequest request = sampling_request_from_params(blend.params);
    request.target_count = static_cast<std::uint64_t>(n);
    physics::RandomStream stream(derived_seed(context.seed, static_cast<std::uint64_t>(n)));
    try {
      return physics::resample_packing_fractions(request, settings, stream);
    } catch (const std::invalid_argument& e) {
      throw StageFailure(fmt::format("resampling N = {}: {}", n, e.what()));
    }
  };

  // Per N: the simulated spread and the resampled model spreads.
  std::vector<double> counts, sigma_sim, sigma_lmpm, sigma_bins, sigma_mc;
  std::vector<std::size_t> replicates;
  std::vector<physics::SampleStatistics> sim_stats;
  std::vector<physics::ResampledPackingFractions> resampled;
  for (const CountPoint* point : points) {
    resampled.push_back(resample(*point->blend, point->particles));
    sim_stats.push_back(physics::sample_statistics(point->phi));
    counts.push_back(static_cast<double>(point->particles));
    replicates.push_back(point->phi.size());
    sigma_sim.push_back(sim_stats.back().standard_deviation);
    sigma_lmpm.push_back(model_spread(resampled.back().lmpm_components));
    sigma_bins.push_back(model_spread(resampled.back().lmpm_bins));
    sigma_mc.push_back(model_spread(resampled.back().master_curve));
  }

  StageResult result;
  result.add("points", static_cast<double>(points.size()), "N values");
  result.add("members", static_cast<double>(context.members.size()), "scenes");
  result.add("excluded", static_cast<double>(excluded), "scenes");

  // d_n / sqrt(N) (Sec. 4.2, Fig. 4.14) and the particles for the target.
  const physics::ScaleFactorFit dn = physics::fit_scale_factor(
      sigma_sim, physics::inverse_square_roots(counts), replicates, weighting, confidence);
  result.add("d_n", dn.factor);
  result.add("d_n_standard_error", dn.standard_error);
  if (dn.has_interval) add_interval(result, "d_n", dn.confidence_interval);
  result.add("target_sigma_phi", target_sigma);
  result.add("n_for_target_sigma", physics::particles_for_target_spread(dn.factor, target_sigma),
             "particles");
  if (dn.has_interval && dn.confidence_interval.low > 0.0) {
    add_interval(result, "n_for_target_sigma",
                 {physics::particles_for_target_spread(dn.confidence_interval.low, target_sigma),
                  physics::particles_for_target_spread(dn.confidence_interval.high, target_sigma)});
  }

  // sigma_sim = A N^b against the hypothesis b = -1/2 (Sec. 4.2, 5.3).
  bool has_power_law =
      std::all_of(sigma_sim.begin(), sigma_sim.end(), [](double s) { return s > 0; });
  physics::PowerLawFit law;
  if (has_power_law) {
    law = physics::fit_power_law(counts, sigma_sim, replicates, weighting, confidence);
    result.add("exponent", law.exponent);
    result.add("prefactor", law.prefactor);
    if (law.has_interval) {
      result.add("exponent_standard_error", law.exponent_standard_error);
      add_interval(result, "exponent", law.exponent_confidence_interval);
      result.add("exponent_t_vs_half", law.t_statistic);
      result.add("exponent_p_value_vs_half", law.p_value);
    }
    if (law.exponent < 0.0) {
      result.add("n_for_target_sigma_power_law",
                 std::pow(target_sigma / law.prefactor, 1.0 / law.exponent), "particles");
    }
  }
  // The models' own exponents (Fig. 4.15), over R samples per N.
  const std::vector<std::size_t> resampled_counts(points.size(), resamplings);
  for (const auto& [name, sigma] :
       {std::pair<std::string, const std::vector<double>*>{"lmpm", &sigma_lmpm},
        {"lmpm_bins", &sigma_bins},
        {"mc", &sigma_mc}}) {
    if (!std::all_of(sigma->begin(), sigma->end(), [](double s) { return s > 0; })) continue;
    const physics::PowerLawFit model_law =
        physics::fit_power_law(counts, *sigma, resampled_counts, weighting, confidence);
    result.add("exponent_" + name, model_law.exponent);
    if (model_law.has_interval)
      add_interval(result, "exponent_" + name, model_law.exponent_confidence_interval);
  }

  // d* against each model (Sec. 4.2, Fig. 4.14), and its distribution.
  physics::ScaleFactorFit dstar, dstar_bins;
  const bool has_dstar = add_scale_factor(result, "d_star", sigma_sim, sigma_lmpm, replicates,
                                          weighting, confidence, &dstar);
  const bool has_dstar_bins = add_scale_factor(result, "d_star_bins", sigma_sim, sigma_bins,
                                               replicates, weighting, confidence, &dstar_bins);
  add_scale_factor(result, "d_star_mc", sigma_sim, sigma_mc, replicates, weighting, confidence);

  const std::string point_label = point_text(*points.front()->blend, kSweptCount);
  physics::RandomStream dstar_stream(derived_seed(context.seed, kScaleFactorSalt));
  physics::ScaleFactorDistribution distribution, distribution_bins;
  for (const bool bins : {false, true}) {
    if (!(bins ? has_dstar_bins : has_dstar)) continue;
    std::vector<std::vector<double>> pools;
    for (const auto& r : resampled) pools.push_back(bins ? r.lmpm_bins : r.lmpm_components);
    physics::ScaleFactorDistribution& d = bins ? distribution_bins : distribution;
    try {
      d = physics::scale_factor_distribution(sigma_sim, pools, replicates, realisations,
                                             weighting, dstar_stream);
    } catch (const std::invalid_argument& e) {
      // A drawn subset whose values are all equal: the model resolves
      // phi too coarsely at this N for a distribution of d*.
      throw StageFailure(std::string("the distribution of d*: ") + e.what());
    }
    const std::string name = bins ? "d_star_bins" : "d_star";
    result.add(name + "_mean", d.statistics.mean);
    result.add(name + "_std", d.statistics.standard_deviation);
    result.add(name + "_cov", d.coefficient_of_variation);
    result.add(name + "_p2_5", d.percentile_2_5);
    result.add(name + "_p97_5", d.percentile_97_5);
    for (std::size_t b = 0; b < d.factors.size(); ++b) {
      result.add_row("variability_dstar",
                     {point_label, bins ? "bins" : "components", b + 1, d.factors[b]});
    }
  }

  for (std::size_t i = 0; i < points.size(); ++i) {
    const physics::Interval ci =
        physics::standard_deviation_confidence_interval(sigma_sim[i], replicates[i], confidence);
    const auto mean_of = [](const std::vector<double>& v) {
      return physics::sample_statistics(v).mean;
    };
    result.add_row("variability",
                   {point_label,
                    points[i]->particles,
                    replicates[i],
                    points[i]->members - replicates[i],
                    sim_stats[i].mean,
                    sigma_sim[i],
                    ci.low,
                    ci.high,
                    std::sqrt(counts[i]) * sigma_sim[i],
                    mean_of(resampled[i].lmpm_components),
                    sigma_lmpm[i],
                    mean_of(resampled[i].lmpm_bins),
                    sigma_bins[i],
                    mean_of(resampled[i].master_curve),
                    sigma_mc[i],
                    dn.factor / std::sqrt(counts[i]),
                    nullable(has_power_law, law.prefactor * std::pow(counts[i], law.exponent)),
                    nullable(has_dstar, dstar.factor * sigma_lmpm[i]),
                    nullable(has_dstar, has_dstar ? distribution.scaled_model_mean[i] : 0.0),
                    nullable(has_dstar, has_dstar ? distribution.scaled_model_std[i] : 0.0),
                    nullable(has_dstar_bins, dstar_bins.factor * sigma_bins[i])});
  }

  // Fig. 4.15: the model spreads beyond the simulated N (a resampling needs
  // no simulation), with what the fits and d* predict for the simulations
  // there. The thesis finds the model spreads roughly ~ N^-1/2.
  const double extrapolation_factor = section.at("extrapolation_factor").get<double>();
  const int extrapolation_points = section.at("extrapolation_points").get<int>();
  std::vector<double> extra_counts;
  std::vector<physics::ResampledPackingFractions> extra_resampled;
  for (int k = 1; extrapolation_factor > 1.0 && k <= extrapolation_points; ++k) {
    const double largest = extra_counts.empty() ? counts.back() : extra_counts.back();
    const double n = std::round(counts.back() *
                                std::pow(extrapolation_factor, double(k) / extrapolation_points));
    if (n <= largest) continue;  // a factor too small for this many points
    extra_resampled.push_back(resample(*points.back()->blend, static_cast<long long>(n)));
    extra_counts.push_back(n);
  }
  for (std::size_t i = 0; i < extra_counts.size(); ++i) {
    const physics::ResampledPackingFractions& r = extra_resampled[i];
    const double n = extra_counts[i];
    const double spread_lmpm = model_spread(r.lmpm_components);
    result.add_row("variability_extrapolation",
                   {point_label, static_cast<long long>(n),
                    physics::sample_statistics(r.lmpm_components).mean, spread_lmpm,
                    model_spread(r.lmpm_bins), model_spread(r.master_curve),
                    std::sqrt(n) * spread_lmpm, dn.factor / std::sqrt(n),
                    nullable(has_power_law, law.prefactor * std::pow(n, law.exponent)),
                    nullable(has_dstar, dstar.factor * spread_lmpm)});
  }

  store::Hdf5Writer out(context.output_dir / "variability.h5", context.identity);
  write_resampled(out, "", counts, resampled, resamplings);
  // Under their own group, so that the arrays of the simulated N stay as they were.
  if (!extra_counts.empty()) {
    write_resampled(out, "extrapolation/", extra_counts, extra_resampled, resamplings);
  }
  if (has_dstar)
    out.write("d_star/components", distribution.factors, {distribution.factors.size()});
  if (has_dstar_bins) {
    out.write("d_star/bins", distribution_bins.factors, {distribution_bins.factors.size()});
  }
  out.close();
  return result;
}

}  // namespace ppipe::stages
