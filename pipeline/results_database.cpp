#include "pipeline/results_database.h"

#include <fmt/format.h>
#include <unistd.h>

#include <ctime>
#include <set>

#include "pipeline/database_views.h"
#include "pipeline/stage_key.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::Pending: return "pending";
    case RunStatus::Done: return "done";
    case RunStatus::Cached: return "cached";
    case RunStatus::Failed: return "failed";
    case RunStatus::Invalid: return "invalid";
    case RunStatus::Skipped: return "skipped";
    case RunStatus::Interrupted: return "interrupted";
  }
  return "unknown";
}

std::string sweep_column_name(const std::string& path) {
  std::string name;
  for (char c : path) name += (std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return name;
}

std::string utc_now_iso8601() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string host_name() {
  char buffer[256] = {0};
  if (::gethostname(buffer, sizeof buffer - 1) != 0) return "unknown";
  return buffer;
}

namespace {

std::string sql_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'' ? std::string("''") : std::string(1, c));
  return quoted + "'";
}

// Opens the file, moving aside a database of another schema version.
bool prepare_file(const fs::path& file) {
  if (!fs::exists(file)) return true;
  int version = 0;
  {
    SqliteConnection probe(file, false);
    version = static_cast<int>(probe.scalar_int("PRAGMA user_version"));
  }
  if (version == kDatabaseSchemaVersion) return false;
  if (version == 0) return true;  // created but never initialised
  const fs::path aside = file.string() + fmt::format(".schema-v{}", version);
  fs::rename(file, aside);
  for (const char* suffix : {"-wal", "-shm"}) {
    std::error_code ec;
    fs::remove(file.string() + suffix, ec);
  }
  return true;
}

}  // namespace

std::string with_rebuild_hint(const fs::path& file, const std::string& message) {
  const bool damaged = message.find("file is not a database") != std::string::npos ||
                       message.find("malformed") != std::string::npos;
  if (!damaged) return message;
  return fmt::format("{}: {}; the database is rebuilt from the store: delete it (and its -wal "
                     "and -shm files) and run the command again", file.string(), message);
}

ResultsDatabase::ResultsDatabase(const fs::path& file, const stages::StageRegistry& registry)
try : connection_((created_ = prepare_file(file), file), false) {
  connection_.execute("PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL;");
  if (connection_.scalar_int("PRAGMA user_version") != kDatabaseSchemaVersion) create_schema();
  for (const stages::Stage* stage : registry.all()) stage_names_.push_back(stage->spec().name);
  create_stage_tables(registry);
  SqliteTransaction transaction(connection_);
  store_result_name_aliases(connection_);
  refresh_generated_views(connection_, tables_, stage_names_);
  transaction.commit();
} catch (const std::runtime_error& e) {
  throw std::runtime_error(with_rebuild_hint(file, e.what()));
}

void ResultsDatabase::create_stage_tables(const stages::StageRegistry& registry) {
  // The tables only: their views follow the campaigns' sweeps
  // (refresh_generated_views).
  std::string sql;
  for (const stages::Stage* stage : registry.all()) {
    for (const auto& table : stage->spec().tables) {
      tables_[table.name] = table;
      std::string columns;
      for (const auto& c : table.columns) {
        const char* type = c.type == stages::ColumnSpec::Type::Real      ? "REAL"
                           : c.type == stages::ColumnSpec::Type::Integer ? "INTEGER"
                                                                         : "TEXT";
        columns += fmt::format(", \"{}\" {}", c.name, type);
      }
      sql += fmt::format(
          "CREATE TABLE IF NOT EXISTS \"object_{0}\"(key TEXT NOT NULL{1});\n"
          "CREATE INDEX IF NOT EXISTS \"object_{0}_key\" ON \"object_{0}\"(key);\n",
          table.name, columns);
    }
  }
  if (sql.empty()) return;
  SqliteTransaction transaction(connection_);
  connection_.execute(sql);
  transaction.commit();
}

