#include "stages/lmpm_stage.h"

#include <algorithm>
#include <stdexcept>

#include "stages/physics/lmpm_common_porosity.h"
#include "stages/physics/lmpm_sample_classes.h"
#include "stages/sample_stage.h"

namespace ppipe::stages {

using nlohmann::json;

namespace {

const char* unmixed_volume_name(physics::UnmixedVolume v) {
  return v == physics::UnmixedVolume::OwnClass ? "own_class" : "controlling_mixture";
}

std::vector<std::int32_t> as_int32(const std::vector<std::size_t>& counts) {
  return std::vector<std::int32_t>(counts.begin(), counts.end());
}

}  // namespace

physics::BinDiameter bin_diameter_from_name(const std::string& name) {
  if (name == "arithmetic_mean") return physics::BinDiameter::ArithmeticMean;
  if (name == "volume_weighted_mean") return physics::BinDiameter::VolumeWeightedMean;
  throw StageFailure("unknown class diameter " + name);
}

physics::UnmixedVolume unmixed_volume_from_name(const std::string& name) {
  if (name == "own_class") return physics::UnmixedVolume::OwnClass;
  if (name == "controlling_mixture") return physics::UnmixedVolume::ControllingMixture;
  throw StageFailure("unknown unmixed volume " + name);
}

LmpmStage::LmpmStage() {
  spec_.name = "lmpm";
  // 2: no class diameter for a component absent from the sample; 3: the bin
  // rule and the bins' own class diameter (equal-volume bins, D[4,3]).
  spec_.version = 3;
  spec_.section = "lmpm";
  spec_.summary = "LMPM packing fraction of the sample: component means and size bins";
  spec_.inputs = {"sample"};
  spec_.provides = {"lmpm"};
  spec_.params = {
      {.name = "n0",
       .type = ParamType::Float,
       .default_value = physics::kLmpmThesisInitialPorosity,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1.0,
       .max_inclusive = false,
       .doc = "initial porosity of every class (Sec. 4.2: 0.361, the fit to the simulations)"},
      {.name = "bins",
       .type = ParamType::Int,
       .default_value = 200,
       .min = 1.0,
       .unit = "bins",
       .doc = "size bins of the sample for phi_lmpm_bins (Sec. 5.3), at most; at most one per "
              "particle (docs/packing-models.md, \"Bins of the sample\")"},
      {.name = "bin_rule",
       .type = ParamType::String,
       .default_value = "equal_volume",
       .choices = {"equal_volume", "log_diameter", "equal_count"},
       .doc = "where the bin edges lie: equal solid volume per bin (converges with the bin "
              "count), equal widths in ln d, or equal particle counts (the master curve's bins; "
              "does not converge on the thesis blends)"},
      {.name = "bin_diameter",
       .type = ParamType::String,
       .default_value = "volume_weighted_mean",
       .choices = {"arithmetic_mean", "volume_weighted_mean"},
       .doc = "diameter of a size bin: D[4,3] of its particles (converges fastest) or D[1,0]"},
      {.name = "class_diameter",
       .type = ParamType::String,
       .default_value = "arithmetic_mean",
       .choices = {"arithmetic_mean", "volume_weighted_mean"},
       .doc = "diameter of a component class: mean D[1,0] of its particles (the thesis) or "
              "D[4,3]"},
      {.name = "unmixed_volume",
       .type = ParamType::String,
       .default_value = "own_class",
       .choices = {"own_class", "controlling_mixture"},
       .doc = "specific volume of classes outside the controlling mixture: their own (Yu & "
              "Standish) or the mixture's (the thesis authors' scripts); docs/packing-models.md"},
  };
}

StageResult LmpmStage::run(const StageContext& context) const {
  const json& section = context.params.at(spec_.section);
  const double n0 = section.at("n0").get<double>();
  const physics::BinDiameter class_diameter =
      bin_diameter_from_name(section.at("class_diameter").get<std::string>());
  const physics::BinDiameter bin_diameter =
      bin_diameter_from_name(section.at("bin_diameter").get<std::string>());
  physics::LmpmOptions options;
  options.unmixed_volume =
      unmixed_volume_from_name(section.at("unmixed_volume").get<std::string>());

  store::Hdf5Reader sample(context.input("sample") / kSampleFileName);
  const std::vector<double> diameters_um = sample.read_doubles("diameters_um");
  const std::vector<std::int32_t> components = sample.read_ints("components");
  const std::vector<std::string> names = sample.read_strings("component_names");
  if (diameters_um.empty()) throw StageFailure("the sample holds no particles");
  const std::size_t max_bins =
      std::min<std::size_t>(section.at("bins").get<std::size_t>(), diameters_um.size());

  physics::SizeClasses by_component, by_bin;
  physics::LmpmResult component_result;
  double phi_bins = 0.0;
  try {
    by_component = physics::size_classes_from_components(diameters_um, components, names.size(),
                                                         class_diameter);
    component_result = physics::lmpm_packing_fraction(by_component.diameters,
                                                      by_component.volume_fractions, n0, options);
    by_bin = physics::size_classes_from_bins(
        diameters_um, max_bins, physics::bin_rule_from_name(section.at("bin_rule").get<std::string>()),
        bin_diameter);
    phi_bins = physics::CommonPorosityLmpm(by_bin.diameters, by_bin.volume_fractions, options)
                   .packing_fraction(n0);
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }

  store::Hdf5Writer out(context.output_dir / kLmpmFileName, context.identity);
  out.write("components/diameters_um", by_component.diameters, {by_component.diameters.size()});
  out.write("components/volume_fractions", by_component.volume_fractions,
            {by_component.volume_fractions.size()});
  const std::size_t bins = by_bin.diameters.size();  // fewer than max_bins when some are empty
  out.write("bins/diameters_um", by_bin.diameters, {bins});
  out.write("bins/volume_fractions", by_bin.volume_fractions, {bins});
  out.write("bins/particle_counts", as_int32(by_bin.particle_counts), {bins});
  out.write_attribute("n0", n0);
  out.write_attribute("critical_entrance_ratio", options.critical_entrance_ratio);
  out.write_attribute("unmixed_volume", std::string(unmixed_volume_name(options.unmixed_volume)));
  out.close();

  StageResult result;
  result.add("phi_lmpm_components", component_result.packing_fraction);
  result.add("phi_lmpm_bins", phi_bins);
  result.add("n0", n0);
  result.add("bins", static_cast<double>(bins), "bins");
  result.add("n_total", static_cast<double>(diameters_um.size()), "particles");
  result.add("controlling_component", static_cast<double>(component_result.controlling_class));
  for (std::size_t k = 0; k < names.size(); ++k) {
    const int c = static_cast<int>(k);
    // A component absent from this sample has no class diameter (its
    // placeholder would enter the ensemble's statistics as a real one).
    if (by_component.particle_counts[k] > 0) {
      result.add_component(c, "lmpm_diameter_um", by_component.diameters[k], "um");
    }
    result.add_component(c, "lmpm_volume_fraction", by_component.volume_fractions[k]);
    if (component_result.partial_specific_volumes[k]) {
      result.add_component(c, "partial_specific_volume",
                           *component_result.partial_specific_volumes[k]);
    }
  }
  return result;
}

LmpmClassesArtifact read_lmpm_classes(const std::filesystem::path& file) {
  store::Hdf5Reader in(file);
  LmpmClassesArtifact artifact;
  artifact.components.diameters = in.read_doubles("components/diameters_um");
  artifact.components.volume_fractions = in.read_doubles("components/volume_fractions");
  artifact.bins.diameters = in.read_doubles("bins/diameters_um");
  artifact.bins.volume_fractions = in.read_doubles("bins/volume_fractions");
  for (std::int32_t count : in.read_ints("bins/particle_counts")) {
    artifact.bins.particle_counts.push_back(static_cast<std::size_t>(count));
  }
  artifact.initial_porosity = in.read_double_attribute("n0");
  artifact.options.critical_entrance_ratio = in.read_double_attribute("critical_entrance_ratio");
  artifact.options.unmixed_volume =
      unmixed_volume_from_name(in.read_string_attribute("unmixed_volume"));
  return artifact;
}

}  // namespace ppipe::stages
