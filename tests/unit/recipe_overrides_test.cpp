// `--set section.param=value`: the same rules as the file, errors that
// name the --set argument, and an effective recipe that parses back to
// the same recipe.
#include <gtest/gtest.h>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/registry.h"
#include "store/digest.h"

namespace ppipe::pipeline {
namespace {

const char* kRecipe = R"(campaign: test
seed: 3
# a comment the effective recipe of a run without --set keeps
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 0.2, mean_um: 16, std_um: 4.22}
  - {name: filler, density_kg_m3: 1539, mass_fraction: 0.8, mean_um: 68, std_um: 5.65}
placement:
  phi0: 0.05
sweep:
  replicates: 2
  grid:
    sampling.tolerance: [0.01, 0.02]
outputs: [place]
)";

Recipe parse(const std::vector<std::string>& sets) {
  return parse_recipe(kRecipe, "blend.yaml", stages::default_registry(), sets);
}

std::string error_of(const std::vector<std::string>& sets) {
  try {
    parse(sets);
  } catch (const RecipeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(RecipeOverrides, ReplaceTheFileValueAndFillAMissingSection) {
  const Recipe plain = parse({});
  EXPECT_DOUBLE_EQ(plain.params["placement"]["phi0"].get<double>(), 0.05);
  EXPECT_EQ(plain.effective_text, kRecipe);  // no --set: the file's bytes, comments and all
  EXPECT_EQ(plain.text_digest, store::digest_hex(kRecipe));

  // placement is in the file; max_attempts is not in it.
  const Recipe set = parse({"placement.phi0=0.1", "placement.max_attempts=500"});
  EXPECT_DOUBLE_EQ(set.params["placement"]["phi0"].get<double>(), 0.1);
  EXPECT_EQ(set.params["placement"]["max_attempts"].get<int>(), 500);
  EXPECT_EQ(set.text, kRecipe);
  EXPECT_EQ(set.overrides, (std::vector<std::string>{"placement.phi0=0.1",
                                                     "placement.max_attempts=500"}));
  EXPECT_NE(set.text_digest, plain.text_digest);
  EXPECT_EQ(set.text_digest, store::digest_hex(set.effective_text));
  // The effective recipe is a recipe: it parses to the same parameters,
  // sweep and scenes without any --set.
  const Recipe again = parse_recipe(set.effective_text, "effective.yaml",
                                    stages::default_registry());
  EXPECT_EQ(again.params, set.params);
  EXPECT_EQ(again.campaign, "test");
  EXPECT_EQ(expand_scenes(again).size(), 4u);  // 2 tolerances x 2 replicates
  EXPECT_EQ(again.effective_text, set.effective_text);

  const Recipe added = parse({"lmpm.bins=50"});  // no lmpm section in the file
  EXPECT_EQ(added.params["lmpm"]["bins"].get<int>(), 50);
}

TEST(RecipeOverrides, BadOverridesGetTheFilesMessagesNamingTheArgument) {
  // As the file's "unknown key 'phi_0' in 'placement' (did you mean 'phi0'?)".
  EXPECT_EQ(error_of({"placement.phi_0=0.1"}),
            "--set placement.phi_0=0.1: unknown key 'phi_0' in 'placement' (did you mean "
            "'phi0'?)");
  EXPECT_EQ(error_of({"placment.phi0=0.1"}),
            "--set placment.phi0=0.1: unknown key 'placment' (did you mean 'placement'?)");
  // As the file's "placement.phi0 must be a number (got 'dense')".
  EXPECT_EQ(error_of({"placement.phi0=dense"}),
            "--set placement.phi0=dense: placement.phi0 must be a number (got 'dense')");
  // The range of phi0 is (0, 0.6].
  EXPECT_EQ(error_of({"placement.phi0=0.7"}),
            "--set placement.phi0=0.7: placement.phi0 must be > 0 and <= 0.6 (got 0.7)");
  EXPECT_EQ(error_of({"placement.phi0"}).rfind("--set placement.phi0: expected section.param=value", 0),
            0u);
  EXPECT_EQ(error_of({"placement.phi0="}), "--set placement.phi0=: no value for placement.phi0 "
                                           "after '='");
  EXPECT_EQ(error_of({"placement.phi0=0.1", "placement.phi0=0.2"}),
            "--set placement.phi0=0.2: placement.phi0 is set twice");
  EXPECT_EQ(error_of({"sampling.tolerance=0.05"}),
            "--set sampling.tolerance=0.05: sampling.tolerance is swept in the recipe (at "
            "blend.yaml:12:5); a swept parameter cannot be set for the run");
  EXPECT_NE(error_of({"components.API.mean_um=3"}).find("edit the recipe for components"),
            std::string::npos);
}

}  // namespace
}  // namespace ppipe::pipeline
