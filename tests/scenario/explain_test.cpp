// `ppipe explain`: a summary line by reason first, then only what will
// run (all with --all), and the stored error of a failed attempt.
#include <gtest/gtest.h>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

TEST(Explain, SummaryFirstThenOnlyWhatWillRun) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const auto unchanged = ppipe({"explain", recipe.string()});
  EXPECT_EQ(unchanged.exit_code, 0) << unchanged.err;
  EXPECT_EQ(unchanged.out, "0 to run; 4 cached\n");

  write_recipe(dir, small_recipe(2, 100, "0.1"));  // phi0 changed, and a new replicate
  const auto explained = ppipe({"explain", recipe.string()});
  ASSERT_EQ(explained.exit_code, 0) << explained.err;
  EXPECT_EQ(explained.out.substr(0, explained.out.find('\n')),
            "6 to run: 4 new key, 2 parameter changed; 2 cached");
  EXPECT_EQ(explained.out.find("up to date"), std::string::npos) << explained.out;
  EXPECT_NE(explained.out.find("place scene 1: will run:\n    placement.phi0: 0.05 -> 0.1\n"),
            std::string::npos) << explained.out;
  const auto all = ppipe({"explain", recipe.string(), "--all"});
  EXPECT_NE(all.out.find("sample scene 1: up to date (key "), std::string::npos) << all.out;
}

TEST(Explain, ShowsTheStoredErrorOfTheLastFailedAttempt) {
  TempDir dir;
  // phi0 = 0.6 is too high for the sample: place is physically invalid.
  const auto recipe = write_recipe(dir, small_recipe(1, 100, "0.6"));
  ASSERT_EQ(ppipe({"run", recipe.string(), "-k"}).exit_code, 1);
  const auto explained = ppipe({"explain", recipe.string(), "--scene", "1"});
  ASSERT_EQ(explained.exit_code, 0) << explained.err;
  EXPECT_NE(explained.out.find("1 to run: 1 failed before; 1 cached\n"
                               "place scene 1: will run: the last attempt was physically invalid\n"
                               "    stored error: physically invalid: could not place particle"),
            std::string::npos) << explained.out;
}

}  // namespace
}  // namespace ppipe::testing
