#include "pipeline/database_views.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>

#include "pipeline/result_names.h"
#include "pipeline/results_database.h"

namespace ppipe::pipeline {

namespace {

std::string sql_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'' ? std::string("''") : std::string(1, c));
  return quoted + "'";
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A swept path and the column it becomes.
struct SweptColumn {
  std::string path;
  std::string column;
};

// Every swept path of any scene of any campaign, in path order. A path
// whose column name another path already took ("a.b" and "a_b") keeps only
// the first; a path with a double quote cannot be a JSON path and is left
// to point_json.
std::vector<SweptColumn> swept_columns(SqliteConnection& connection) {
  std::vector<SweptColumn> columns;
  std::set<std::string> taken;
  auto paths = connection.prepare(
      "SELECT DISTINCT j.key FROM scenes, json_each(scenes.point_json) j ORDER BY 1");
  while (paths.step()) {
    const std::string path = paths.column_text(0);
    if (path.find('"') != std::string::npos) continue;
    const std::string column = sweep_column_name(path);
    if (taken.insert(lower(column)).second) columns.push_back({path, column});
  }
  return columns;
}

// Replaces the view `name` by `sql` (the whole CREATE VIEW statement)
// unless it is already that.
void ensure_view(SqliteConnection& connection, const std::string& name, const std::string& sql) {
  auto existing = connection.prepare("SELECT sql FROM sqlite_master WHERE type = 'view' AND name = ?1");
  existing.bind(1, name);
  if (existing.step() && existing.column_text(0) == sql) return;
  connection.execute(fmt::format("DROP VIEW IF EXISTS \"{}\";\n{};", name, sql));
}

std::string stage_table_view_sql(const stages::TableSpec& table,
                                 const std::vector<SweptColumn>& swept) {
  std::set<std::string> names = {"scene_id", "campaign_id", "stage"};
  std::string selected;
  bool has_point = false, has_n = false;
  for (const auto& c : table.columns) {
    selected += fmt::format(", t.\"{}\"", c.name);
    names.insert(lower(c.name));
    has_point = has_point || c.name == "point";
    has_n = has_n || c.name == "n_particles";
  }
  if (has_point) {
    for (const auto& s : swept) {
      if (names.count(lower(s.column))) continue;  // a table column of that name wins
      std::string value = fmt::format("json_extract(t.point, {})", sql_quote("$.\"" + s.path + "\""));
      // The N of an N-sweep is the row's n_particles (variability's point
      // holds every swept value but N).
      if (s.path == "sampling.target_n" && has_n) value = "COALESCE(" + value + ", t.n_particles)";
      selected += fmt::format(", {} AS \"{}\"", value, s.column);
    }
  }
  return fmt::format(
      "CREATE VIEW \"{0}\" AS SELECT ss.scene_id, s.campaign_id, ss.stage{1} "
      "FROM scene_stages ss JOIN scenes s ON s.scene_id = ss.scene_id "
      "JOIN \"object_{0}\" t ON t.key = ss.key WHERE s.active = 1",
      table.name, selected);
}

// A result of the scene's packing stage under its current name, or under
// its old one for an object written before the rename.
std::string packing_result(const std::string& name) {
  std::string names = sql_quote(name);
  for (const auto& a : result_name_aliases()) {
    if (a.stage == "packing" && a.name == name) names += ", " + sql_quote(a.alias);
  }
  return fmt::format(
      "(SELECT r.value FROM scene_stages ss JOIN object_results r ON r.key = ss.key "
      "WHERE ss.scene_id = s.scene_id AND ss.stage = 'packing' AND r.name IN ({}) "
      "ORDER BY r.name = {} DESC LIMIT 1)",
      names, sql_quote(name));
}

std::string scene_summary_sql(const std::vector<SweptColumn>& swept,
                              const std::vector<std::string>& stage_names) {
  std::string columns =
      "s.scene_id, s.campaign_id, c.name AS campaign, s.label, s.sweep_index, s.replicate";
  std::set<std::string> names = {"scene_id", "campaign_id", "campaign", "label", "sweep_index",
                                 "replicate", "state", "wall_seconds", "cpu_seconds"};
  for (const auto& r : scene_summary_results()) names.insert(lower(r));
  for (const auto& stage : stage_names) names.insert(lower(stage + "_status"));
  for (const auto& s : swept) {
    if (names.insert(lower(s.column)).second) columns += fmt::format(", s.\"{}\"", s.column);
  }
  for (const auto& r : scene_summary_results()) {
    columns += fmt::format(", {} AS \"{}\"", packing_result(r), r);
  }
  columns +=
      ", (SELECT CASE WHEN COUNT(*) = 0 THEN NULL "
      "WHEN SUM(status IN ('failed', 'invalid')) > 0 THEN 'failed' "
      "WHEN SUM(status IN ('done', 'cached')) < COUNT(*) THEN 'incomplete' ELSE 'done' END "
      "FROM stage_runs WHERE scene_id = s.scene_id) AS state";
  for (const auto& stage : stage_names) {
    columns += fmt::format(
        ", (SELECT status FROM stage_runs WHERE scene_id = s.scene_id AND stage = {}) AS \"{}_status\"",
        sql_quote(stage), stage);
  }
  columns +=
      ", (SELECT SUM(wall_seconds) FROM stage_runs WHERE scene_id = s.scene_id) AS wall_seconds"
      ", (SELECT SUM(cpu_seconds) FROM stage_runs WHERE scene_id = s.scene_id) AS cpu_seconds";
  return "CREATE VIEW scene_summary AS SELECT " + columns +
         " FROM scenes s JOIN campaigns c ON c.campaign_id = s.campaign_id WHERE s.active = 1";
}

}  // namespace

