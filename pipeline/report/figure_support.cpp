#include "pipeline/report/figure_support.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "pipeline/report/plot_style.h"
#include "store/hdf5_artifact.h"

namespace ppipe::report {

Table numeric_table(const std::vector<std::string>& names,
                    const std::vector<std::vector<double>>& columns) {
  Table table;
  table.columns = names;
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<pipeline::SqlValue> row;
    for (const auto& column : columns) {
      const double v = column.at(r);
      if (std::isfinite(v)) row.emplace_back(v);
      else row.emplace_back(nullptr);
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::string scene_group(const SceneInfo& scene) {
  return fmt::format("Scene {}: {}", scene.id, scene.label);
}

std::string scene_shows(const SceneInfo& scene) {
  return fmt::format("scene {} ({})", scene.id, scene.label);
}

std::string col(const std::string& name) { return "(column(" + gp_string(name) + "))"; }

std::string per_component_clauses(const std::vector<std::string>& components, const std::string& x,
                                  const std::string& y, const std::string& style,
                                  const std::string& component_column) {
  std::string clauses;
  for (std::size_t k = 0; k < components.size(); ++k) {
    clauses += fmt::format("{}DATA using ({}):({} == {} ? ({}) : NaN) with {} lt {} title {} noenhanced",
                           k ? ", \\\n  " : "", x, col(component_column), k, y, style, k + 1,
                           gp_string(components[k]));
  }
  return clauses;
}

std::string component_tics(const std::vector<std::string>& components) {
  std::string tics = "(";
  for (std::size_t k = 0; k < components.size(); ++k) {
    tics += fmt::format("{}{} {}", k ? ", " : "", gp_string(components[k]), k);
  }
  return tics + ")";
}

std::string log_tics(double low, double high) {
  std::string tics;
  if (!(low > 0) || !(high >= low)) return "autofreq";
  for (int e = static_cast<int>(std::floor(std::log10(low))); e <= static_cast<int>(std::ceil(std::log10(high))); ++e) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, e);
      if (v < low / 1.5 || v > high * 1.5) continue;
      tics += fmt::format("{}{:g}", tics.empty() ? "" : ", ", v);
    }
  }
  return tics.empty() ? "autofreq" : "(" + tics + ")";
}

std::string swept_log_axis(const Table& table, const std::string& column) {
  const int c = column_index(table, column);
  std::set<double> values;
  for (const auto& row : table.rows) {
    const double v = number(row[c]);
    if (std::isfinite(v) && v > 0) values.insert(v);
  }
  if (values.empty()) return "";
  std::string tics;
  for (const double v : values) tics += fmt::format("{}{:g}", tics.empty() ? "" : ", ", v);
  return fmt::format("set xrange [{:g}:{:g}]\nset format x '%g'\nset xtics ({})\nset mxtics default\n",
                     *values.begin() / 1.25, *values.rbegin() * 1.25, tics);
}

int column_index(const Table& table, const std::string& column) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (table.columns[c] == column) return static_cast<int>(c);
  }
  throw std::logic_error("no column " + column);
}

double number(const pipeline::SqlValue& value) {
  if (auto i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  if (auto d = std::get_if<double>(&value)) return *d;
  return std::numeric_limits<double>::quiet_NaN();
}

double column_max(const Table& table, const std::string& column) {
  const int c = column_index(table, column);
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : table.rows) {
    const double v = number(row[c]);
    if (std::isfinite(v) && !(v <= best)) best = v;
  }
  return best;
}

double column_min_positive(const Table& table, const std::string& column) {
  const int c = column_index(table, column);
  double best = std::numeric_limits<double>::quiet_NaN();
  for (const auto& row : table.rows) {
    const double v = number(row[c]);
    if (std::isfinite(v) && v > 0 && !(v >= best)) best = v;
  }
  return best;
}

std::string run_artifact_text(ReportSource& source, std::int64_t scene, const std::string& stage,
                              const std::string& datasets) {
  return fmt::format("objects/{0:.2}/{0}/run.h5 ({1}; the object of stage {2}: SELECT key FROM "
                     "scene_stages WHERE scene_id = {3} AND stage = '{2}')",
                     source.object_key(scene, stage), datasets, stage, scene);
}

Table run_time_series(const std::filesystem::path& run_file,
                      const std::vector<std::string>& columns) {
  const store::Hdf5Reader reader(run_file);
  std::vector<std::vector<double>> values;
  for (const auto& c : columns) values.push_back(reader.read_doubles("timeseries/" + c));
  return numeric_table(columns, values);
}

}  // namespace ppipe::report
