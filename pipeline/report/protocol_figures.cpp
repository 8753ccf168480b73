#include "pipeline/report/protocol_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

pipeline::SqlValue field_value(const std::string& text) {
  if (text.empty()) return nullptr;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end && *end == '\0') return value;
  return text;
}

struct Quantity {
  std::string column;  // protocol_table's column stem: "phi" gives phi_error, phi_low, phi_high
  std::string stem;    // the figure's name part
  std::string axis;    // the y axis label
  std::string title;
};

double cell(const Table& table, const std::vector<pipeline::SqlValue>& row,
            const std::string& column) {
  const int index = column_index(table, column);
  return index < 0 ? std::nan("") : number(row[static_cast<std::size_t>(index)]);
}

Figure scene_figure(const Table& protocols, const std::string& scene, const Quantity& q,
                    const std::string& source_name) {
  Figure f;
  f.name = "protocols-" + scene + "-" + q.stem;
  f.group = "Protocol benchmark: scene " + scene;
  f.title = q.title;
  f.thesis_figures = "none (the protocol benchmark, docs/performance.md)";
  f.artifact_source = fmt::format(
      "{} (tests/bench/protocol_table: columns compress_cpu_s + adhere_cpu_s, {}_error, "
      "{}_low, {}_high of scene {})",
      source_name, q.column, q.column, q.column, scene);

  std::vector<std::string> variants;
  std::vector<double> cost, error, half_width;
  const int variant_column = column_index(protocols, "variant");
  for (const auto& row : protocols.rows) {
    if (cli::value_text(row[static_cast<std::size_t>(column_index(protocols, "scene"))]) != scene) {
      continue;
    }
    const double cpu =
        cell(protocols, row, "compress_cpu_s") + cell(protocols, row, "adhere_cpu_s");
    const double e = cell(protocols, row, q.column + "_error");
    const double low = cell(protocols, row, q.column + "_low");
    const double high = cell(protocols, row, q.column + "_high");
    if (!std::isfinite(cpu) || !std::isfinite(e)) continue;
    variants.push_back(cli::value_text(row[static_cast<std::size_t>(variant_column)]));
    cost.push_back(cpu);
    error.push_back(std::abs(e));
    half_width.push_back(std::isfinite(low) && std::isfinite(high) ? 0.5 * (high - low) : 0.0);
  }
  if (variants.size() < 2) {
    f.missing_output = "compress, adhere";
    f.missing_reason = fmt::format(
        "scene {} has {} variant(s) with both a CPU time and an error against the reference in {}: "
        "run tools/bench/protocol_bench.sh further",
        scene, variants.size(), source_name);
    return f;
  }
  const std::vector<bool> front = pareto_front(cost, error);
  // Rows: the front first, by cost (so that `every` draws it as one line),
  // then the rest by cost.
  std::vector<std::size_t> order(variants.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (front[a] != front[b]) return static_cast<bool>(front[a]);
    return cost[a] < cost[b];
  });
  f.data.columns = {"variant", "cpu_seconds", "abs_error", "half_width", "on_front", "thesis"};
  std::size_t on_front = 0;
  for (const std::size_t k : order) {
    f.data.rows.push_back({variants[k], cost[k], error[k], half_width[k],
                           static_cast<std::int64_t>(front[k] ? 1 : 0),
                           static_cast<std::int64_t>(variants[k] == "thesis" ? 1 : 0)});
    if (front[k]) ++on_front;
  }
  f.shows = fmt::format("scene {}: {} protocol variants ({} on the Pareto front)", scene,
                        variants.size(), on_front);
  f.description = fmt::format(
      "Each point is a protocol variant: its CPU seconds for compress + adhere (mean per "
      "replicate, single-rank stages) against the absolute mean paired difference of {} from the "
      "converged reference, with the 95 % interval's half-width as the bar (cut at 0). The line "
      "joins the Pareto front (no variant is both cheaper and closer), whose variants are named; "
      "the ring marks the thesis protocol. The CSV names every point.",
      q.axis);
  f.width_px = 900;
  f.height_px = 600;
  // Bars from |error| - half-width (not below 0) to |error| + half-width;
  // names on the front, the thesis protocol and the reference only (the
  // others crowd where they share a compression: the CSV lists them all).
  f.plot = fmt::format(
      "set xlabel 'CPU seconds per replicate, compress + adhere'\n"
      "set ylabel {0}\nset key top right font ',10'\nset yrange [0:*]\n"
      "set offsets graph 0.05, graph 0.25, graph 0.12, 0\n"
      "plot DATA using {1}:{2}:({2} > {3} ? {2} - {3} : 0):({2} + {3}) with yerrorbars ls {5} "
      "title 'variant (95 % interval)', \\\n"
      "  DATA every ::0::{4} using {1}:{2} with lines ls {6} title 'Pareto front', \\\n"
      "  DATA using {1}:(column('thesis') > 0 ? {2} : NaN) with points pt 6 ps 3 lw 2 "
      "lc rgb '#D55E00' title 'thesis protocol', \\\n"
      // The front's names alternately above and below their points, which
      // often sit close together.
      "  DATA every 2::0::{4} using {1}:{2}:(stringcolumn('variant')) with labels left "
      "offset 0.7,0.7 font ',9' notitle, \\\n"
      "  DATA every 2::1::{4} using {1}:{2}:(stringcolumn('variant')) with labels left "
      "offset 0.7,-0.9 font ',9' notitle, \\\n"
      "  DATA using {1}:(column('thesis') > 0 && column('on_front') == 0 ? {2} : NaN):"
      "(stringcolumn('variant')) with labels left offset 0.7,0.7 font ',9' notitle\n",
      gp_string("|error in " + q.axis + "| against the converged reference"), col("cpu_seconds"),
      col("abs_error"), col("half_width"), on_front - 1, kStyleSimulation, kStyleMarker);
  return f;
}

}  // namespace