const std::vector<std::string>& scene_summary_results() {
  static const std::vector<std::string> names = {"phi", "Z", "Z_nr", "rattler_fraction",
                                                 "zero_contact_fraction"};
  return names;
}

std::string results_view_sql() {
  // The second part renames: a row of a renamed result under its other
  // spelling (old -> new for an object written before the rename, new ->
  // old for one written after), unless the object stores both.
  return R"SQL(
CREATE VIEW results AS
  SELECT ss.scene_id, s.campaign_id, ss.stage, r.name, r.value, r.unit
  FROM scene_stages ss JOIN scenes s ON s.scene_id = ss.scene_id
  JOIN object_results r ON r.key = ss.key
  WHERE s.active = 1
  UNION ALL
  SELECT ss.scene_id, s.campaign_id, ss.stage,
         CASE WHEN r.name = a.name THEN a.alias ELSE a.name END, r.value, r.unit
  FROM scene_stages ss JOIN scenes s ON s.scene_id = ss.scene_id
  JOIN object_results r ON r.key = ss.key
  JOIN result_name_aliases a ON a.stage = ss.stage AND r.name IN (a.name, a.alias)
  WHERE s.active = 1 AND NOT EXISTS (
    SELECT 1 FROM object_results o WHERE o.key = r.key
    AND o.name = CASE WHEN r.name = a.name THEN a.alias ELSE a.name END);
)SQL";
}

void store_result_name_aliases(SqliteConnection& connection) {
  std::set<std::string> wanted, stored;
  for (const auto& a : result_name_aliases()) wanted.insert(a.stage + "\n" + a.name + "\n" + a.alias);
  auto rows = connection.prepare("SELECT stage, name, alias FROM result_name_aliases");
  while (rows.step()) {
    stored.insert(rows.column_text(0) + "\n" + rows.column_text(1) + "\n" + rows.column_text(2));
  }
  if (stored == wanted) return;
  std::string sql = "DELETE FROM result_name_aliases;\n";
  for (const auto& a : result_name_aliases()) {
    sql += fmt::format("INSERT INTO result_name_aliases(stage, name, alias) VALUES({}, {}, {});\n",
                       sql_quote(a.stage), sql_quote(a.name), sql_quote(a.alias));
  }
  connection.execute(sql);
}

void refresh_generated_views(SqliteConnection& connection,
                             const std::map<std::string, stages::TableSpec>& tables,
                             const std::vector<std::string>& stage_names) {
  const std::vector<SweptColumn> swept = swept_columns(connection);
  for (const auto& [name, table] : tables) {
    ensure_view(connection, name, stage_table_view_sql(table, swept));
  }
  ensure_view(connection, "scene_summary", scene_summary_sql(swept, stage_names));
}

}  // namespace ppipe::pipeline