void ResultsDatabase::insert_table_rows(const std::string& key, const json& tables) {
  for (const auto& [name, rows] : tables.items()) {
    const auto spec = tables_.find(name);
    if (spec == tables_.end()) {
      throw std::runtime_error("a stage reported rows for undeclared table " + name);
    }
    auto clear = connection_.prepare(fmt::format("DELETE FROM \"object_{}\" WHERE key = ?1", name));
    clear.bind(1, key);
    clear.step();
    std::string placeholders;
    for (std::size_t c = 0; c < spec->second.columns.size(); ++c) {
      placeholders += fmt::format(", ?{}", c + 2);
    }
    auto insert = connection_.prepare(
        fmt::format("INSERT INTO \"object_{}\" VALUES(?1{})", name, placeholders));
    for (const auto& row : rows) {
      insert.reset();
      insert.bind(1, key);
      for (std::size_t c = 0; c < spec->second.columns.size(); ++c) {
        const json& v = c < row.size() ? row[c] : json();
        SqlValue value = nullptr;
        if (v.is_number_integer()) value = v.get<std::int64_t>();
        else if (v.is_number()) value = v.get<double>();
        else if (v.is_string()) value = v.get<std::string>();
        else if (v.is_boolean()) value = static_cast<std::int64_t>(v.get<bool>());
        insert.bind(static_cast<int>(c + 2), value);
      }
      insert.step();
    }
  }
}

void ResultsDatabase::create_schema() {
  SqliteTransaction transaction(connection_);
  if (connection_.scalar_int("PRAGMA user_version") == kDatabaseSchemaVersion) return;
  connection_.execute(R"SQL(
CREATE TABLE campaigns(
  campaign_id   INTEGER PRIMARY KEY,
  name          TEXT NOT NULL UNIQUE,
  recipe_path   TEXT,
  recipe_digest TEXT,
  seed          INTEGER,
  created_at    TEXT,
  updated_at    TEXT,
  ppipe_version    TEXT,
  git_commit       TEXT,
  build_type       TEXT,
  lammps_version   TEXT,
  voro_version     TEXT,
  hdf5_version     TEXT,
  host             TEXT,
  command_line     TEXT,
  recipe_text      TEXT,
  recipe_overrides TEXT,
  effective_recipe TEXT,
  provenance_recorded_at TEXT);
CREATE TABLE scenes(
  scene_id     INTEGER PRIMARY KEY,
  campaign_id  INTEGER NOT NULL REFERENCES campaigns(campaign_id),
  point_digest TEXT NOT NULL,
  sweep_index  INTEGER NOT NULL,
  replicate    INTEGER NOT NULL,
  seed         INTEGER NOT NULL,
  label        TEXT,
  point_json   TEXT NOT NULL,
  params_json  TEXT NOT NULL,
  active       INTEGER NOT NULL DEFAULT 1,
  UNIQUE(campaign_id, point_digest, replicate));
CREATE TABLE objects(
  key           TEXT PRIMARY KEY,
  stage         TEXT NOT NULL,
  stage_version INTEGER NOT NULL,
  key_text      TEXT NOT NULL,
  created_at    TEXT,
  wall_seconds  REAL,
  host          TEXT);
CREATE TABLE scene_stages(
  scene_id INTEGER NOT NULL REFERENCES scenes(scene_id),
  stage    TEXT NOT NULL,
  key      TEXT NOT NULL,
  PRIMARY KEY(scene_id, stage));
CREATE TABLE stage_runs(
  scene_id      INTEGER NOT NULL REFERENCES scenes(scene_id),
  stage         TEXT NOT NULL,
  key           TEXT NOT NULL,
  stage_version INTEGER NOT NULL,
  status        TEXT NOT NULL,
  cache_hit     INTEGER NOT NULL DEFAULT 0,
  started_at    TEXT,
  finished_at   TEXT,
  wall_seconds  REAL,
  cpu_seconds   REAL,
  peak_rss_mb   REAL,
  host          TEXT,
  error         TEXT,
  PRIMARY KEY(scene_id, stage));
CREATE TABLE object_results(
  key   TEXT NOT NULL,
  name  TEXT NOT NULL,
  value REAL,
  unit  TEXT,
  PRIMARY KEY(key, name));
CREATE TABLE object_component_results(
  key            TEXT NOT NULL,
  component      INTEGER NOT NULL,
  component_name TEXT,
  name           TEXT NOT NULL,
  value          REAL,
  unit           TEXT,
  PRIMARY KEY(key, component, name));
CREATE TABLE result_name_aliases(
  stage TEXT NOT NULL,
  name  TEXT NOT NULL,
  alias TEXT NOT NULL,
  PRIMARY KEY(stage, alias));
CREATE VIEW component_results AS
  SELECT ss.scene_id, s.campaign_id, ss.stage, r.component, r.component_name,
         r.name, r.value, r.unit
  FROM scene_stages ss JOIN scenes s ON s.scene_id = ss.scene_id
  JOIN object_component_results r ON r.key = ss.key
  WHERE s.active = 1;
)SQL");
  connection_.execute(results_view_sql());
  connection_.execute(fmt::format("PRAGMA user_version = {}", kDatabaseSchemaVersion));
  transaction.commit();
}