Table read_protocol_table(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw std::invalid_argument("cannot read " + csv.string());
  Table table;
  std::string line;
  if (!std::getline(in, line)) throw std::invalid_argument(csv.string() + ": empty");
  table.columns = split_fields(line);
  for (const char* needed : {"scene", "variant", "compress_cpu_s", "adhere_cpu_s"}) {
    if (std::find(table.columns.begin(), table.columns.end(), needed) == table.columns.end()) {
      throw std::invalid_argument(fmt::format(
          "{}:1: no column '{}' (is this the CSV of tests/bench/protocol_table?)", csv.string(),
          needed));
    }
  }
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const auto fields = split_fields(line);
    if (fields.size() != table.columns.size() || line.find('"') != std::string::npos) {
      throw std::invalid_argument(fmt::format("{}:{}: {} fields where the header has {}",
                                              csv.string(), number, fields.size(),
                                              table.columns.size()));
    }
    std::vector<pipeline::SqlValue> row;
    for (const auto& field : fields) row.push_back(field_value(field));
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<bool> pareto_front(const std::vector<double>& cost, const std::vector<double>& error) {
  std::vector<bool> front(cost.size(), true);
  for (std::size_t a = 0; a < cost.size(); ++a) {
    for (std::size_t b = 0; b < cost.size() && front[a]; ++b) {
      const bool no_worse = cost[b] <= cost[a] && error[b] <= error[a];
      const bool better = cost[b] < cost[a] || error[b] < error[a];
      if (b != a && no_worse && better) front[a] = false;
    }
  }
  return front;
}

std::vector<Figure> protocol_figures(const Table& protocols, const std::string& source_name) {
  const int scene_column = column_index(protocols, "scene");
  std::vector<std::string> scenes;
  for (const auto& row : protocols.rows) {
    const std::string scene = cli::value_text(row[static_cast<std::size_t>(scene_column)]);
    if (std::find(scenes.begin(), scenes.end(), scene) == scenes.end()) scenes.push_back(scene);
  }
  const std::vector<Quantity> quantities = {
      {"phi", "phi", "φ", "Run time against the error in the packing fraction"},
      {"Z_nr", "z-nr", "Z_{nr}", "Run time against the error in the non-rattler coordination"},
  };
  std::vector<Figure> figures;
  for (const auto& scene : scenes) {
    for (const auto& q : quantities) {
      figures.push_back(scene_figure(protocols, scene, q, source_name));
    }
  }
  return figures;
}

}  // namespace ppipe::report
