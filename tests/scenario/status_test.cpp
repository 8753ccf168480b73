// `ppipe status`: one count of stage instances, the per-scene and the
// failure views, and JSON; and `run`'s summary adding up.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

// A sweep over placement.phi0 only: every scene's sample is the same
// instance (one key), shared by the two scenes.
std::string shared_sample_recipe(const std::string& second_phi0 = "0.1") {
  std::string text = small_recipe(1, 100);
  text.replace(text.find("    components.small.mean_um: [4, 5]"),
               std::string("    components.small.mean_um: [4, 5]").size(),
               "    placement.phi0: [0.05, " + second_phi0 + "]");
  return text;
}

TEST(Status, HeaderCountsInstancesAndTheRowsAddUpToIt) {
  TempDir dir;
  const auto recipe = write_recipe(dir, shared_sample_recipe());
  const auto run = ppipe({"run", recipe.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("ppipe: 3 ran, 0 cached, 0 failed (3 stages, "), std::string::npos)
      << run.out;
  const auto status = ppipe({"status", recipe.string()});
  ASSERT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("campaign scenario: 2 scenes, 3 stage instances\n"), std::string::npos)
      << status.out;
  EXPECT_NE(status.out.find("sample       1       0       0        0        0"), std::string::npos)
      << status.out;
  EXPECT_NE(status.out.find("campaign     3       0       0        0        0"), std::string::npos)
      << status.out;
  // Per scene, the shared sample shows in both.
  const auto scenes = ppipe({"status", recipe.string(), "--scenes"});
  EXPECT_NE(scenes.out.find("scene  placement.phi0  rep  sample  place\n"), std::string::npos)
      << scenes.out;
  EXPECT_NE(scenes.out.find("    1            0.05    1  done    done\n"), std::string::npos)
      << scenes.out;
  EXPECT_NE(scenes.out.find("    2             0.1    1  done    done\n"), std::string::npos)
      << scenes.out;
}

TEST(Status, ScenesFailedAndJsonOfAFailedCampaign) {
  TempDir dir;
  // phi0 = 0.6 is too high for the sample: place is physically invalid.
  const auto recipe = write_recipe(dir, small_recipe(1, 100, "0.6"));
  ASSERT_EQ(ppipe({"run", recipe.string(), "-k"}).exit_code, 1);
  // Again: the invalid places are attempted again and counted once, as
  // failed (run's summary counts invalid results as failed); cached is
  // the two samples the store holds.
  const auto again = ppipe({"run", recipe.string(), "-k"});
  EXPECT_NE(again.out.find("ppipe: 0 ran, 2 cached, 2 failed (4 stages, "), std::string::npos)
      << again.out;

  const auto scenes = ppipe({"status", recipe.string(), "--scenes"});
  EXPECT_EQ(scenes.exit_code, 1);
  EXPECT_NE(scenes.out.find("scene  components.small.mean_um  rep  sample  place\n"),
            std::string::npos) << scenes.out;
  EXPECT_NE(scenes.out.find("    1                         4    1  done    invalid\n"),
            std::string::npos) << scenes.out;

  const auto failed = ppipe({"status", recipe.string(), "--failed"});
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_NE(failed.out.find("place scene 1 (small.mean_um=4.0, rep 1): invalid: "
                            "physically invalid: could not place particle"),
            std::string::npos) << failed.out;
  const auto log_at = failed.out.find("    log: ");
  ASSERT_NE(log_at, std::string::npos) << failed.out;
  const std::string log = failed.out.substr(log_at + 9, failed.out.find('\n', log_at) - log_at - 9);
  EXPECT_TRUE(fs::exists(log)) << log;

  const auto json = ppipe({"status", recipe.string(), "--json"});
  EXPECT_EQ(json.exit_code, 1);
  const auto parsed = nlohmann::json::parse(json.out);
  EXPECT_EQ(parsed["stage_instances"], 4);
  EXPECT_EQ(parsed["counts"]["done"], 2);
  EXPECT_EQ(parsed["counts"]["invalid"], 2);
  int sum = 0;
  for (const auto& [state, n] : parsed["counts"].items()) sum += n.get<int>();
  EXPECT_EQ(sum, 4);
  ASSERT_EQ(parsed["scene_states"].size(), 2u);
  EXPECT_EQ(parsed["scene_states"][0]["scene_id"], 1);
  EXPECT_EQ(parsed["scene_states"][0]["point"]["components.small.mean_um"], 4.0);
  EXPECT_EQ(parsed["scene_states"][0]["stages"]["place"], "invalid");
  ASSERT_EQ(parsed["failures"].size(), 2u);
  EXPECT_EQ(parsed["failures"][0]["stage"], "place");
  EXPECT_EQ(parsed["failures"][0]["status"], "invalid");
  EXPECT_NE(parsed["failures"][0]["error"].get<std::string>().find("could not place"),
            std::string::npos);
  EXPECT_TRUE(parsed["failures"][0]["log"].is_string());
}

TEST(Status, FailedSaysSoWhenNothingFailed) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const auto failed = ppipe({"status", recipe.string(), "--failed"});
  EXPECT_EQ(failed.exit_code, 0);
  EXPECT_NE(failed.out.find("no failed, invalid or skipped stage"), std::string::npos) << failed.out;
  EXPECT_EQ(ppipe({"status", recipe.string(), "--json", "--scenes"}).exit_code, 2);
}

}  // namespace
}  // namespace ppipe::testing