void ResultsDatabase::ensure_sweep_columns(const std::vector<Scene>& scenes) {
  std::set<std::string> existing;
  {
    auto columns = connection_.prepare("SELECT name FROM pragma_table_info('scenes')");
    while (columns.step()) existing.insert(columns.column_text(0));
  }
  for (const Scene& scene : scenes) {
    for (const auto& [path, value] : scene.point) {
      const std::string column = sweep_column_name(path);
      if (existing.insert(column).second) {
        connection_.execute(fmt::format("ALTER TABLE scenes ADD COLUMN \"{}\"", column));
      }
    }
  }
}

std::int64_t ResultsDatabase::register_campaign(const std::string& name,
                                                const std::string& recipe_path,
                                                const std::string& recipe_digest,
                                                std::uint64_t seed,
                                                const std::vector<Scene>& scenes,
                                                std::vector<std::int64_t>& scene_ids,
                                                const std::vector<std::int64_t>& fixed_ids) {
  SqliteTransaction transaction(connection_);
  const std::string now = utc_now_iso8601();
  auto upsert = connection_.prepare(
      "INSERT INTO campaigns(name, recipe_path, recipe_digest, seed, created_at, updated_at) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?5) ON CONFLICT(name) DO UPDATE SET "
      "recipe_path = ?2, recipe_digest = ?3, seed = ?4, updated_at = ?5");
  upsert.bind(1, name).bind(2, recipe_path).bind(3, recipe_digest)
      .bind(4, static_cast<std::int64_t>(seed)).bind(5, now);
  upsert.step();
  auto find = connection_.prepare("SELECT campaign_id FROM campaigns WHERE name = ?1");
  find.bind(1, name);
  find.step();
  const std::int64_t campaign_id = find.column_int(0);

  ensure_sweep_columns(scenes);
  connection_.execute(fmt::format("UPDATE scenes SET active = 0 WHERE campaign_id = {}",
                                  campaign_id));
  scene_ids.clear();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const Scene& scene = scenes[i];
    json point = json::object();
    for (const auto& [path, value] : scene.point) point[path] = value;
    std::string columns, placeholders, updates;
    for (const auto& [path, value] : scene.point) {
      const std::string column = sweep_column_name(path);
      const std::string literal = value.is_string() ? sql_quote(value.get<std::string>())
                                                    : canonical_json(value);
      columns += ", \"" + column + "\"";
      placeholders += ", " + literal;
      updates += ", \"" + column + "\" = " + literal;
    }
    auto insert = connection_.prepare(fmt::format(
        "INSERT INTO scenes(scene_id, campaign_id, point_digest, sweep_index, replicate, seed, "
        "label, point_json, params_json, active{}) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, 1{}) "
        "ON CONFLICT(campaign_id, point_digest, replicate) DO UPDATE SET sweep_index = ?4, "
        "seed = ?6, label = ?7, point_json = ?8, params_json = ?9, active = 1{}",
        columns, placeholders, updates));
    insert.bind(1, fixed_ids.empty() ? SqlValue(nullptr) : SqlValue(fixed_ids[i]))
        .bind(2, campaign_id).bind(3, scene.point_digest)
        .bind(4, static_cast<std::int64_t>(scene.sweep_index))
        .bind(5, static_cast<std::int64_t>(scene.replicate))
        .bind(6, static_cast<std::int64_t>(scene.seed)).bind(7, scene.label)
        .bind(8, canonical_json(point)).bind(9, canonical_json(scene.params));
    insert.step();
    auto id = connection_.prepare(
        "SELECT scene_id FROM scenes WHERE campaign_id = ?1 AND point_digest = ?2 AND "
        "replicate = ?3");
    id.bind(1, campaign_id).bind(2, scene.point_digest)
        .bind(3, static_cast<std::int64_t>(scene.replicate));
    id.step();
    scene_ids.push_back(id.column_int(0));
  }
  refresh_generated_views(connection_, tables_, stage_names_);
  transaction.commit();
  return campaign_id;
}

