// Bad input refused at load time, with its location: sweeps too large to
// build, duplicate keys, bytes that are not UTF-8, values without physical
// meaning, rules across a stage's parameters, samples too small to pack,
// and files that are not one YAML document.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "pipeline/recipe.h"
#include "pipeline/recipe_file.h"
#include "stages/registry.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

const char* kBase = R"(campaign: test
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 0.2, mean_um: 16, std_um: 4.22}
  - {name: filler, density_kg_m3: 1539, mass_fraction: 0.8, mean_um: 68, std_um: 5.65}
sampling:
  tolerance: 1e-2
placement:
  phi0: 0.05
outputs: [place]
)";

std::string error_of(const std::string& text) {
  try {
    parse_recipe(text, "blend.yaml", stages::default_registry());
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

std::string values(int count) {
  std::string list = "[";
  for (int i = 0; i < count; ++i) list += (i ? ", " : "") + std::to_string(i + 1);
  return list + "]";
}

// --- 1: sizes counted before anything is built

TEST(RecipeInput, HugeGridIsRefusedWithoutBuildingIt) {
  // 1000^4 = 1e12 points: building them would take terabytes.
  std::string text = std::string(kBase) + "sweep:\n  grid:\n";
  for (const char* path : {"placement.max_attempts", "sampling.target_n", "components.API.count",
                           "components.filler.mean_um"}) {
    text += std::string("    ") + path + ": " + values(1000) + "\n";
  }
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of(text),
            "blend.yaml:13:5: the sweep makes 1000000000000 scenes (1000000000000 grid points x "
            "1 zip rows x 1 replicates); at most 100000");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(RecipeInput, ReplicatesThatMultiplyPastTheLimitPointAtReplicates) {
  const std::string text = std::string(kBase) +
                           "sweep:\n  replicates: 100000\n  grid:\n    placement.phi0: [0.05, 0.1]\n";
  EXPECT_EQ(error_of(text),
            "blend.yaml:11:3: the sweep makes 200000 scenes (2 grid points x 1 zip rows x 100000 "
            "replicates); at most 100000");
  // At the limit itself it is accepted.
  EXPECT_NO_THROW(parse_recipe(std::string(kBase) + "sweep:\n  replicates: 100000\n", "blend.yaml",
                               stages::default_registry()));
}

TEST(RecipeInput, ZipRowsCountTowardsTheSweepSize) {
  const std::string text = std::string(kBase) + "sweep:\n  grid:\n    sampling.target_n: " +
                           values(400) + "\n  zip:\n    placement.max_attempts: " + values(400) +
                           "\n";
  const std::string message = error_of(text);
  EXPECT_EQ(message, "blend.yaml:14:5: the sweep makes 160000 scenes (400 grid points x 400 zip "
                     "rows x 1 replicates); at most 100000");
}

TEST(RecipeInput, ParticleCountsBeyondMemoryAreRefusedWhereTheyAreWritten) {
  const std::string too_many = std::to_string(max_particles_for_memory() + 1);
  const std::string limit = std::to_string(max_particles_for_memory());
  EXPECT_EQ(error_of(replaced(kBase, "  tolerance: 1e-2\n", "  target_n: " + too_many + "\n")),
            "blend.yaml:6:13: sampling.target_n = " + too_many +
                " is more particles than this machine's memory can hold (about " + limit + ")");
  EXPECT_EQ(error_of(replaced(kBase, "mean_um: 68,", "count: 1e12, mean_um: 68,")),
            "blend.yaml:4:68: components[1].count = 1000000000000 is more particles than this "
            "machine's memory can hold (about " + limit + ")");
  EXPECT_EQ(error_of(std::string(kBase) + "sweep:\n  grid:\n    sampling.target_n: [100, 1e12]\n"),
            "blend.yaml:12:30: sampling.target_n = 1000000000000 is more particles than this "
            "machine's memory can hold (about " + limit + ")");
}

// --- 2: duplicates

TEST(RecipeInput, DuplicateKeyNamesBothPlaces) {
  EXPECT_EQ(error_of(replaced(kBase, "  phi0: 0.05\n", "  phi0: 0.05\n  phi0: 0.1\n")),
            "blend.yaml:9:3: duplicate key 'phi0' (first at blend.yaml:8:3)");
  EXPECT_EQ(error_of(replaced(kBase, "outputs:", "placement:\n  phi0: 0.1\noutputs:")),
            "blend.yaml:9:1: duplicate key 'placement' (first at blend.yaml:7:1)");
  EXPECT_EQ(error_of(replaced(kBase, "mean_um: 16,", "mean_um: 16, mean_um: 17,")),
            "blend.yaml:3:71: duplicate key 'mean_um' (first at blend.yaml:3:58)");
}

// --- 3: UTF-8

TEST(RecipeInput, TextThatIsNotUtf8IsRefusedWithItsPlace) {
  EXPECT_EQ(error_of(replaced(kBase, "campaign: test", "campaign: te\xffst")),
            "blend.yaml:1:11: the text is not valid UTF-8 (byte 0xff at offset 2)");
  EXPECT_EQ(error_of(replaced(kBase, "name: API", "name: A\xc3")),
            "blend.yaml:3:12: the text is not valid UTF-8 (byte 0xc3 at offset 1)");
  // Valid multi-byte text is fine.
  EXPECT_NO_THROW(parse_recipe(replaced(kBase, "campaign: test", "campaign: t\xc3\xa9st"),
                               "blend.yaml", stages::default_registry()));
}

// --- 4: physically meaningless values

TEST(RecipeInput, HugeDiametersAreOutOfRange) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of(replaced(kBase, "mean_um: 16, std_um: 4.22", "mean_um: 1e308, std_um: 1e308")),
            "blend.yaml:3:67: components[0].mean_um must be > 0 and <= 1000000 (got 1e+308)");
  EXPECT_EQ(error_of(replaced(kBase, "std_um: 4.22", "std_um: 1e308")),
            "blend.yaml:3:79: components[0].std_um must be > 0 and <= 1000000 (got 1e+308)");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(RecipeInput, AbsurdSpreadsAreRefused) {
  EXPECT_EQ(error_of(replaced(kBase, "std_um: 4.22", "std_um: 1e5")),
            "blend.yaml:3:3: component 'API': std_um / mean_um = 6.25e+03; at most 10 (a "
            "lognormal that wide spans many decades of diameter)");
  // Tiny values whose squares underflow give no lognormal at all.
  EXPECT_EQ(error_of(replaced(kBase, "mean_um: 16, std_um: 4.22", "mean_um: 1e-200, std_um: 1e-200")),
            "blend.yaml:3:3: component 'API': mean_um = 1e-200 and std_um = 1e-200 give no "
            "finite lognormal (Eqs. 2.1-2.2)");
  EXPECT_EQ(error_of(replaced(kBase, "std_um: 4.22}", "std_um: 1, truncate_min_um: 1000}")),
            "blend.yaml:3:3: component 'API': the truncation interval holds (almost) none of the "
            "size distribution");
}

TEST(RecipeInput, PlacementAttemptsAreBounded) {
  EXPECT_EQ(error_of(replaced(kBase, "  phi0: 0.05\n", "  max_attempts: 1e12\n")),
            "blend.yaml:8:17: placement.max_attempts must be >= 1 and <= 100000000 (got 1000000000000)");
}

// --- 5: rules across a stage's parameters, before anything runs

const char* kCompress = R"(campaign: test
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 0.2, mean_um: 16, std_um: 4.22}
  - {name: filler, density_kg_m3: 1539, mass_fraction: 0.8, mean_um: 68, std_um: 5.65}
