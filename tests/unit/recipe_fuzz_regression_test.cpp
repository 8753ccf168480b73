// The fuzz target's contract (tests/fuzz/recipe_fuzzer.cpp) on the seed
// corpus and on every input the fuzzer ever found to break it
// (tests/fuzz/regressions): the reader answers with a recipe or one
// RecipeError, never another exception.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/registry.h"

namespace ppipe::pipeline {
namespace {

namespace fs = std::filesystem;

enum class Answer { Recipe, RecipeError };

Answer read_as_recipe(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  try {
    const Recipe recipe = parse_recipe(text.str(), file.filename().string(),
                                       stages::default_registry());
    if (sweep_points(recipe.sweep).size() * recipe.sweep.replicates <= 64) {
      (void)make_plan(recipe, stages::default_registry());
    }
    return Answer::Recipe;
  } catch (const RecipeError&) {
    return Answer::RecipeError;
  }
}

TEST(RecipeFuzzRegression, TheSeedCorpusParses) {
  const fs::path corpus = fs::path(PPIPE_SOURCE_DIR) / "tests/fuzz/corpus";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(corpus)) {
    ++files;
    EXPECT_EQ(read_as_recipe(entry.path()), Answer::Recipe) << entry.path();
  }
  EXPECT_GE(files, 4);
}

TEST(RecipeFuzzRegression, EveryFoundInputGetsARecipeOrOneRecipeError) {
  const fs::path found = fs::path(PPIPE_SOURCE_DIR) / "tests/fuzz/regressions";
  for (const auto& entry : fs::directory_iterator(found)) {
    if (entry.path().extension() == ".md") continue;
    EXPECT_NO_THROW(read_as_recipe(entry.path())) << entry.path();
  }
}

TEST(RecipeFuzzRegression, NamesWithNulBytesAreRefused) {
  // Before: campaign "a\0b" was taken as "a" by every C interface.
  const fs::path file = fs::path(PPIPE_SOURCE_DIR) / "tests/fuzz/regressions/nul-in-name.yaml";
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  try {
    parse_recipe(text.str(), "nul-in-name.yaml", stages::default_registry());
    FAIL() << "accepted";
  } catch (const RecipeError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_NE(std::string(e.what()).find("campaign must not contain control characters"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ppipe::pipeline
