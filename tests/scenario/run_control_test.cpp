// `ppipe run --scene / --until / --force / --set` on the real binary, with
// the two-scene sample + place recipe of scenario_support.h (100
// particles: a fraction of a second per stage).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <nlohmann/json.hpp>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

// The one manifest of the store's campaign.
nlohmann::json manifest_of(const fs::path& store) {
  for (const auto& entry : fs::directory_iterator(store / "campaigns")) {
    if (entry.path().extension() == ".json") return nlohmann::json::parse(text_of(entry.path()));
  }
  return nullptr;
}

std::string query(const fs::path& store, const std::string& sql) {
  return ppipe({"query", "--store", store.string(), "--csv", sql}).out;
}

TEST(RunControl, SceneRunsOnlyWhatThatSceneNeeds) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const fs::path store = dir / ".ppipe";
  // Before the first run no scene has an id: refused, nothing created.
  const auto early = ppipe({"run", recipe.string(), "--scene", "1"});
  EXPECT_EQ(early.exit_code, 2);
  EXPECT_NE(early.err.find("has not run"), std::string::npos) << early.err;
  EXPECT_FALSE(fs::exists(store));
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);

  // phi0 changed: both places would run; --scene 2 runs scene 2's only.
  write_recipe(dir, small_recipe(1, 100, "0.1"));
  const auto before = snapshot(store);
  const auto dry = ppipe({"run", recipe.string(), "--scene", "2", "--dry-run"});
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_EQ(dry.out, "scenario: 2 scenes, 2 stages: 1 cached, 1 to run\n"
                     "would run: place (small.mean_um=5.0, rep 1)\n");
  EXPECT_EQ(snapshot(store), before);  // the dry run wrote nothing
  const auto ran = ppipe({"run", recipe.string(), "--scene", "2"});
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_NE(ran.out.find("ppipe: 1 ran, 1 cached, 0 failed (2 stages,"), std::string::npos)
      << ran.out;
  // Scene 1 keeps its record: its place is pending with the new key, and
  // the next full run does it alone.
  EXPECT_EQ(query(store, "SELECT scene_id, status FROM stage_runs WHERE stage = 'place' "
                         "ORDER BY scene_id"),
            "scene_id,status\n1,pending\n2,done\n");
  const auto rest = ppipe({"run", recipe.string()});
  EXPECT_EQ(stages_ran(rest.out), 1) << rest.out;

  const auto unknown = ppipe({"run", recipe.string(), "--scene", "7"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--scene 7: no such scene in campaign 'scenario'"), std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("(its scenes: 1, 2;"), std::string::npos) << unknown.err;
}

TEST(RunControl, UntilRunsOnlyTheStagesItNeedsAndTakesTheSectionName) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const auto ran = ppipe({"run", recipe.string(), "--until", "sampling"});
  ASSERT_EQ(ran.exit_code, 0) << ran.err;
  EXPECT_NE(ran.err.find("ppipe: --until sampling is the recipe section of stage 'sample'"),
            std::string::npos) << ran.err;
  EXPECT_NE(ran.out.find("ppipe: 2 ran, 0 cached, 0 failed (2 stages,"), std::string::npos)
      << ran.out;
  EXPECT_EQ(query(dir / ".ppipe", "SELECT stage, status, COUNT(*) AS n FROM stage_runs "
                                  "GROUP BY 1, 2 ORDER BY 1"),
            "stage,status,n\nplace,pending,2\nsample,done,2\n");
  const auto bad = ppipe({"run", recipe.string(), "--until", "compress"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--until compress: the campaign plans no stage compress (its outputs "
                         "need: sample, place)"), std::string::npos) << bad.err;
  const auto typo = ppipe({"run", recipe.string(), "--until", "plcae"});
  EXPECT_EQ(typo.exit_code, 2);
  EXPECT_NE(typo.err.find("--until: no stage named 'plcae'; did you mean 'place'?"),
            std::string::npos) << typo.err;
}

TEST(RunControl, ForceRecomputesTheStageAndWhatFollowsAndKeepsEqualBytes) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const fs::path store = dir / ".ppipe";
  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const std::string results = all_results(store);
  const auto objects = snapshot(store / "objects");
  struct stat before {};
  const std::string place_key =
      query(store, "SELECT key FROM scene_stages WHERE scene_id = 1 AND stage = 'place'").substr(4, 32);
  const fs::path place_dir = store / "objects" / place_key.substr(0, 2) / place_key;
  ASSERT_EQ(::stat(place_dir.c_str(), &before), 0) << place_dir;

  const auto dry = ppipe({"run", recipe.string(), "--force", "sample", "--scene", "1", "--dry-run"});
  ASSERT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_EQ(dry.out, "scenario: 2 scenes, 2 stages: 0 cached, 2 to run (2 forced)\n"
                     "would run: sample (small.mean_um=4.0, rep 1) (forced)\n"
                     "would run: place (small.mean_um=4.0, rep 1) (forced)\n");

  EXPECT_EQ(ppipe({"explain", recipe.string(), "--force", "place"}).out,
            "2 to run: 2 forced; 2 cached\n"
            "place scene 1: will run: forced (stored, computed again)\n"
            "place scene 2: will run: forced (stored, computed again)\n");

  // Placement is deterministic for its seed: the recomputed objects are
  // the stored ones byte for byte, so nothing in the store changes.
  const auto forced = ppipe({"run", recipe.string(), "--force", "place"});
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.out.find("ppipe: 2 ran, 2 cached, 0 failed (4 stages,"), std::string::npos)
      << forced.out;
  EXPECT_NE(forced.out.find("; 2 forced, 2 of them unchanged"), std::string::npos) << forced.out;
  struct stat after {};
  ASSERT_EQ(::stat(place_dir.c_str(), &after), 0);
  EXPECT_EQ(after.st_ino, before.st_ino);  // the same folder, not a copy
  EXPECT_EQ(snapshot(store / "objects"), objects);
  EXPECT_EQ(all_results(store), results);
  EXPECT_EQ(query(store, "SELECT COUNT(*) AS n FROM stage_runs WHERE status = 'done'"), "n\n4\n");
}