sampling:
  target_n: 200
compression:
  check_interval: 100
outputs: [compress]
)";

TEST(RecipeInput, IntervalsThatMissTheChecksAreRefusedAtLoad) {
  EXPECT_EQ(error_of(replaced(kCompress, "  check_interval: 100\n",
                              "  check_interval: 100\n  initial_steps: 150\n")),
            "blend.yaml:9:18: compression.initial_steps = 150 must be a multiple of "
            "compression.check_interval = 100");
  // Only check_interval set: the defaults of the others break the rule,
  // and the message points at check_interval.
  const std::string message =
      error_of(replaced(kCompress, "  check_interval: 100\n", "  check_interval: 7\n"));
  EXPECT_EQ(message.rfind("blend.yaml:8:19: compression.", 0), 0u) << message;
  EXPECT_NE(message.find("must be a multiple of compression.check_interval = 7"),
            std::string::npos) << message;
  // At a sweep point: the swept key.
  EXPECT_EQ(error_of(replaced(kCompress, "  check_interval: 100\n",
                              "  initial_steps: 0\n  timestep_update_interval: 0\n"
                              "  checkpoint_interval: 1000\n") +
                     "sweep:\n  grid:\n    compression.check_interval: [100, 300]\n"),
            "blend.yaml:14:5: compression.checkpoint_interval = 1000 must be a multiple of "
            "compression.check_interval = 300");
  // The adhesion stage's rule, and its switch.
  EXPECT_EQ(error_of(replaced(kCompress, "outputs: [compress]",
                              "adhesion:\n  check_interval: 300\noutputs: [adhere]")),
            "blend.yaml:10:19: adhesion.checkpoint_interval = 100000 must be a multiple of "
            "adhesion.check_interval = 300");
  EXPECT_EQ(error_of(replaced(kCompress, "outputs: [compress]",
                              "adhesion:\n  enabled: false\noutputs: [adhere]")),
            "blend.yaml:10:12: adhesion.enabled is false, yet the recipe asks for output adhere");
  // Not planned, not checked: a recipe that stops at placement.
  EXPECT_NO_THROW(parse_recipe(replaced(replaced(kCompress, "  check_interval: 100\n",
                                                 "  check_interval: 7\n"),
                                        "outputs: [compress]", "outputs: [place]"),
                               "blend.yaml", stages::default_registry()));
}

