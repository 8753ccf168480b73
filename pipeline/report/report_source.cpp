#include "pipeline/report/report_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "pipeline/read_only_database.h"
#include "pipeline/results_database.h"
#include "store/content_store.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::report {

std::string sql_literal(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'' ? std::string("''") : std::string(1, c));
  return quoted + "'";
}

ReportSource::ReportSource(const fs::path& store_dir, const std::string& campaign)
    : store_dir_(store_dir) {
  if (!fs::exists(store_dir / "FORMAT")) {
    throw std::invalid_argument("no store at " + store_dir.string() + " (use --store DIR)");
  }
  const fs::path database = store_dir / "results.sqlite";
  if (!fs::exists(database)) {
    // The report writes nothing, so it does not rebuild the database itself.
    throw std::runtime_error("the store " + store_dir.string() +
                             " has no results.sqlite; `ppipe status RECIPE` or `ppipe query` "
                             "rebuilds it from the store");
  }
  connection_ = pipeline::open_untouched(database);
  const std::int64_t version = connection_->scalar_int("PRAGMA user_version");
  if (version != pipeline::kDatabaseSchemaVersion) {
    throw std::runtime_error(fmt::format(
        "{} has schema version {}, this ppipe reads {}; the next `ppipe run RECIPE` rebuilds "
        "it from the store (or delete it, and `ppipe query` rebuilds it)",
        database.string(), version, pipeline::kDatabaseSchemaVersion));
  }

  const Table campaigns = query("SELECT campaign_id, name FROM campaigns ORDER BY name");
  std::string names;
  for (const auto& row : campaigns.rows) {
    const std::string name = std::get<std::string>(row[1]);
    names += (names.empty() ? "" : ", ") + name;
    if (name == campaign || (campaign.empty() && campaigns.rows.size() == 1)) {
      campaign_ = name;
      campaign_id_ = std::get<std::int64_t>(row[0]);
    }
  }
  if (campaign_.empty()) {
    if (campaigns.rows.empty()) {
      throw std::invalid_argument("the store " + store_dir.string() + " holds no campaign yet");
    }
    throw std::invalid_argument(
        campaign.empty() ? "the store holds several campaigns (" + names + "); choose one with --campaign"
                         : "no campaign '" + campaign + "' in the store (it holds: " + names + ")");
  }

  const Table scenes = query(fmt::format(
      "SELECT scene_id, label, replicate, point_json, params_json FROM scenes "
      "WHERE campaign_id = {} AND active = 1 ORDER BY scene_id",
      campaign_id_));
  for (const auto& row : scenes.rows) {
    SceneInfo scene;
    scene.id = std::get<std::int64_t>(row[0]);
    scene.label = cli::value_text(row[1]);
    scene.replicate = std::get<std::int64_t>(row[2]);
    scene.point = json::parse(cli::value_text(row[3]));
    if (scenes_.empty()) {
      const json params = json::parse(cli::value_text(row[4]));
      for (const auto& component : params.value("components", json::array())) {
        components_.push_back(component.value("name", ""));
      }
    }
    scenes_.push_back(std::move(scene));
  }
  // The swept paths in recipe order: the manifest keeps the point as a list
  // of [path, value]; the database's JSON object sorts its keys, so the
  // order comes from the scene columns, which were added in recipe order.
  const Table columns = query("SELECT name FROM pragma_table_info('scenes') ORDER BY cid");
  std::vector<std::string> column_names;
  for (const auto& row : columns.rows) column_names.push_back(cli::value_text(row[0]));
  if (!scenes_.empty()) {
    std::vector<std::pair<std::size_t, std::string>> ordered;
    for (const auto& [path, value] : scenes_.front().point.items()) {
      const std::string column = pipeline::sweep_column_name(path);
      std::size_t position = column_names.size();
      for (std::size_t c = 0; c < column_names.size(); ++c) {
        if (column_names[c] == column) position = c;
      }
      ordered.emplace_back(position, path);
    }
    std::sort(ordered.begin(), ordered.end());
    for (const auto& [position, path] : ordered) swept_paths_.push_back(path);
  }
}

const SceneInfo* ReportSource::scene(std::int64_t id) const {
  for (const auto& scene : scenes_) {
    if (scene.id == id) return &scene;
  }
  return nullptr;
}

Table ReportSource::query(const std::string& sql) {
  auto statement = connection_->prepare(sql);
  Table table;
  for (int c = 0; c < statement.column_count(); ++c) table.columns.push_back(statement.column_name(c));
  while (statement.step()) {
    std::vector<pipeline::SqlValue> row;
    for (int c = 0; c < statement.column_count(); ++c) row.push_back(statement.column(c));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string ReportSource::object_key(std::int64_t scene_id, const std::string& stage) {
  const Table found = query(fmt::format(
      "SELECT key FROM scene_stages WHERE scene_id = {} AND stage = {}", scene_id,
      sql_literal(stage)));
  return found.rows.empty() ? "" : cli::value_text(found.rows[0][0]);
}

std::optional<fs::path> ReportSource::artifact(std::int64_t scene_id, const std::string& stage,
                                               const std::string& name) {
  const std::string key = object_key(scene_id, stage);
  if (key.empty() || !store::is_key(key)) return std::nullopt;
  const fs::path file = store::ContentStore::object_dir(store_dir_, key) / name;
  if (!fs::is_regular_file(file)) return std::nullopt;
  return file;
}

}  // namespace ppipe::report
