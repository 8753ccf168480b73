// docs/recipe-parameters.md is the output of `ppipe schema` and
// docs/database-tables.md of `ppipe schema --tables`: a stage whose
// parameters or tables change without the reference being regenerated
// fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/recipe.h"
#include "pipeline/recipe_schema_text.h"
#include "pipeline/stage_names_text.h"
#include "pipeline/stage_tables_text.h"
#include "stages/registry.h"

namespace ppipe::pipeline {
namespace {

TEST(RecipeParametersDoc, MatchesTheSchema) {
  std::ifstream in(std::string(PPIPE_SOURCE_DIR) + "/docs/recipe-parameters.md");
  ASSERT_TRUE(in) << "docs/recipe-parameters.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), recipe_parameters_markdown(stages::default_registry()))
      << "regenerate it: build/ppipe schema > docs/recipe-parameters.md";
}

TEST(DatabaseTablesDoc, MatchesTheStages) {
  std::ifstream in(std::string(PPIPE_SOURCE_DIR) + "/docs/database-tables.md");
  ASSERT_TRUE(in) << "docs/database-tables.md is missing";
  std::stringstream text;
  text << in.rdbuf();
  const std::string generated = stage_tables_markdown(stages::default_registry());
  EXPECT_EQ(text.str(), generated)
      << "regenerate it: build/ppipe schema --tables > docs/database-tables.md";
  // The tables docs/packing-models.md and docs/lammps-stages.md describe.
  for (const char* table : {"ensemble_stats", "variability", "variability_dstar",
                            "lmpm_fit_residuals", "lmpm_fit_curve", "compress_exit_criteria"}) {
    EXPECT_NE(generated.find(std::string("## `") + table + "`"), std::string::npos) << table;
  }
}

// One vocabulary: `ppipe schema` starts with the table of each stage's
// name, section and output, and docs/recipes.md holds the same table.
TEST(StageNamesDoc, SchemaAndRecipesMdListTheAliases) {
  const std::string table = stage_names_markdown(stages::default_registry());
  // The names that differ (place/placement, tessellate/tessellation,
  // packing/contacts, the input role packing).
  for (const char* row : {"| `place` | **`placement`** | `place` | `sample` |",
                          "| `tessellate` | **`tessellation`** | **`tessellation`** | "
                          "`packing` = compress or adhere |",
                          "| `packing` | **`contacts`** | `packing` | `packing` = compress or adhere |",
                          "| `sample` | **`sampling`** | `sample` | (nothing) |",
                          "| `compress` | **`compression`** | `compress` | `place` |"}) {
    EXPECT_NE(table.find(row), std::string::npos) << row << "\n" << table;
  }
  EXPECT_NE(table.find("is an input *role*, not the stage `packing`"), std::string::npos);
  EXPECT_NE(recipe_parameters_markdown(stages::default_registry()).find(table), std::string::npos);
  std::ifstream in(std::string(PPIPE_SOURCE_DIR) + "/docs/recipes.md");
  std::stringstream recipes;
  recipes << in.rdbuf();
  EXPECT_NE(recipes.str().find(table), std::string::npos)
      << "docs/recipes.md lacks the table `ppipe schema` starts with; copy it there";
}

// The names table is an alias list, not a rename: every recipe shipped in
// recipes/ (written with the section names placement, tessellation,
// contacts, ...) still loads.
TEST(StageNamesDoc, EveryShippedRecipeStillLoads) {
  std::size_t loaded = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(PPIPE_SOURCE_DIR) + "/recipes")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_recipe(entry.path(), stages::default_registry()));
    ++loaded;
  }
  EXPECT_GE(loaded, 8u);  // quickstart, the N-sweeps, packing0-4
}

}  // namespace
}  // namespace ppipe::pipeline