void ResultsDatabase::record_plan(const Plan& plan, const std::vector<std::int64_t>& scene_ids,
                                  const std::vector<bool>& node_in_store) {
  SqliteTransaction transaction(connection_);
  auto map = connection_.prepare(
      "INSERT INTO scene_stages(scene_id, stage, key) VALUES(?1, ?2, ?3) "
      "ON CONFLICT(scene_id, stage) DO UPDATE SET key = ?3");
  // A run that is already recorded for the same key keeps its record
  // (status, times): a stage that finished keeps it while its object is in
  // the store, and a failed, invalid, skipped or interrupted attempt keeps
  // its status and error until a later attempt of the same key finishes
  // (record_success, record_failure), so a rerun that stops before reaching
  // it does not erase why it failed. Anything else starts as cached or
  // pending.
  auto run = connection_.prepare(
      "INSERT INTO stage_runs(scene_id, stage, key, stage_version, status, cache_hit) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6) ON CONFLICT(scene_id, stage) DO UPDATE SET "
      "key = ?3, stage_version = ?4, status = ?5, cache_hit = ?6, started_at = NULL, "
      "finished_at = NULL, wall_seconds = NULL, host = NULL, error = NULL "
      "WHERE stage_runs.key != ?3 "
      "OR (?7 = 1 AND stage_runs.status NOT IN ('done', 'cached')) "
      "OR (?7 = 0 AND stage_runs.status IN ('done', 'cached', 'pending'))");
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    const PlanNode& node = plan.nodes[n];
    const bool in_store = node_in_store[n];
    for (std::size_t scene : node.scenes) {
      map.reset();
      map.bind(1, scene_ids[scene]).bind(2, node.stage).bind(3, node.key);
      map.step();
      run.reset();
      run.bind(1, scene_ids[scene]).bind(2, node.stage).bind(3, node.key)
          .bind(4, static_cast<std::int64_t>(node.stage_version))
          .bind(5, std::string(to_string(in_store ? RunStatus::Cached : RunStatus::Pending)))
          .bind(6, static_cast<std::int64_t>(in_store ? 1 : 0))
          .bind(7, static_cast<std::int64_t>(in_store ? 1 : 0));
      run.step();
    }
  }
  transaction.commit();
}

void ResultsDatabase::record_provenance(const std::string& campaign, const Provenance& p) {
  auto update = connection_.prepare(
      "UPDATE campaigns SET ppipe_version = ?2, git_commit = ?3, build_type = ?4, "
      "lammps_version = ?5, voro_version = ?6, hdf5_version = ?7, host = ?8, command_line = ?9, "
      "recipe_text = ?10, recipe_overrides = ?11, effective_recipe = ?12, "
      "provenance_recorded_at = ?13 WHERE name = ?1");
  update.bind(1, campaign).bind(2, p.ppipe_version).bind(3, p.git_commit).bind(4, p.build_type)
      .bind(5, p.lammps_version).bind(6, p.voro_version).bind(7, p.hdf5_version).bind(8, p.host)
      .bind(9, p.command_line).bind(10, p.recipe_text)
      .bind(11, nlohmann::json(p.recipe_overrides).dump()).bind(12, p.effective_recipe)
      .bind(13, p.recorded_at);
  update.step();
}

std::vector<StageCost> ResultsDatabase::recorded_costs() {
  auto query = connection_.prepare(
      "SELECT r.stage, COALESCE(json_extract(s.params_json, '$.sampling.target_n'), 0), "
      "r.wall_seconds FROM stage_runs r JOIN scenes s ON s.scene_id = r.scene_id "
      "WHERE r.status = 'done' AND r.cache_hit = 0 AND r.wall_seconds > 0");
  std::vector<StageCost> costs;
  while (query.step()) {
    costs.push_back({query.column_text(0), query.column_int(1), query.column_double(2)});
  }
  return costs;
}

