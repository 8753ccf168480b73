// How the LMPM packing fraction of a sample's size bins moves with the bin
// rule and the bin count (docs/packing-models.md, "Bins of the sample"): for
// each recipe's blend, one sample of N particles (fixed counts dropped, so
// that the sample is N particles in the recipe's mass proportions), and
// phi at n0 for every rule and bin count, beside phi of the component means.
//
//   lmpm_binning_bench [N=20000] RECIPE...
//
// Prints one CSV line per recipe, rule and bin count.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/recipe.h"
#include "stages/blend_sampling.h"
#include "stages/physics/lmpm.h"
#include "stages/physics/lmpm_common_porosity.h"
#include "stages/physics/lmpm_sample_classes.h"
#include "stages/registry.h"

using namespace ppipe;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: lmpm_binning_bench N RECIPE...\n");
    return 2;
  }
  const std::uint64_t n = std::strtoull(argv[1], nullptr, 10);
  const double n0 = physics::kLmpmThesisInitialPorosity;
  std::printf("recipe,rule,class_diameter,bins,classes,phi_bins,phi_components\n");
  for (int a = 2; a < argc; ++a) {
    const pipeline::Recipe recipe = pipeline::load_recipe(argv[a], stages::default_registry());
    const auto points = pipeline::sweep_points(recipe.sweep);
    const nlohmann::json params = pipeline::scene_parameters(recipe, points.front());
    physics::SamplingRequest request = stages::sampling_request_from_params(params);
    for (auto& component : request.components) component.fixed_count = 0;
    request.target_count = n;
    physics::RandomStream stream(recipe.seed);
    const physics::ParticleSample sample = physics::sample_particles(request, stream);
    const physics::SizeClasses by_component = physics::size_classes_from_components(
        sample.diameters_um, sample.components, request.components.size(),
        physics::BinDiameter::ArithmeticMean);
    const double phi_components =
        physics::lmpm_packing_fraction(by_component.diameters, by_component.volume_fractions, n0)
            .packing_fraction;
    for (auto rule : {physics::BinRule::LogDiameter, physics::BinRule::EqualVolume,
                      physics::BinRule::EqualCount}) {
      for (auto diameter : {physics::BinDiameter::ArithmeticMean,
                            physics::BinDiameter::VolumeWeightedMean})
      for (std::size_t bins : {5, 10, 20, 30, 50, 100, 200, 500, 1000}) {
        const physics::SizeClasses classes =
            physics::size_classes_from_bins(sample.diameters_um, bins, rule, diameter);
        const double phi = physics::CommonPorosityLmpm(classes.diameters,
                                                       classes.volume_fractions, {})
                               .packing_fraction(n0);
        std::printf("%s,%s,%s,%zu,%zu,%.4f,%.4f\n", recipe.campaign.c_str(),
                    physics::bin_rule_name(rule),
                    diameter == physics::BinDiameter::ArithmeticMean ? "D10" : "D43", bins, classes.diameters.size(), phi,
                    phi_components);
      }
    }
  }
  return 0;
}
