// What the recipe reader refuses before YAML is parsed or after: a
// directory, a device, a file too large, a second document; the UTF-8
// check itself; and the CSV quoting of names.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "pipeline/recipe.h"
#include "pipeline/recipe_file.h"
#include "pipeline/utf8.h"
#include "stages/csv_field.h"
#include "stages/particle_export.h"
#include "stages/registry.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

const char* kRecipe = R"(campaign: test
components:
  - {name: API, density_kg_m3: 1291, mass_fraction: 1, mean_um: 16, std_um: 4.22}
outputs: [sample]
)";

std::string load_error(const std::filesystem::path& file) {
  try {
    load_recipe(file, stages::default_registry());
  } catch (const RecipeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << file;
  return "";
}

std::string parse_error(const std::string& text) {
  try {
    parse_recipe(text, "blend.yaml", stages::default_registry());
  } catch (const RecipeError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(RecipeFile, ADirectoryIsNamedAsOne) {
  testing::TempDir dir;
  EXPECT_EQ(load_error(dir.path()),
            dir.path().string() + ": is a directory, not a recipe file (give the YAML file in it)");
}

TEST(RecipeFile, ADeviceIsNotReadUntilMemoryRunsOut) {
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(load_error("/dev/zero"), "/dev/zero: is not a regular file (a device, FIFO or "
                                     "socket); a recipe is a YAML file");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
}

TEST(RecipeFile, AFileLargerThanTheLimitIsRefused) {
  testing::TempDir dir;
  const auto file = dir / "big.yaml";
  {
    std::ofstream out(file);
    out << kRecipe << "description: \"" << std::string(kMaxRecipeBytes, 'x') << "\"\n";
  }
  EXPECT_EQ(load_error(file), file.string() + ": the recipe file is larger than 16 MiB; a recipe "
                                              "is a short YAML file");
  std::ofstream(dir / "ok.yaml") << kRecipe;
  EXPECT_EQ(load_recipe(dir / "ok.yaml", stages::default_registry()).campaign, "test");
}

TEST(RecipeFile, ASecondDocumentIsRefused) {
  EXPECT_EQ(parse_error(std::string(kRecipe) + "---\ncampaign: other\n"),
            "blend.yaml:5:1: a second YAML document; a recipe is one document (remove the '---' "
            "and what follows, or merge it into the first)");
  // An empty second document, and a first one with its own marker.
  EXPECT_EQ(parse_error(std::string(kRecipe) + "---\n").rfind("blend.yaml:5:1: a second YAML", 0), 0u);
  EXPECT_EQ(parse_error("---\n" + std::string(kRecipe) + "---\n").rfind("blend.yaml:6:1: a second", 0),
            0u);
  EXPECT_NO_THROW(parse_recipe("---\n" + std::string(kRecipe), "blend.yaml",
                               stages::default_registry()));
}

// yaml-cpp 0.7's LoadAll never returns on a stream whose next token no
// value can start with: it reported an empty document there without taking
// the token, again and again, allocating (the fuzzer's 1788-byte find,
// tests/fuzz/regressions/stray-comma-hang.yaml, grew to 2 GB in 2 min).
TEST(RecipeFile, AStrayCommaIsASyntaxErrorNotAHang) {
  EXPECT_EQ(parse_error(",\n" + std::string(kRecipe)),
            "blend.yaml:1:1: YAML syntax error: unexpected ',' (no value can start with it here)");
  EXPECT_EQ(parse_error("# a comment\n,# another\n" + std::string(kRecipe)),
            "blend.yaml:2:1: YAML syntax error: unexpected ',' (no value can start with it here)");
  // A document, its end marker, then the comma: the second document.
  EXPECT_EQ(parse_error(std::string(kRecipe) + "...\n,\n").rfind("blend.yaml:", 0), 0u);
  EXPECT_NE(parse_error(std::string(kRecipe) + "...\n,\n").find("a second YAML document"),
            std::string::npos);
}

TEST(Utf8, FindsTheFirstMalformedByte) {
  EXPECT_EQ(first_invalid_utf8("plain ascii"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("caf\xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("ab\xff"), 2u);             // never valid
  EXPECT_EQ(first_invalid_utf8("a\xc3"), 1u);              // truncated
  EXPECT_EQ(first_invalid_utf8("a\xc0\xaf"), 1u);          // overlong '/'
  EXPECT_EQ(first_invalid_utf8("\xed\xa0\x80"), 0u);       // a surrogate
  EXPECT_EQ(first_invalid_utf8("\xf4\x90\x80\x80"), 0u);   // above U+10FFFF
  EXPECT_EQ(first_invalid_utf8("x\x80"), 1u);              // a lone continuation byte
}

TEST(CsvField, QuotesWhatWouldBreakARow) {
  EXPECT_EQ(stages::csv_field("API"), "API");
  EXPECT_EQ(stages::csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(stages::csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(stages::csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(stages::csv_field("cr\r"), "\"cr\r\"");
}

TEST(CsvField, ParticleExportQuotesComponentNames) {
  stages::ParticleState state;
  state.positions = {{0, 0, 0}, {1, 1, 1}};
  state.diameters = {1, 2};
  state.components = {0, 1};
  state.component_names = {"a,b", "say \"x\""};
  std::ostringstream out;
  stages::write_particle_csv(out, state);
  EXPECT_EQ(out.str(),
            "id,component,component_name,diameter,x,y,z\n"
            "1,0,\"a,b\",1,0,0,0\n"
            "2,1,\"say \"\"x\"\"\",2,1,1,1\n");
}

}  // namespace
}  // namespace ppipe::pipeline
