// Names on the command line: a mistyped subcommand gets the nearest name;
// `ppipe help X`.
#include <gtest/gtest.h>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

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

}  // namespace
}  // namespace ppipe::testing
