// What a report reads: one campaign of a store, through its database and
// its stored artifacts, and nothing else. Opening it writes nothing: the
// database is opened immutable when no -wal file is beside it (after a
// finished run), read-only otherwise (a run is writing; its -wal and -shm
// exist already), and no missing database is rebuilt.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/cli/table_printer.h"
#include "pipeline/sqlite_connection.h"

namespace ppipe::report {

using Table = cli::ResultTable;

struct SceneInfo {
  std::int64_t id = 0;
  std::string label;  // "placement.phi0=0.05, rep 1"
  std::int64_t replicate = 1;
  nlohmann::json point;  // swept path -> value
};

class ReportSource {
 public:
  // `campaign` may be empty when the store holds exactly one campaign.
  // Throws std::invalid_argument (no store, no such campaign) or
  // std::runtime_error (no database, a damaged one).
  ReportSource(const std::filesystem::path& store_dir, const std::string& campaign);

  const std::filesystem::path& store_dir() const { return store_dir_; }
  const std::string& campaign() const { return campaign_; }
  std::int64_t campaign_id() const { return campaign_id_; }
  const std::vector<SceneInfo>& scenes() const { return scenes_; }  // active, by id
  const SceneInfo* scene(std::int64_t id) const;
  // Component names in recipe order (the index every table uses).
  const std::vector<std::string>& components() const { return components_; }
  // Swept parameter paths in recipe order ("placement.phi0").
  const std::vector<std::string>& swept_paths() const { return swept_paths_; }

  // Runs one read-only statement; its columns and rows, as `ppipe query`.
  Table query(const std::string& sql);

  // The file `name` of the object a scene's stage uses, if that stage ran
  // for the scene and the object holds the file.
  std::optional<std::filesystem::path> artifact(std::int64_t scene_id, const std::string& stage,
                                                const std::string& name);
  // The key of that object ("" if none).
  std::string object_key(std::int64_t scene_id, const std::string& stage);

 private:
  std::filesystem::path store_dir_;
  std::unique_ptr<pipeline::SqliteConnection> connection_;
  std::string campaign_;
  std::int64_t campaign_id_ = 0;
  std::vector<SceneInfo> scenes_;
  std::vector<std::string> components_;
  std::vector<std::string> swept_paths_;
};

// `text` as an SQL string literal.
std::string sql_literal(const std::string& text);

}  // namespace ppipe::report
