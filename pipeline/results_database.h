// The results database (results.sqlite in the store): an index of what the
// store holds, written only by the orchestrator, one transaction per
// finished stage. Its tables and views are a public interface, documented
// in docs/database.md; the schema version is PRAGMA user_version. A
// database of another version is moved aside and rebuilt from the store,
// never migrated in place.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/plan.h"
#include "pipeline/provenance.h"
#include "pipeline/sqlite_connection.h"
#include "pipeline/stage_cost.h"
#include "stages/registry.h"
#include "stages/stage.h"

namespace ppipe::pipeline {

// 2: scene_summary, the swept parameters as columns of the stage tables
// with a `point`, result_name_aliases and the old spellings in `results`.
// 3: campaigns gained the provenance columns (pipeline/provenance.h).
inline constexpr int kDatabaseSchemaVersion = 3;

// Where and when one stage ran.
struct RunInfo {
  std::string started_at;   // ISO 8601, UTC
  std::string finished_at;
  double wall_seconds = 0.0;
  std::string host;
  double peak_rss_mb = 0.0;
  double cpu_seconds = 0.0;
};

enum class RunStatus { Pending, Done, Cached, Failed, Invalid, Skipped, Interrupted };
const char* to_string(RunStatus status);

// `message` (an SQLite error on opening `file`), with the way out when it
// says the file is damaged: the database is only an index of the store, so
// deleting it makes the next command rebuild it.
std::string with_rebuild_hint(const std::filesystem::path& file, const std::string& message);

// The keys referenced by any scene, active or not (ResultsDatabase::
// referenced_keys), on any connection to the database, a read-only one too.
std::vector<std::string> referenced_keys(SqliteConnection& connection);

class ResultsDatabase {
 public:
  // The stages' declared tables (TableSpec) are created as needed: a stage
  // added later brings its tables to an existing database.
  ResultsDatabase(const std::filesystem::path& file, const stages::StageRegistry& registry);

  // True when the file did not exist (or was of another version): the
  // caller should rebuild it from the store.
  bool created() const { return created_; }

  // Upserts the campaign and its scenes in one transaction; returns the
  // campaign id and fills scene ids (in scene order). Scenes keep their id
  // across runs (same sweep point and replicate); scenes no longer in the
  // recipe are marked inactive. `fixed_ids` (from a campaign manifest)
  // forces ids when rebuilding.
  std::int64_t register_campaign(const std::string& name, const std::string& recipe_path,
                                 const std::string& recipe_digest, std::uint64_t seed,
                                 const std::vector<Scene>& scenes,
                                 std::vector<std::int64_t>& scene_ids,
                                 const std::vector<std::int64_t>& fixed_ids = {});

  // The campaign's provenance, as its latest run recorded it.
  void record_provenance(const std::string& campaign, const Provenance& provenance);

  // Records which object every (scene, stage) uses and its state now:
  // Cached when the object is in the store, Pending otherwise.
  void record_plan(const Plan& plan, const std::vector<std::int64_t>& scene_ids,
                   const std::vector<bool>& node_in_store);

  // A finished stage: the object, its results, and a stage run per scene.
  // `recomputed`: a forced recomputation (`run --force`) of a key that may
  // be indexed already; its earlier rows are replaced, in the same
  // transaction, by the new result's.
  void record_success(const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                      const nlohmann::json& result_json, const nlohmann::json& components,
                      const RunInfo& run, bool cache_hit, bool recomputed = false);
  void record_failure(const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                      RunStatus status, const std::string& message, const RunInfo& run);

  // What every stage that ran (not a cache hit) took, with its scene's
  // sampling.target_n (0 when none): the history behind `run`'s ETA.
  std::vector<StageCost> recorded_costs();

  // Whether the object's results are already indexed.
  bool has_object(const std::string& key);

  // The key a scene's stage used last, if any.
  std::optional<std::string> stored_key(std::int64_t scene_id, const std::string& stage);

  // Keys referenced by any scene, active or not: the scenes of an earlier
  // recipe under the campaign's name (`run --replace`, a sweep narrowed)
  // keep theirs until they are deleted.
  std::vector<std::string> referenced_keys() { return pipeline::referenced_keys(connection_); }

  SqliteConnection& connection() { return connection_; }

 private:
  void create_schema();
  void create_stage_tables(const stages::StageRegistry& registry);
  void insert_table_rows(const std::string& key, const nlohmann::json& tables);
  void ensure_sweep_columns(const std::vector<Scene>& scenes);

  bool created_ = false;  // declared first: set while connection_ is opened
  SqliteConnection connection_;
  std::map<std::string, stages::TableSpec> tables_;
  std::vector<std::string> stage_names_;  // the registry's, in its order
};

// The column name for a swept path in `scenes`: "placement.phi0" ->
// "placement_phi0", "components.API.mean_um" -> "components_API_mean_um".
std::string sweep_column_name(const std::string& path);

std::string utc_now_iso8601();
std::string host_name();

}  // namespace ppipe::pipeline
