#include "pipeline/cli/table_printer.h"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "stages/csv_field.h"

namespace ppipe::cli {

std::string value_text(const pipeline::SqlValue& value) {
  if (std::holds_alternative<std::nullptr_t>(value)) return "";
  if (auto i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (auto d = std::get_if<double>(&value)) return fmt::format("{}", *d);
  return std::get<std::string>(value);
}

namespace {

using stages::csv_field;

// ordered_json: an object keeps its keys in insertion order, which is the
// SELECT's column order (nlohmann::json would sort them by name).
nlohmann::ordered_json json_value(const pipeline::SqlValue& value) {
  if (std::holds_alternative<std::nullptr_t>(value)) return nullptr;
  if (auto i = std::get_if<std::int64_t>(&value)) return *i;
  if (auto d = std::get_if<double>(&value)) return *d;
  return std::get<std::string>(value);
}

}  // namespace

void print_table(std::FILE* out, const ResultTable& table, TableFormat format) {
  if (format == TableFormat::Json) {
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (const auto& row : table.rows) {
      nlohmann::ordered_json object = nlohmann::ordered_json::object();
      for (std::size_t c = 0; c < table.columns.size(); ++c) {
        object[table.columns[c]] = json_value(row[c]);
      }
      rows.push_back(object);
    }
    std::fprintf(out, "%s\n", rows.dump(1).c_str());
    return;
  }
  if (format == TableFormat::Csv) {
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      std::fprintf(out, "%s%s", c ? "," : "", csv_field(table.columns[c]).c_str());
    }
    std::fprintf(out, "\n");
    for (const auto& row : table.rows) {
      for (std::size_t c = 0; c < row.size(); ++c) {
        std::fprintf(out, "%s%s", c ? "," : "", csv_field(value_text(row[c])).c_str());
      }
      std::fprintf(out, "\n");
    }
    return;
  }
  std::vector<std::size_t> width(table.columns.size());
  for (std::size_t c = 0; c < table.columns.size(); ++c) width[c] = table.columns[c].size();
  for (const auto& row : table.rows) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      width[c] = std::max(width[c], value_text(row[c]).size());
    }
  }
  auto print_row = [&](const std::vector<std::string>& cells, const std::vector<bool>& numeric) {
    std::string line;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      if (c) line += "  ";
      line += numeric[c] ? fmt::format("{:>{}}", cells[c], width[c])
                         : fmt::format("{:<{}}", cells[c], width[c]);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::fprintf(out, "%s\n", line.c_str());
  };
  print_row(table.columns, std::vector<bool>(table.columns.size(), false));
  std::vector<std::string> rule;
  for (std::size_t w : width) rule.push_back(std::string(w, '-'));
  print_row(rule, std::vector<bool>(width.size(), false));
  for (const auto& row : table.rows) {
    std::vector<std::string> cells;
    std::vector<bool> numeric;
    for (const auto& v : row) {
      cells.push_back(value_text(v));
      numeric.push_back(!std::holds_alternative<std::string>(v));
    }
    print_row(cells, numeric);
  }
  std::fprintf(out, "(%zu row%s)\n", table.rows.size(), table.rows.size() == 1 ? "" : "s");
}

}  // namespace ppipe::cli
