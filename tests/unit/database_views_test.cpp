// The generated views of the results database: `results` answers to a
// renamed result's old and new spelling whichever the object stores;
// scene_summary has one row per active scene with the campaigns' swept
// parameters as columns; ensemble_stats and variability carry the swept
// values of their `point` as columns.
#include <gtest/gtest.h>

#include "pipeline/plan.h"
#include "pipeline/results_database.h"
#include "stages/registry.h"
#include "tests/support/temp_dir.h"

namespace ppipe::pipeline {
namespace {

using nlohmann::json;

Scene scene_at(const std::string& path, double value, int replicate) {
  Scene scene;
  scene.point = {{path, value}};
  scene.point_digest = path + std::to_string(value);
  scene.replicate = replicate;
  scene.params = json::object();
  scene.label = path + "=" + std::to_string(value) + ", rep " + std::to_string(replicate);
  return scene;
}

json scalars(const std::vector<std::pair<std::string, double>>& values) {
  json list = json::array();
  for (const auto& [name, value] : values) list.push_back({{"name", name}, {"value", value}, {"unit", ""}});
  return {{"scalars", list}, {"component_scalars", json::array()}};
}

PlanNode node_of(const std::string& stage, const std::string& key, std::size_t scene) {
  PlanNode node;
  node.stage = stage;
  node.key = key;
  node.stage_version = 1;
  node.scenes = {scene};
  return node;
}

struct TwoCampaigns {
  testing::TempDir dir;
  ResultsDatabase database{dir / "results.sqlite", stages::default_registry()};
  std::vector<std::int64_t> phi_ids, n_ids;

