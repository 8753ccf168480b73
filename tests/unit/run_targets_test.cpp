// --scene, --until and --force on the plan of the fake stages (tests/
// support/fake_stages.h): first -> second -> third, first -> side, and the
// group stage tally over every scene's first.
#include <gtest/gtest.h>

#include <algorithm>

#include "pipeline/run_targets.h"
#include "tests/support/fake_stages.h"

namespace ppipe::pipeline {
namespace {

class RunTargetsTest : public ::testing::Test {
 protected:
  // Three replicates: three scenes, each with its own first (seeded),
  // second, third and side, and one tally over all three: 13 nodes.
  void SetUp() override {
    registry_ = testing::make_fake_registry(std::make_shared<testing::FakeStageLog>());
    recipe_ = parse_recipe(testing::fake_recipe("sweep:\n  replicates: 3\n"), "r.yaml", *registry_);
    plan_ = make_plan(recipe_, *registry_);
    ASSERT_EQ(plan_.nodes.size(), 13u);
  }

  TargetSelection select(const RunTargets& targets, bool stored) {
    return select_targets(plan_, recipe_, *registry_, std::vector<bool>(plan_.nodes.size(), stored),
                          targets);
  }

  // "stage@scene" of every node flagged, in plan order.
  std::vector<std::string> names(const std::vector<bool>& flags) {
    std::vector<std::string> out;
    for (std::size_t n = 0; n < flags.size(); ++n) {
      if (flags[n]) out.push_back(plan_.nodes[n].stage + "@" + std::to_string(plan_.nodes[n].scenes.front()));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  std::unique_ptr<stages::StageRegistry> registry_;
  Recipe recipe_;
  Plan plan_;
};

TEST_F(RunTargetsTest, NoTargetsIsTheWholeCampaign) {
  const auto selection = select({}, false);
  EXPECT_EQ(selection.needed, needed_nodes(plan_, recipe_, *registry_,
                                           std::vector<bool>(plan_.nodes.size(), false)));
  EXPECT_EQ(std::count(selection.needed.begin(), selection.needed.end(), true), 13);
  EXPECT_TRUE(selection.left_out.empty());
}

TEST_F(RunTargetsTest, ASceneRunsOnlyItsOwnStagesAndNotTheGroupStage) {
  RunTargets targets;
  targets.scenes = {1};
  const auto selection = select(targets, false);
  EXPECT_EQ(names(selection.needed),
            (std::vector<std::string>{"first@1", "second@1", "side@1", "third@1"}));
  ASSERT_EQ(selection.left_out.size(), 1u);
  EXPECT_EQ(selection.left_out[0].rfind("tally (", 0), 0u) << selection.left_out[0];
  EXPECT_NE(selection.left_out[0].find("needs 3 scenes, 1 of them selected"), std::string::npos)
      << selection.left_out[0];
  // All three scenes: the group stage is back.
  targets.scenes = {0, 1, 2};
  const auto all = select(targets, false);
  EXPECT_EQ(std::count(all.needed.begin(), all.needed.end(), true), 13);
}

TEST_F(RunTargetsTest, UntilRunsOnlyWhatTheStageNeeds) {
  RunTargets targets;
  targets.until = "second";
  targets.scenes = {0, 2};
  EXPECT_EQ(names(select(targets, false).needed),
            (std::vector<std::string>{"first@0", "first@2", "second@0", "second@2"}));
  targets.until = "nothing";
  EXPECT_THROW(select(targets, false), std::invalid_argument);
}

TEST_F(RunTargetsTest, ForceTakesTheStageAndEverythingDownstreamInTheSelectedScenes) {
  RunTargets targets;
  targets.force = "second";
  targets.scenes = {0};
  // Everything stored: without --force nothing would run.
  const auto selection = select(targets, true);
  EXPECT_EQ(names(selection.forced), (std::vector<std::string>{"second@0", "third@0"}));
  // What they need is needed too (first@0, stored, as an input); side@0 is
  // requested and stored.
  EXPECT_EQ(names(selection.needed),
            (std::vector<std::string>{"first@0", "second@0", "side@0", "third@0"}));
  // Forcing the first stage forces the group stage over it, when every
  // member scene is selected.
  targets.force = "first";
  targets.scenes = {};
  const auto all = select(targets, true);
  EXPECT_EQ(std::count(all.forced.begin(), all.forced.end(), true), 13);
}

TEST_F(RunTargetsTest, ForceBeyondUntilIsRefused) {
  RunTargets targets;
  targets.until = "second";
  targets.force = "third";
  EXPECT_THROW(select(targets, true), std::invalid_argument);
  targets.force = "side";  // not downstream of second: nothing needs it
  EXPECT_THROW(select(targets, true), std::invalid_argument);
  targets.force = "first";
  EXPECT_EQ(names(select(targets, true).forced),
            (std::vector<std::string>{"first@0", "first@1", "first@2", "second@0", "second@1",
                                      "second@2"}));
}

}  // namespace
}  // namespace ppipe::pipeline