void ResultsDatabase::record_success(const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                                     const json& result_json, const json& components,
                                     const RunInfo& info, bool cache_hit, bool recomputed) {
  SqliteTransaction transaction(connection_);
  if (recomputed) {
    std::vector<std::string> tables = {"objects", "object_results", "object_component_results"};
    for (const auto& [name, spec] : tables_) tables.push_back("object_" + name);
    for (const auto& table : tables) {
      auto forget = connection_.prepare(fmt::format("DELETE FROM \"{}\" WHERE key = ?1", table));
      forget.bind(1, node.key);
      forget.step();
    }
  }
  auto object = connection_.prepare(
      "INSERT OR IGNORE INTO objects(key, stage, stage_version, key_text, created_at, "
      "wall_seconds, host) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  object.bind(1, node.key).bind(2, node.stage)
      .bind(3, static_cast<std::int64_t>(node.stage_version)).bind(4, node.key_text)
      .bind(5, info.finished_at).bind(6, info.wall_seconds).bind(7, info.host);
  object.step();
  auto scalar = connection_.prepare(
      "INSERT OR REPLACE INTO object_results(key, name, value, unit) VALUES(?1, ?2, ?3, ?4)");
  for (const auto& s : result_json.at("scalars")) {
    scalar.reset();
    scalar.bind(1, node.key).bind(2, s.at("name").get<std::string>())
        .bind(3, s.at("value").get<double>()).bind(4, s.at("unit").get<std::string>());
    scalar.step();
  }
  auto per_component = connection_.prepare(
      "INSERT OR REPLACE INTO object_component_results(key, component, component_name, name, "
      "value, unit) VALUES(?1, ?2, ?3, ?4, ?5, ?6)");
  for (const auto& s : result_json.at("component_scalars")) {
    const int c = s.at("component").get<int>();
    const std::string component_name =
        components.is_array() && c < static_cast<int>(components.size())
            ? components[c].value("name", "")
            : "";
    per_component.reset();
    per_component.bind(1, node.key).bind(2, static_cast<std::int64_t>(c)).bind(3, component_name)
        .bind(4, s.at("name").get<std::string>()).bind(5, s.at("value").get<double>())
        .bind(6, s.at("unit").get<std::string>());
    per_component.step();
  }
  if (result_json.contains("tables")) insert_table_rows(node.key, result_json.at("tables"));
  // A group stage's key is final only once its members are settled.
  auto map = connection_.prepare(
      "INSERT INTO scene_stages(scene_id, stage, key) VALUES(?1, ?2, ?3) "
      "ON CONFLICT(scene_id, stage) DO UPDATE SET key = ?3");
  for (std::size_t scene : node.scenes) {
    map.reset();
    map.bind(1, scene_ids[scene]).bind(2, node.stage).bind(3, node.key);
    map.step();
  }
  auto run = connection_.prepare(
      "INSERT OR REPLACE INTO stage_runs(scene_id, stage, key, stage_version, status, cache_hit, "
      "started_at, finished_at, wall_seconds, cpu_seconds, peak_rss_mb, host, error) "
      "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?11, ?12, ?10, NULL)");
  for (std::size_t scene : node.scenes) {
    run.reset();
    run.bind(1, scene_ids[scene]).bind(2, node.stage).bind(3, node.key)
        .bind(4, static_cast<std::int64_t>(node.stage_version))
        .bind(5, std::string(to_string(cache_hit ? RunStatus::Cached : RunStatus::Done)))
        .bind(6, static_cast<std::int64_t>(cache_hit ? 1 : 0))
        .bind(7, info.started_at).bind(8, info.finished_at).bind(9, info.wall_seconds)
        .bind(10, info.host).bind(11, info.cpu_seconds).bind(12, info.peak_rss_mb);
    run.step();
  }
  transaction.commit();
}

void ResultsDatabase::record_failure(const PlanNode& node, const std::vector<std::int64_t>& scene_ids,
                                     RunStatus status, const std::string& message,
                                     const RunInfo& info) {
  SqliteTransaction transaction(connection_);
  auto run = connection_.prepare(
      "INSERT OR REPLACE INTO stage_runs(scene_id, stage, key, stage_version, status, cache_hit, "
      "started_at, finished_at, wall_seconds, host, error) "
      "VALUES(?1, ?2, ?3, ?4, ?5, 0, ?6, ?7, ?8, ?9, ?10)");
  for (std::size_t scene : node.scenes) {
    run.reset();
    run.bind(1, scene_ids[scene]).bind(2, node.stage).bind(3, node.key)
        .bind(4, static_cast<std::int64_t>(node.stage_version))
        .bind(5, std::string(to_string(status)))
        .bind(6, info.started_at.empty() ? SqlValue(nullptr) : SqlValue(info.started_at))
        .bind(7, info.finished_at.empty() ? SqlValue(nullptr) : SqlValue(info.finished_at))
        .bind(8, info.wall_seconds).bind(9, info.host).bind(10, message);
    run.step();
  }
  transaction.commit();
}

bool ResultsDatabase::has_object(const std::string& key) {
  auto query = connection_.prepare("SELECT 1 FROM objects WHERE key = ?1");
  query.bind(1, key);
  return query.step();
}

std::optional<std::string> ResultsDatabase::stored_key(std::int64_t scene_id,
                                                       const std::string& stage) {
  auto query = connection_.prepare(
      "SELECT key FROM stage_runs WHERE scene_id = ?1 AND stage = ?2 AND "
      "status IN ('done', 'cached')");
  query.bind(1, scene_id).bind(2, stage);
  if (!query.step()) return std::nullopt;
  return query.column_text(0);
}

std::vector<std::string> referenced_keys(SqliteConnection& connection) {
  std::vector<std::string> keys;
  auto query = connection.prepare(
      "SELECT DISTINCT key FROM scene_stages");
  while (query.step()) keys.push_back(query.column_text(0));
  return keys;
}

}  // namespace ppipe::pipeline