  TwoCampaigns() {
    // Campaign "phi": placement.phi0 in {0.05, 0.1}, two replicates each.
    database.register_campaign(
        "phi", "/phi.yaml", "d1", 1,
        {scene_at("placement.phi0", 0.05, 1), scene_at("placement.phi0", 0.05, 2),
         scene_at("placement.phi0", 0.1, 1), scene_at("placement.phi0", 0.1, 2)},
        phi_ids);
    // Campaign "n": sampling.target_n in {30, 45}, one replicate.
    database.register_campaign("n", "/n.yaml", "d2", 1,
                               {scene_at("sampling.target_n", 30, 1),
                                scene_at("sampling.target_n", 45, 1)},
                               n_ids);
  }
  std::string text(const std::string& sql) {
    auto query = database.connection().prepare(sql);
    std::string out;
    while (query.step()) {
      for (int c = 0; c < query.column_count(); ++c) {
        const SqlValue v = query.column(c);
        out += (c ? "," : "");
        if (std::holds_alternative<std::nullptr_t>(v)) out += "NULL";
        else if (std::holds_alternative<std::int64_t>(v)) out += std::to_string(std::get<std::int64_t>(v));
        else if (std::holds_alternative<double>(v)) out += fmt_double(std::get<double>(v));
        else out += std::get<std::string>(v);
      }
      out += "\n";
    }
    return out;
  }
  static std::string fmt_double(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
  }
};

TEST(DatabaseViews, ResultsAnswerToTheOldAndTheNewSpelling) {
  TwoCampaigns db;
  // Scene 1's packing was written after the rename, scene 2's before it.
  db.database.record_success(node_of("packing", "new", 0), db.phi_ids,
                             scalars({{"Z_nr", 5.5}, {"phi", 0.6}}), json(), {}, false);
  db.database.record_success(node_of("packing", "old", 1), db.phi_ids,
                             scalars({{"z_nr", 4.5}, {"p99_relative_overlap", 0.01}}), json(), {},
                             false);
  // An object that stores both spellings is not doubled.
  db.database.record_success(node_of("packing", "both", 2), db.phi_ids,
                             scalars({{"Z", 6.0}, {"z", 6.0}}), json(), {}, false);
  EXPECT_EQ(db.text("SELECT scene_id, name, value FROM results WHERE stage = 'packing' "
                    "ORDER BY scene_id, name"),
            "1,Z_nr,5.5\n1,phi,0.6\n1,z_nr,5.5\n"
            "2,Z_nr,4.5\n2,p99_relative_overlap,0.01\n2,relative_overlap_p99,0.01\n2,z_nr,4.5\n"
            "3,Z,6\n3,z,6\n");
  // Only the packing stage's names are aliased: compress's Z_nr stays alone.
  db.database.record_success(node_of("compress", "c", 3), db.phi_ids, scalars({{"Z_nr", 6.1}}),
                             json(), {}, false);
  EXPECT_EQ(db.text("SELECT name FROM results WHERE stage = 'compress'"), "Z_nr\n");
  EXPECT_EQ(db.text("SELECT COUNT(*) FROM result_name_aliases WHERE stage = 'packing' AND "
                    "name = 'Z_nr' AND alias = 'z_nr'"),
            "1\n");
}

TEST(DatabaseViews, SceneSummaryHasOneRowPerSceneAndTheSweptColumns) {
  TwoCampaigns db;
  db.database.record_success(node_of("packing", "k1", 0), db.phi_ids,
                             scalars({{"phi", 0.61}, {"Z", 5.9}, {"Z_nr", 6.2},
                                      {"rattler_fraction", 0.2}, {"zero_contact_fraction", 0.05}}),
                             json(), {.wall_seconds = 2.0, .cpu_seconds = 1.5}, false);
  db.database.record_success(node_of("sample", "s1", 0), db.phi_ids, scalars({}), json(),
                             {.wall_seconds = 0.5, .cpu_seconds = 0.25}, false);
  // Scene 2's packing predates the rename.
  db.database.record_success(node_of("packing", "k2", 1), db.phi_ids,
                             scalars({{"z_nr", 4.0}}), json(), {}, false);
  db.database.record_failure(node_of("sample", "s2", 1), db.phi_ids, RunStatus::Failed, "no", {});
  EXPECT_EQ(db.text("SELECT scene_id, campaign, replicate, placement_phi0, sampling_target_n, phi, Z, "
                    "Z_nr, rattler_fraction, zero_contact_fraction, packing_status, sample_status, "
                    "compress_status, state, wall_seconds, cpu_seconds FROM scene_summary "
                    "ORDER BY scene_id"),
            "1,phi,1,0.05,NULL,0.61,5.9,6.2,0.2,0.05,done,done,NULL,done,2.5,1.75\n"
            "2,phi,2,0.05,NULL,NULL,NULL,4,NULL,NULL,done,failed,NULL,failed,0,0\n"
            "3,phi,1,0.1,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL\n"
            "4,phi,2,0.1,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL\n"
            "5,n,1,NULL,30,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL\n"
            "6,n,1,NULL,45,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL,NULL\n");
}

TEST(DatabaseViews, GroupTablesCarryTheSweptValuesOfTheirPoint) {
  TwoCampaigns db;
  json ensemble = scalars({});
  // point, n_particles, source, quantity, component, unit, replicates, ...
  ensemble["tables"]["ensemble_stats"] = {
      {"{\"placement.phi0\":0.1}", nullptr, "packing", "phi", nullptr, "", 2, 0, 0.6}};
  db.database.record_success(node_of("ensemble", "e", 2), db.phi_ids, ensemble, json(), {}, false);
  EXPECT_EQ(db.text("SELECT scene_id, placement_phi0, sampling_target_n, quantity, mean "
                    "FROM ensemble_stats"),
            "3,0.1,NULL,phi,0.6\n");
  // Variability's point holds every swept value but N: the N column is
  // its n_particles.
  json variability = scalars({});
  variability["tables"]["variability"] = {{"{}", 30, 3, 0, 0.55}, {"{}", 45, 3, 0, 0.57}};
  db.database.record_success(node_of("variability", "v", 0), db.n_ids, variability, json(), {},
                             false);
  EXPECT_EQ(db.text("SELECT sampling_target_n, placement_phi0, n_particles, phi_mean "
                    "FROM variability ORDER BY n_particles"),
            "30,NULL,30,0.55\n45,NULL,45,0.57\n");
}

TEST(DatabaseViews, ReopeningChangesNoView) {
  TwoCampaigns db;
  const std::string before = db.text("SELECT name, sql FROM sqlite_master ORDER BY name");
  const auto cookie = db.database.connection().scalar_int("PRAGMA schema_version");
  ResultsDatabase again(db.dir / "results.sqlite", stages::default_registry());
  EXPECT_EQ(again.connection().scalar_int("PRAGMA schema_version"), cookie);
  EXPECT_EQ(db.text("SELECT name, sql FROM sqlite_master ORDER BY name"), before);
}

}  // namespace
}  // namespace ppipe::pipeline
