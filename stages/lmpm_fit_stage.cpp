#include "stages/lmpm_fit_stage.h"

#include <fmt/format.h>

#include "stages/confidence_param.h"
#include "stages/group_inputs.h"
#include "stages/lmpm_stage.h"
#include "stages/physics/lmpm_fit.h"

namespace ppipe::stages {

using nlohmann::json;
using ColumnType = ColumnSpec::Type;

namespace {

// One scene the fit uses.
struct FitScene {
  const GroupMember* member;
  double phi;
  long long particles;
  LmpmClassesArtifact classes;
};

}  // namespace

LmpmFitStage::LmpmFitStage() {
  spec_.name = "lmpm_fit";
  spec_.version = 1;
  spec_.section = "lmpm_fit";
  spec_.summary = "common LMPM porosity n0 fitted to the campaign's packing fractions";
  spec_.inputs = {"packing", "lmpm"};
  spec_.provides = {"lmpm_fit"};
  spec_.group.enabled = true;
  spec_.group.across = {"*"};
  spec_.params = {
      {.name = "n0_min",
       .type = ParamType::Float,
       .default_value = 0.2,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1.0,
       .max_inclusive = false,
       .doc = "lower end of the porosities searched"},
      {.name = "n0_max",
       .type = ParamType::Float,
       .default_value = 0.6,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1.0,
       .max_inclusive = false,
       .doc = "upper end of the porosities searched"},
      {.name = "grid_points",
       .type = ParamType::Int,
       .default_value = 41,
       .min = 3.0,
       .unit = "points",
       .doc = "porosities of the error curve (table lmpm_fit_curve); the search starts at the "
              "best"},
      confidence_param("confidence level of the interval of n0"),
  };
  spec_.tables = {
      {"lmpm_fit_residuals",
       {{"classes", ColumnType::Text, "", "components (component means) or bins (size bins)"},
        {"point", ColumnType::Text, "", "the scene's swept values, JSON"},
        {"replicate", ColumnType::Integer, "", "the scene's replicate, from 1"},
        {"n_particles", ColumnType::Integer, "particles", "particles in the packing"},
        {"phi", ColumnType::Real, "", "simulated packing fraction (stage packing)"},
        {"phi_lmpm", ColumnType::Real, "", "LMPM packing fraction at the fitted n0"},
        {"residual", ColumnType::Real, "", "phi - phi_lmpm"}},
       "one row per scene and class choice: the fit's residuals (Fig. 4.12, top)"},
      {"lmpm_fit_curve",
       {{"classes", ColumnType::Text, "", "components or bins"},
        {"n0", ColumnType::Real, "", "initial porosity"},
        {"mean_residual", ColumnType::Real, "", "mean of phi - phi_lmpm over the scenes"},
        {"rms_residual", ColumnType::Real, "", "root mean square of phi - phi_lmpm"},
        {"max_abs_residual", ColumnType::Real, "", "largest |phi - phi_lmpm|"}},
       "the error against porosity (Fig. 4.12, bottom), on the grid n0_min..n0_max"},
  };
}

StageResult LmpmFitStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  physics::PorosityFitOptions options;
  options.lower = section.at("n0_min").get<double>();
  options.upper = section.at("n0_max").get<double>();
  options.grid_points = section.at("grid_points").get<std::size_t>();
  options.confidence = section.at("confidence").get<double>();
  if (!(options.lower < options.upper)) {
    throw StageFailure(fmt::format("lmpm_fit.n0_min ({}) must be below lmpm_fit.n0_max ({})",
                                   options.lower, options.upper));
  }

  std::vector<FitScene> scenes;
  std::size_t excluded = 0;
  for (const GroupMember& member : context.members) {
    if (!member.ok) {
      ++excluded;
      continue;
    }
    const StageResult packing = read_stage_result(member.inputs.at("packing"));
    const auto phi = find_scalar(packing, "phi");
    if (!phi) {
      ++excluded;
      continue;
    }
    const auto particles = find_scalar(packing, "n_total");
    scenes.push_back({&member, *phi, particles ? static_cast<long long>(*particles) : 0,
                      read_lmpm_classes(member.inputs.at("lmpm") / kLmpmFileName)});
  }
  if (scenes.empty()) {
    throw StageFailure(
        fmt::format("no scene to fit: all {} were excluded (failed, invalid or "
                    "without a packing fraction)",
                    context.members.size()));
  }

  StageResult result;
  result.add("scenes", static_cast<double>(scenes.size()), "scenes");
  result.add("excluded", static_cast<double>(excluded), "scenes");
  std::vector<double> simulated;
  for (const FitScene& s : scenes) simulated.push_back(s.phi);

  for (const char* choice : {"components", "bins"}) {
    const bool by_component = std::string(choice) == "components";
    std::vector<physics::CommonPorosityLmpm> models;
    try {
      for (const FitScene& s : scenes) {
        const physics::SizeClasses& classes = by_component ? s.classes.components : s.classes.bins;
        models.emplace_back(classes.diameters, classes.volume_fractions, s.classes.options);
      }
    } catch (const std::invalid_argument& e) {
      throw StageFailure(e.what());
    }
    const physics::PorosityFit fit =
        physics::fit_common_initial_porosity(models, simulated, options);
    const std::string suffix = std::string("_") + choice;
    result.add("n0" + suffix, fit.initial_porosity);
    if (fit.has_interval) {
      result.add("n0" + suffix + "_standard_error", fit.standard_error);
      result.add("n0" + suffix + "_ci_low", fit.confidence_interval.low);
      result.add("n0" + suffix + "_ci_high", fit.confidence_interval.high);
    }
    result.add("n0" + suffix + "_at_bound", fit.at_bound ? 1.0 : 0.0);
    result.add("rms_residual" + suffix, fit.rms_residual);
    result.add("max_abs_residual" + suffix, fit.max_abs_residual);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
      result.add_row("lmpm_fit_residuals",
                     {choice, point_text(*scenes[i].member), scenes[i].member->replicate,
                      scenes[i].particles, scenes[i].phi, fit.predictions[i], fit.residuals[i]});
    }
    for (const physics::PorosityCurvePoint& p : fit.curve) {
      result.add_row("lmpm_fit_curve", {choice, p.initial_porosity, p.mean_residual, p.rms_residual,
                                        p.max_abs_residual});
    }
  }
  return result;
}

}  // namespace ppipe::stages
