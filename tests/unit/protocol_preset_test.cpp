// Named protocols (`compression.protocol`, `adhesion.protocol`): a preset
// resolves to ordinary parameter values before the key; what the recipe
// sets itself, in the file or in a sweep, wins; `thesis` is exactly the
// parameter defaults (the thesis authors' scripts), so a thesis recipe keeps
// its keys; the key names resolved values, never the preset.
#include <gtest/gtest.h>

#include <algorithm>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/lammps_protocols.h"
#include "stages/registry.h"

namespace ppipe::pipeline {
namespace {

using nlohmann::json;

std::string recipe_text(const std::string& compression, const std::string& adhesion = "{}",
                        const std::string& sweep = "{replicates: 1}") {
  return R"(campaign: presets
seed: 3
components:
  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5, std_um: 1}
  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}
sampling: {target_n: 50}
compression: )" + compression + "\nadhesion: " + adhesion + "\nsweep: " + sweep +
         "\noutputs: [adhere]\n";
}

Recipe parse(const std::string& text) {
  return parse_recipe(text, "presets.yaml", stages::default_registry());
}

const json& compression_of(const Recipe& r) { return r.params.at("compression"); }

// The key text of one stage of the first scene.
std::string key_text_of(const Recipe& recipe, const std::string& stage) {
  const Plan plan = make_plan(recipe, stages::default_registry());
  return plan.nodes[plan.scene_nodes.front().at(stage)].key_text;
}

TEST(ProtocolPreset, ThesisIsExactlyTheParameterDefaults) {
  // The thesis protocol's numbers (thesis-protocol facts: checks every
  // 25 000 steps, T0 = 40 for 100 000 steps, C < 0.01, PR < 0.001).
  const Recipe r = parse(recipe_text("{protocol: thesis}", "{protocol: thesis}"));
  const json& c = compression_of(r);
  EXPECT_EQ(c.at("check_interval"), 25000);
  EXPECT_EQ(c.at("initial_steps"), 100000);
  EXPECT_EQ(c.at("initial_timestep_fraction"), 40.0);
  EXPECT_EQ(c.at("timestep_update_interval"), 25000);
  EXPECT_EQ(c.at("cundall_tolerance"), 0.01);
  EXPECT_EQ(c.at("pressure_ratio_tolerance"), 0.001);
  EXPECT_EQ(c.at("pressure_damping"), 1e4);
  EXPECT_EQ(c.at("barostat_drag"), 0.0);
  EXPECT_EQ(r.params.at("adhesion").at("check_interval"), 25000);
  // Every parameter, not only those: the thesis preset sets none.
  for (const auto& p : stages::default_registry().find("compress")->spec().params) {
    if (p.name == stages::kProtocolParam) continue;
    EXPECT_EQ(c.at(p.name), p.default_value) << p.name;
  }
}

TEST(ProtocolPreset, FastResolvesToItsValuesAndAnOverrideWins) {
  const Recipe fast = parse(recipe_text("{protocol: fast}"));
  const Recipe overridden = parse(recipe_text("{protocol: fast, check_interval: 1000}"));
  const json preset = stages::compression_protocols().at(1).values;
  ASSERT_EQ(stages::compression_protocols().at(1).name, "fast");
  ASSERT_FALSE(preset.empty());
  for (const auto& item : preset.items()) {
    EXPECT_EQ(compression_of(fast).at(item.key()), item.value()) << item.key();
    if (item.key() != "check_interval") {
      EXPECT_EQ(compression_of(overridden).at(item.key()), item.value()) << item.key();
    }
  }
  EXPECT_EQ(compression_of(overridden).at("check_interval"), 1000);
  // What the preset leaves alone keeps its default.
  EXPECT_EQ(compression_of(fast).at("pressure"), 1e-6);
}

TEST(ProtocolPreset, TheKeyHoldsResolvedValuesNeverThePresetName) {
  const Recipe fast = parse(recipe_text("{protocol: fast}"));
  // The same values written out, under the other preset's name.
  std::string written = "{protocol: thesis";
  const json fast_values = stages::compression_protocols().at(1).values;
  for (const auto& item : fast_values.items()) {
    written += ", " + item.key() + ": " + item.value().dump();
  }
  const Recipe spelled_out = parse(recipe_text(written + "}"));
  const std::string text = key_text_of(fast, "compress");
  EXPECT_EQ(text, key_text_of(spelled_out, "compress"));
  EXPECT_EQ(text.find("protocol"), std::string::npos) << text;
  EXPECT_NE(text.find("param compression.check_interval 5000\n"), std::string::npos) << text;
  // thesis and fast differ in their keys.
  EXPECT_NE(text, key_text_of(parse(recipe_text("{protocol: thesis}")), "compress"));
  // Nothing upstream depends on the protocol: one placement for both.
  EXPECT_EQ(key_text_of(fast, "place"), key_text_of(parse(recipe_text("{protocol: thesis}")), "place"));
}

TEST(ProtocolPreset, ASweptProtocolResolvesPerScene) {
  const Recipe r = parse(recipe_text(
      "{check_interval: 5000, initial_steps: 20000}", "{}",
      "{replicates: 1, grid: {compression.protocol: [thesis, fast], "
      "compression.timestep_update_interval: [5000]}}"));
  const Plan plan = make_plan(r, stages::default_registry());
  ASSERT_EQ(plan.scenes.size(), 2u);
  for (const Scene& scene : plan.scenes) {
    const json& c = scene.params.at("compression");
    EXPECT_EQ(c.at("check_interval"), 5000);             // the file's
    EXPECT_EQ(c.at("timestep_update_interval"), 5000);   // the sweep's
  }
  // The preset decides what neither the file nor the sweep sets.
  EXPECT_EQ(plan.scenes[0].params.at("compression").at("checkpoint_interval"), 100000);
  EXPECT_EQ(plan.scenes[1].params.at("compression").at("checkpoint_interval"),
            stages::compression_protocols().at(1).values.at("checkpoint_interval"));
}

TEST(ProtocolPreset, AnUnknownProtocolIsARecipeError) {
  try {
    parse(recipe_text("{protocol: quick}"));
    FAIL() << "accepted";
  } catch (const RecipeError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("compression.protocol must be one of thesis, fast"),
              std::string::npos)
        << e.what();
  }
}

TEST(ProtocolPreset, EveryPresetValuePassesTheSchema) {
  for (const char* stage : {"compress", "adhere"}) {
    const auto& spec = stages::default_registry().find(stage)->spec();
    for (const auto& preset : spec.presets) {
      std::string section = "{protocol: " + preset.name;
      for (const auto& item : preset.values.items()) {
        section += ", " + item.key() + ": " + item.value().dump();
      }
      section += "}";
      const std::string text = std::string(stage) == "compress" ? recipe_text(section)
                                                                 : recipe_text("{}", section);
      EXPECT_NO_THROW(parse(text)) << stage << " " << preset.name;
    }
  }
}

}  // namespace
}  // namespace ppipe::pipeline
