// Recipe validation: every error names file, line and column, and says
// what is wrong; a valid recipe gets its defaults.
#include <gtest/gtest.h>

#include "pipeline/cli/commands.h"
#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/registry.h"

namespace ppipe::pipeline {
namespace {

const char* kValid = R"(campaign: test
seed: 3
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 0.2, mean_um: 16, std_um: 4.22}
  - {name: filler, density_kg_m3: 1539, mass_fraction: 0.8, mean_um: 68, std_um: 5.65}
sampling:
  tolerance: 1e-2
placement:
  phi0: 0.05
sweep:
  replicates: 2
  grid:
    placement.phi0: [0.05, 0.1]
outputs: [place]
)";

Recipe parse(const std::string& text) {
  return parse_recipe(text, "blend.yaml", stages::default_registry());
}

// The message for `text`, which must be invalid.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const RecipeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Recipe, ValidRecipeGetsDefaults) {
  const Recipe r = parse(kValid);
  EXPECT_EQ(r.campaign, "test");
  EXPECT_EQ(r.seed, 3u);
  EXPECT_DOUBLE_EQ(r.params["sampling"]["tolerance"].get<double>(), 1e-2);
  EXPECT_TRUE(r.params["sampling"]["target_n"].is_null());
  EXPECT_EQ(r.params["placement"]["max_attempts"].get<int>(), 100000);
  EXPECT_EQ(r.sweep.replicates, 2);
  ASSERT_EQ(r.sweep.grid.size(), 1u);
  EXPECT_EQ(r.outputs, std::vector<std::string>{"place"});
  EXPECT_EQ(expand_scenes(r).size(), 4u);
}

TEST(Recipe, YamlSyntaxError) {
  EXPECT_EQ(error_of("campaign: [unclosed\n"),
            "blend.yaml:2:1: YAML syntax error: end of sequence flow not found");
}

TEST(Recipe, UnknownKeySuggestsTheNearest) {
  EXPECT_EQ(error_of(replaced(kValid, "  phi0: 0.05\n", "  phi_0: 0.05\n")),
            "blend.yaml:9:3: unknown key 'phi_0' in 'placement' (did you mean 'phi0'?)");
  EXPECT_EQ(error_of(replaced(kValid, "sampling:", "sampeling:")),
            "blend.yaml:6:1: unknown key 'sampeling' (did you mean 'sampling'?)");
  EXPECT_EQ(error_of(replaced(kValid, "mean_um: 16", "mean: 16")),
            "blend.yaml:4:58: unknown key 'mean' in a component (did you mean 'mean_um'?)");
}

TEST(Recipe, WrongType) {
  EXPECT_EQ(error_of(replaced(kValid, "phi0: 0.05\n", "phi0: dense\n")),
            "blend.yaml:9:9: placement.phi0 must be a number (got 'dense')");
  EXPECT_EQ(error_of(replaced(kValid, "replicates: 2", "replicates: 2.5")),
            "blend.yaml:11:15: sweep.replicates must be a whole number (got '2.5')");
}

TEST(Recipe, NegativeOrZeroWidth) {
  EXPECT_EQ(error_of(replaced(kValid, "std_um: 4.22", "std_um: -1")),
            "blend.yaml:4:79: components[0].std_um must be > 0 and <= 1000000 (got -1)");
  EXPECT_EQ(error_of(replaced(kValid, "std_um: 4.22", "std_um: 0")),
            "blend.yaml:4:79: components[0].std_um must be > 0 and <= 1000000 (got 0)");
}

TEST(Recipe, ZeroOrNegativeDensity) {
  EXPECT_EQ(error_of(replaced(kValid, "density_kg_m3: 1291", "density_kg_m3: 0")),
            "blend.yaml:4:32: components[0].density_kg_m3 must be > 0 (got 0)");
}

TEST(Recipe, FractionsThatDoNotAddUp) {
  EXPECT_EQ(error_of(replaced(kValid, "mass_fraction: 0.8", "mass_fraction: 0.7")),
            "blend.yaml:4:3: the mass_fractions add up to 0.9, not 1 (within 1e-6)");
  // Within 1e-6 is accepted: fractions from a spreadsheet rarely sum exactly.
  EXPECT_NO_THROW(parse(replaced(kValid, "mass_fraction: 0.8", "mass_fraction: 0.8000005")));
}