TEST(RunControl, SetOverridesAValueIsCheckedAsTheFileAndIsRecorded) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const fs::path store = dir / ".ppipe";
  // A bad --set: the file's message, naming the argument; nothing created.
  const auto unknown = ppipe({"run", recipe.string(), "--set", "placement.phi00=0.1"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("--set placement.phi00=0.1: unknown key 'phi00' in 'placement' "
                             "(did you mean 'phi0'?)"), std::string::npos) << unknown.err;
  const auto range = ppipe({"run", recipe.string(), "--set", "placement.phi0=0.9"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_NE(range.err.find("--set placement.phi0=0.9: placement.phi0 must be"), std::string::npos)
      << range.err;
  EXPECT_FALSE(fs::exists(store));

  ASSERT_EQ(ppipe({"run", recipe.string()}).exit_code, 0);
  const auto set = ppipe({"run", recipe.string(), "--set", "placement.phi0=0.1"});
  ASSERT_EQ(set.exit_code, 0) << set.err;
  EXPECT_EQ(stages_ran(set.out), 2) << set.out;  // both places; the samples are cached
  // phi0 of every placement is the one --set gave (as placed: within
  // rounding of the particle volumes over the box).
  EXPECT_EQ(query(store, "SELECT DISTINCT ROUND(value, 6) AS phi0 FROM results WHERE "
                         "stage = 'place' AND name = 'phi0'"), "phi0\n0.1\n");
  // The campaign records the run's recipe: the file, the overrides and
  // the effective recipe, which is the file with phi0: 0.1.
  const auto manifest = manifest_of(store)["provenance"];
  EXPECT_EQ(manifest["recipe_text"], small_recipe(1, 100));
  EXPECT_EQ(manifest["recipe_overrides"], nlohmann::json::array({"placement.phi0=0.1"}));
  const std::string effective = manifest["effective_recipe"];
  EXPECT_NE(effective.find("phi0: 0.1"), std::string::npos) << effective;
  // explain with the same --set: nothing to do; with another value, the
  // change from the campaign's recorded phi0 = 0.1.
  EXPECT_EQ(ppipe({"explain", recipe.string(), "--set", "placement.phi0=0.1"}).out,
            "0 to run; 4 cached\n");
  const auto other_value = ppipe({"explain", recipe.string(), "--set", "placement.phi0=0.2"});
  EXPECT_EQ(other_value.out.substr(0, other_value.out.find('\n')),
            "2 to run: 2 parameter changed; 2 cached");
  EXPECT_NE(other_value.out.find("    placement.phi0: 0.1 -> 0.2\n"), std::string::npos)
      << other_value.out;
  // Without --set the file's phi0 = 0.05 is back, and its results are
  // still in the store: nothing to run either.
  EXPECT_EQ(ppipe({"explain", recipe.string()}).out, "0 to run; 4 cached\n");
  // The database alone gives it back, and it is a recipe: run from a file
  // of its own (taking the campaign name over) it has nothing to do.
  const auto printed = ppipe({"recipe", "--campaign", "scenario", "--store", store.string()});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  EXPECT_EQ(printed.out, effective);
  EXPECT_EQ(ppipe({"recipe", "--campaign", "scenario", "--store", store.string(), "--file"}).out,
            small_recipe(1, 100));
  TempDir other;
  write_recipe(other, effective);
  const auto copy = ppipe({"run", (other / "recipe.yaml").string(), "--store", store.string(),
                           "--replace"});
  ASSERT_EQ(copy.exit_code, 0) << copy.err;
  EXPECT_EQ(stages_ran(copy.out), 0) << copy.out;
}

}  // namespace
}  // namespace ppipe::testing
