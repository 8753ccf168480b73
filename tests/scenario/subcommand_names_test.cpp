// Names on the command line: a mistyped subcommand or --stage gets the
// nearest name; `ppipe help X`; --stage by section or output name.
#include <gtest/gtest.h>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

TEST(CliNames, UnknownSubcommandSuggestsTheNearest) {
  const auto typo = ppipe({"stauts", "recipe.yaml"});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_EQ(typo.err, "ppipe: unknown subcommand 'stauts'; did you mean 'status'?\n");
  EXPECT_EQ(typo.out, "");
  EXPECT_EQ(ppipe({"qurey"}).err, "ppipe: unknown subcommand 'qurey'; did you mean 'query'?\n");
  const auto far = ppipe({"frobnicate"});
  EXPECT_EQ(far.exit_code, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("ppipe: unknown subcommand 'frobnicate' (subcommands: run, status"),
            std::string::npos)
      << far.err;
  EXPECT_EQ(far.err.find("worker"), std::string::npos) << "the internal subcommand is not offered";
}

TEST(CliNames, HelpXPrintsWhatXHelpPrints) {
  for (const char* command : {"status", "query", "explain"}) {
    const auto help = ppipe({"help", command});
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_EQ(help.out, ppipe({command, "--help"}).out) << command;
    EXPECT_NE(help.out.find("--store"), std::string::npos) << help.out;
  }
  EXPECT_EQ(ppipe({"help"}).exit_code, 0);
  EXPECT_EQ(ppipe({"help"}).out, ppipe({"--help"}).out);
  const auto unknown = ppipe({"help", "stauts"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "ppipe: unknown subcommand 'stauts'; did you mean 'status'?\n");
}

TEST(CliNames, StageIsFoundByItsSectionOrOutputName) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string store = (dir / ".ppipe").string();
  const auto by_name = ppipe({"export", "1", "--stage", "place", "--format", "csv", "--store", store});
  ASSERT_EQ(by_name.exit_code, 0) << by_name.err;
  const auto by_section =
      ppipe({"export", "1", "--stage", "placement", "--format", "csv", "--store", store});
  EXPECT_EQ(by_section.exit_code, 0) << by_section.err;
  EXPECT_EQ(by_section.out, by_name.out);
  EXPECT_EQ(by_section.err, "ppipe: --stage placement is the recipe section of stage 'place'\n");

  const auto explained = ppipe({"explain", recipe.string(), "--all", "--stage", "sampling"});
  EXPECT_EQ(explained.exit_code, 0) << explained.err;
  EXPECT_NE(explained.err.find("--stage sampling is the recipe section of stage 'sample'"),
            std::string::npos) << explained.err;
  EXPECT_NE(explained.out.find("sample scene 1: up to date"), std::string::npos) << explained.out;
  EXPECT_EQ(explained.out.find("place scene"), std::string::npos) << explained.out;
}

TEST(CliNames, UnknownStageListsTheStagesAndTheNearest) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const auto bad = ppipe({"export", "1", "--stage", "plcae", "--store", (dir / ".ppipe").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("no stage named 'plcae'; did you mean 'place'?"), std::string::npos)
      << bad.err;
  EXPECT_NE(bad.err.find("stages: sample, place, compress"), std::string::npos) << bad.err;
  const auto tessellation = ppipe({"explain", recipe.string(), "--stage", "tesselation"});
  EXPECT_EQ(tessellation.exit_code, 2);
  EXPECT_NE(tessellation.err.find("did you mean 'tessellation'?"), std::string::npos)
      << tessellation.err;
}

}  // namespace
}  // namespace ppipe::testing
