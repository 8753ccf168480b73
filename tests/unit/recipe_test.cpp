// Recipe validation: every error names file, line and column, and says
// what is wrong; a valid recipe gets its defaults.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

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
  // A key without a value, or with only a comment after it, is a null node
  // (the fuzzer's find: a raw JSON type error and exit 3 before).
  EXPECT_EQ(error_of("campaign:\nseed: 1\n"),
            "blend.yaml:1:1: campaign has no value (the campaign's name)");
  EXPECT_EQ(error_of("campaign: #imodal-nsweep\nseed: 1\n").rfind("blend.yaml:1:", 0), 0u);
  EXPECT_NE(error_of("campaign: #imodal-nsweep\nseed: 1\n").find("campaign has no value"),
            std::string::npos);
}

TEST(Recipe, NumberFractionsNeedACount) {
  std::string text = replaced(kValid, "mass_fraction: 0.2", "number_fraction: 0.5");
  text = replaced(text, "mass_fraction: 0.8", "number_fraction: 0.5");
  EXPECT_EQ(error_of(text),
            "blend.yaml:4:3: number fractions need sampling.target_n (how many particles)");
}

// The component rules, each with its exact message and the place it
// points at (line 4 is the API component "  - {name: API, ...}": the map
// opens at column 5, its name's value at column 12). Each guards its
// branch of recipe.cpp: without it the recipe would be accepted (the
// truncation case also guards >= against >).
TEST(Recipe, ComponentNamesMustBeUniqueAndPlain) {
  EXPECT_EQ(error_of(replaced(kValid, "name: filler", "name: API")),
            "blend.yaml:5:12: component 'API' appears twice");
  for (const char* bad : {"'A.PI'", "'A PI'", "'A[0]'"}) {
    EXPECT_EQ(error_of(replaced(kValid, "name: API", std::string("name: ") + bad)),
              "blend.yaml:4:12: a component name must be non-empty, without dots, spaces or "
              "brackets")
        << bad;
  }
}

TEST(Recipe, ExactlyOneFractionPerComponent) {
  EXPECT_EQ(error_of(replaced(kValid, "mass_fraction: 0.2,", "mass_fraction: 0.2, number_fraction: 0.5,")),
            "blend.yaml:4:5: component 'API' needs exactly one of mass_fraction and "
            "number_fraction");
  EXPECT_EQ(error_of(replaced(kValid, " mass_fraction: 0.2,", "")),
            "blend.yaml:4:5: component 'API' needs exactly one of mass_fraction and "
            "number_fraction");
}

TEST(Recipe, OneKindOfFractionForTheWholeBlend) {
  // Located at the components list (line 4, column 3).
  EXPECT_EQ(error_of(replaced(kValid, "mass_fraction: 0.2", "number_fraction: 0.2")),
            "blend.yaml:4:3: all components must give the same kind of fraction "
            "(mass_fraction or number_fraction)");
}

TEST(Recipe, TruncationIntervalMustBeOpen) {
  // min >= max is refused, min == max too (an interval without mass).
  for (const char* limits : {"truncate_min_um: 20, truncate_max_um: 10,",
                             "truncate_min_um: 10, truncate_max_um: 10,"}) {
    EXPECT_EQ(error_of(replaced(kValid, "mean_um: 16,", std::string(limits) + " mean_um: 16,")),
              "blend.yaml:4:3: component 'API': truncate_min_um must be below truncate_max_um")
        << limits;
  }
  EXPECT_NO_THROW(
      parse(replaced(kValid, "mean_um: 16,", "truncate_min_um: 9.99, truncate_max_um: 10, mean_um: 16,")));
}

TEST(Recipe, FixedCountOnlyWithMassFractions) {
  std::string by_number = replaced(kValid, "mass_fraction: 0.2", "number_fraction: 0.2, count: 100");
  by_number = replaced(by_number, "mass_fraction: 0.8", "number_fraction: 0.8");
  by_number = replaced(by_number, "  tolerance: 1e-2\n", "  target_n: 1000\n");
  EXPECT_EQ(error_of(by_number),
            "blend.yaml:4:3: component 'API': a fixed count goes with mass fractions, not "
            "number fractions");
  // The same count with mass fractions is accepted.
  EXPECT_NO_THROW(parse(replaced(kValid, "mass_fraction: 0.2", "mass_fraction: 0.2, count: 100")));
}

TEST(Recipe, APathSweptTwice) {
  // The second mention, in zip (line 15, column 5), is the one reported.
  const std::string twice =
      replaced(kValid, "    placement.phi0: [0.05, 0.1]\n",
               "    placement.phi0: [0.05, 0.1]\n  zip:\n    placement.phi0: [0.2, 0.3]\n");
  EXPECT_EQ(error_of(twice), "blend.yaml:15:5: 'placement.phi0' is swept twice");
}

TEST(Recipe, UnreadableFileNamesTheFileWithoutALine) {
  const std::string missing = "/nonexistent-ppipe-dir/blend.yaml";
  try {
    load_recipe(missing, stages::default_registry());
    FAIL() << "no error for a missing file";
  } catch (const RecipeError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot read the recipe file");
  }
}

TEST(Recipe, GridTimesZipExpandsToEveryCombination) {
  // grid phi0 x {0.05, 0.1}, zip (API mean, API std) x {(10, 3), (12, 4)}:
  // 2 x 2 = 4 points, each with both zip values of one row together.
  const std::string swept = replaced(
      kValid, "    placement.phi0: [0.05, 0.1]\n",
      "    placement.phi0: [0.05, 0.1]\n  zip:\n    components.API.mean_um: [10, 12]\n"
      "    components.API.std_um: [3, 4]\n");
  const Recipe r = parse(swept);
  const auto points = sweep_points(r.sweep);
  ASSERT_EQ(points.size(), 4u);
  std::set<std::tuple<double, double, double>> seen;
  for (const auto& point : points) {
    std::map<std::string, double> values;
    for (const auto& [path, value] : point) values[path] = value.get<double>();
    ASSERT_EQ(values.size(), 3u);
    const double mean = values.at("components.API.mean_um");
    const double std_um = values.at("components.API.std_um");
    EXPECT_TRUE((mean == 10 && std_um == 3) || (mean == 12 && std_um == 4)) << mean << " " << std_um;
    seen.insert({values.at("placement.phi0"), mean, std_um});
    // The point reaches the scene's parameters.
    const auto params = scene_parameters(r, point);
    EXPECT_EQ(params["components"][0]["mean_um"].get<double>(), mean);
    EXPECT_EQ(params["components"][0]["std_um"].get<double>(), std_um);
    EXPECT_EQ(params["placement"]["phi0"].get<double>(), values.at("placement.phi0"));
  }
  const std::set<std::tuple<double, double, double>> want = {
      {0.05, 10, 3}, {0.05, 12, 4}, {0.1, 10, 3}, {0.1, 12, 4}};
  EXPECT_EQ(seen, want);
  EXPECT_EQ(expand_scenes(r).size(), 8u);  // 4 points x 2 replicates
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
