// What stage_runs keeps across runs: a failed attempt's status and error
// stay until a later attempt of the same key finishes, so a rerun that
// stops before it does not erase why it failed; a changed key (another
// computation) starts afresh.
#include <gtest/gtest.h>

#include "pipeline/plan.h"
#include "pipeline/results_database.h"
#include "stages/registry.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

struct OneStage {
  testing::TempDir dir;
  ResultsDatabase database{dir / "results.sqlite", stages::default_registry()};
  std::vector<std::int64_t> scene_ids;
  Plan plan;

  OneStage() {
    Scene scene;
    scene.point_digest = "p";
    scene.params = nlohmann::json::object();
    scene.label = "rep 1";
    plan.scenes = {scene};
    database.register_campaign("c", "/r.yaml", "d", 1, plan.scenes, scene_ids);
    PlanNode node;
    node.key = "k1";
    node.stage = "sample";
    node.stage_version = 1;
    node.scenes = {0};
    plan.nodes = {node};
  }
  std::string row() {
    auto query = database.connection().prepare(
        "SELECT key || ' ' || status || ' ' || COALESCE(error, '-') FROM stage_runs");
    return query.step() ? query.column_text(0) : std::string("(none)");
  }
};

TEST(StageRunRecord, AFailureOutlivesARerunThatDoesNotReachIt) {
  OneStage s;
  s.database.record_plan(s.plan, s.scene_ids, {false});
  EXPECT_EQ(s.row(), "k1 pending -");
  s.database.record_failure(s.plan.nodes[0], s.scene_ids, RunStatus::Failed, "told to fail", {});
  EXPECT_EQ(s.row(), "k1 failed told to fail");
  // The next run plans the same key and stops before running it.
  s.database.record_plan(s.plan, s.scene_ids, {false});
  EXPECT_EQ(s.row(), "k1 failed told to fail");
  // Physically invalid, skipped and interrupted are kept the same way.
  for (auto status : {RunStatus::Invalid, RunStatus::Skipped, RunStatus::Interrupted}) {
    s.database.record_failure(s.plan.nodes[0], s.scene_ids, status, "why", {});
    s.database.record_plan(s.plan, s.scene_ids, {false});
    EXPECT_EQ(s.row(), std::string("k1 ") + to_string(status) + " why");
  }
  // Another key is another computation: it starts as pending.
  s.plan.nodes[0].key = "k2";
  s.database.record_plan(s.plan, s.scene_ids, {false});
  EXPECT_EQ(s.row(), "k2 pending -");
}

TEST(StageRunRecord, AnObjectInTheStoreMakesAFailedRowCached) {
  OneStage s;
  s.database.record_plan(s.plan, s.scene_ids, {false});
  s.database.record_failure(s.plan.nodes[0], s.scene_ids, RunStatus::Failed, "told to fail", {});
  // Another campaign published the same key meanwhile.
  s.database.record_plan(s.plan, s.scene_ids, {true});
  EXPECT_EQ(s.row(), "k1 cached -");
}

}  // namespace
}  // namespace ppipe::pipeline