TEST(Recipe, FractionsCheckedAtEverySweepPoint) {
  const std::string swept =
      replaced(kValid, "    placement.phi0: [0.05, 0.1]\n",
               "    placement.phi0: [0.05, 0.1]\n  zip:\n    components.API.mass_fraction: [0.2, 0.3]\n");
  EXPECT_EQ(error_of(swept), "blend.yaml:15:36: the mass_fractions add up to 1.1, not 1 (within 1e-6)");
}

TEST(Recipe, ImpossibleParticleCount) {
  EXPECT_EQ(error_of(replaced(kValid, "  tolerance: 1e-2\n", "  target_n: 0\n")),
            "blend.yaml:7:13: sampling.target_n must be >= 1 (got 0)");
  EXPECT_EQ(error_of(replaced(kValid, "  tolerance: 1e-2\n", "  target_n: -5\n")),
            "blend.yaml:7:13: sampling.target_n must be >= 1 (got -5)");
  const std::string too_many = "  target_n: " + std::to_string(max_particles_for_memory() + 1) + "\n";
  const std::string message = error_of(replaced(kValid, "  tolerance: 1e-2\n", too_many));
  // At the value itself, not at the components.
  EXPECT_EQ(message.rfind("blend.yaml:7:13: sampling.target_n = ", 0), 0u) << message;
  EXPECT_NE(message.find("more particles than this machine's memory can hold"), std::string::npos);
}

TEST(Recipe, PhiZeroOutOfRange) {
  EXPECT_EQ(error_of(replaced(kValid, "phi0: 0.05\n", "phi0: 0.9\n")),
            "blend.yaml:9:9: placement.phi0 must be > 0 and <= 0.6 (got 0.9)");
}

TEST(Recipe, SweepOfAnUnknownParameter) {
  EXPECT_EQ(error_of(replaced(kValid, "placement.phi0: [", "placement.phi: [")),
            "blend.yaml:13:5: cannot sweep 'placement.phi': no such parameter "
            "(did you mean 'placement.phi0'?)");
}

TEST(Recipe, ZipListsOfOneLength) {
  const std::string zipped =
      replaced(kValid, "  grid:\n    placement.phi0: [0.05, 0.1]\n",
               "  zip:\n    placement.phi0: [0.05, 0.1]\n    components.API.mean_um: [10, 12, 14]\n");
  EXPECT_EQ(error_of(zipped),
            "blend.yaml:13:5: the lists in 'zip' must have one length: 'placement.phi0' has 2, "
            "'components.API.mean_um' has 3");
}

TEST(Recipe, UnknownOutput) {
  EXPECT_EQ(error_of(replaced(kValid, "outputs: [place]", "outputs: [plase]")),
            "blend.yaml:14:11: unknown output 'plase' (did you mean 'place'?)");
}

TEST(Recipe, MissingCampaignAndComponents) {
  EXPECT_EQ(error_of("seed: 1\n"), "blend.yaml:1:1: missing 'campaign' (the campaign's name)");
  EXPECT_EQ(error_of("campaign: x\n"), "blend.yaml:1:1: missing 'components' (the blend)");
}

TEST(Recipe, NumberFractionsNeedACount) {
  std::string text = replaced(kValid, "mass_fraction: 0.2", "number_fraction: 0.5");
  text = replaced(text, "mass_fraction: 0.8", "number_fraction: 0.5");
  EXPECT_EQ(error_of(text),
            "blend.yaml:4:3: number fractions need sampling.target_n (how many particles)");
}

TEST(Recipe, BadInputMapsToExitCodeTwo) {
  const int code = cli::guarded("run", [] {
    parse("campaign: [unclosed\n");
    return 0;
  });
  EXPECT_EQ(code, cli::kExitBadInput);
}

}  // namespace
}  // namespace ppipe::pipeline