TEST(RecipeInput, AGrowthLimitBelowOneIsRefusedAtLoad) {
  EXPECT_EQ(error_of(replaced(kCompress, "  check_interval: 100\n",
                              "  check_interval: 100\n  timestep_growth_limit_unsettled: 0.5\n")),
            "blend.yaml:9:36: compression.timestep_growth_limit_unsettled = 0.5 must be 0 (off) "
            "or at least 1");
  EXPECT_NO_THROW(parse_recipe(replaced(kCompress, "  check_interval: 100\n",
                                        "  check_interval: 100\n"
                                        "  timestep_growth_limit_unsettled: 1.1487\n"),
                               "blend.yaml", stages::default_registry()));
}

// --- 6: too few particles for a LAMMPS stage

TEST(RecipeInput, TooFewParticlesForCompressionAreRefused) {
  EXPECT_EQ(error_of(replaced(kCompress, "target_n: 200", "target_n: 9")),
            "blend.yaml:6:13: sampling.target_n = 9 particles, too few for stage compress, which "
            "needs at least 10");
  EXPECT_NO_THROW(parse_recipe(replaced(kCompress, "target_n: 200", "target_n: 10"), "blend.yaml",
                               stages::default_registry()));
  const std::string one_component = R"(campaign: test
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 1, mean_um: 16, std_um: 4.22}
outputs: [compress]
)";
  EXPECT_EQ(error_of(one_component),
            "blend.yaml:3:3: a blend of one component without sampling.target_n draws 1 "
            "particles, too few for stage compress, which needs at least 10 (set "
            "sampling.target_n)");
  std::string counted = replaced(kCompress, "  target_n: 200\n", "  tolerance: 0.5\n");
  counted = replaced(counted, "mean_um: 16,", "count: 3, mean_um: 16,");
  counted = replaced(counted, "mean_um: 68,", "count: 4, mean_um: 68,");
  EXPECT_EQ(error_of(counted),
            "blend.yaml:3:3: the fixed counts add up to 7 particles, too few for stage compress, "
            "which needs at least 10 (set sampling.target_n)");
}

}  // namespace
}  // namespace ppipe::pipeline
