// For any sweep: each bulk result's ensemble mean over the replicates with
// its t interval (table ensemble_stats) against each swept parameter; the
// other swept parameters, if any, make one curve each.
#include <fmt/format.h>

#include <cmath>
#include <map>
#include <set>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

// The quantities drawn, in this order when present: the packing's headline
// numbers, then the LMPM's estimate. Every other one is in the table.
const std::vector<std::pair<std::string, std::string>> kQuantities = {
    {"packing", "phi"},           {"packing", "Z"},
    {"packing", "Z_nr"},          {"packing", "rattler_fraction"},
    {"lmpm", "phi_lmpm_components"}, {"lmpm", "phi_lmpm_bins"}};

std::string axis_label(const std::string& source, const std::string& quantity) {
  if (quantity == "phi") return "packing fraction φ";
  if (quantity == "phi_lmpm_components") return "φ_{LMPM}, component means";
  if (quantity == "phi_lmpm_bins") return "φ_{LMPM}, size bins";
  if (quantity == "Z") return "coordination number Z";
  if (quantity == "Z_nr") return "non-rattler coordination Z_{nr}";
  if (quantity == "rattler_fraction") return "rattler fraction";
  return source + " " + quantity;
}

// The other swept values of a series, {"placement.phi0":0.05} ->
// "placement.phi0 = 0.05"; "mean" when nothing else is swept.
std::string series_title(const std::string& other_json) {
  const auto other = nlohmann::json::parse(other_json, nullptr, false);
  if (!other.is_object() || other.empty()) return "mean";
  std::string title;
  for (const auto& [path, value] : other.items()) {
    title += (title.empty() ? "" : ", ") + path + " = " +
             (value.is_string() ? value.get<std::string>() : value.dump());
  }
  return title;
}

Figure sweep_figure(ReportSource& source, const std::string& path) {
  Figure f;
  const std::string column = "swept_value";
  f.name = "campaign-sweep-" + std::string(path);
  for (char& c : f.name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '-';
  }
  f.group = "Campaign " + source.campaign();
  f.title = "Ensemble means against " + path;
  f.thesis_figures = "Sec. 4.2 (the thesis's sweeps)";
  std::string pairs;
  for (const auto& [s, q] : kQuantities) {
    pairs += fmt::format("{}({}, {})", pairs.empty() ? "" : ", ", sql_literal(s), sql_literal(q));
  }
  const std::string json_path = sql_literal("$.\"" + path + "\"");
  f.sql = fmt::format(
      "SELECT json_extract(point, {0}) AS {1}, dense_rank() OVER (ORDER BY json_extract(point, {0})) "
      "AS value_index, dense_rank() OVER (ORDER BY json_remove(point, {0})) "
      "AS series, json_remove(point, {0}) AS other_swept, source, quantity, replicates, excluded, "
      "mean, mean_ci_low, mean_ci_high, std FROM ensemble_stats WHERE campaign_id = {2} AND "
      "component IS NULL AND (source, quantity) IN (VALUES {3}) ORDER BY source, quantity, series, {1}",
      json_path, column, source.campaign_id(), pairs);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) return not_computed(f.name, f.group, f.title, f.thesis_figures, "ensemble");
  // Which quantities and series are present.
  const int source_c = column_index(f.data, "source"), quantity_c = column_index(f.data, "quantity");
  const int series_c = column_index(f.data, "series"), other_c = column_index(f.data, "other_swept");
  std::vector<std::pair<std::string, std::string>> present;
  for (const auto& q : kQuantities) {
    for (const auto& row : f.data.rows) {
      if (cli::value_text(row[source_c]) == q.first && cli::value_text(row[quantity_c]) == q.second) {
        present.push_back(q);
        break;
      }
    }
  }
  std::map<std::int64_t, std::string> series;
  for (const auto& row : f.data.rows) {
    series[static_cast<std::int64_t>(number(row[series_c]))] = cli::value_text(row[other_c]);
  }
  std::int64_t replicates_min = -1, replicates_max = 0;
  for (const auto& row : f.data.rows) {
    const auto n = static_cast<std::int64_t>(number(row[column_index(f.data, "replicates")]));
    replicates_min = replicates_min < 0 ? n : std::min(replicates_min, n);
    replicates_max = std::max(replicates_max, n);
  }
  f.shows = fmt::format("every sweep point of campaign {}, {} replicates each", source.campaign(),
                        replicates_min == replicates_max
                            ? std::to_string(replicates_max)
                            : fmt::format("{}-{}", replicates_min, replicates_max));
  f.description =
      "Mean over the replicates of each sweep point, with the 95 % t interval of the mean as "
      "error bars" +
      std::string(series.size() > 1 ? "; one curve per value of the other swept parameters." : ".");
  const std::size_t panels = present.size();
  const std::size_t columns = panels > 1 ? 2 : 1;
  const std::size_t rows = (panels + columns - 1) / columns;
  f.width_px = columns == 1 ? 800 : 1100;
  f.height_px = 60 + 360 * static_cast<int>(rows);
  const bool log_x = path == "sampling.target_n";
  // A swept text (a protocol's name, say) is drawn at its rank, labelled.
  const int value_c = column_index(f.data, column), index_c = column_index(f.data, "value_index");
  bool numeric = true;
  std::map<std::int64_t, std::string> value_labels;
  for (const auto& row : f.data.rows) {
    if (std::holds_alternative<std::string>(row[value_c])) numeric = false;
    value_labels[static_cast<std::int64_t>(number(row[index_c]))] = cli::value_text(row[value_c]);
  }
  std::string text_axis;
  if (!numeric) {
    std::string tics;
    for (const auto& [index, label] : value_labels) {
      tics += fmt::format("{}{} {}", tics.empty() ? "" : ", ", gp_string(label), index);
    }
    text_axis = fmt::format("set xtics ({}) noenhanced\nset xrange [0.5:{}.5]\n", tics, value_labels.size());
  }
  const std::string x = numeric ? col(column) : col("value_index");
  double x_low = NAN;
  for (const auto& row : f.data.rows) {
    const double v = number(row[value_c]);
    if (std::isfinite(v) && !(v >= x_low)) x_low = v;
  }
  const double x_span = numeric ? column_max(f.data, column) - x_low : 0.0;
  std::string plot = fmt::format("set multiplot layout {},{}\nset xlabel {} noenhanced\n{}set key top right\n"
                                 "set offsets graph 0.08, graph 0.08, graph 0.05, graph 0.05\nunset colorbox\n",
                                 rows, columns, gp_string(path + (log_x ? " (particles)" : "")),
                                 log_x && numeric ? "set logscale x\n" + swept_log_axis(f.data, column) : text_axis);
  // One legend, above the first panel: inside a panel it would cover the
  // error bars, and the curves are the same in every panel.
  plot += series.size() <= 1 ? "unset key\n" : "set key outside top center horizontal\n";
  for (const auto& [s, q] : present) {
    plot += fmt::format("set ylabel {}\nplot ", gp_string(axis_label(s, q)));
    std::size_t i = 0;
    for (const auto& [index, other] : series) {
      const std::string only = fmt::format("strcol('source') eq {} && strcol('quantity') eq {} && {} == {}",
                                           gp_string(s), gp_string(q), col("series"), index);
      // At a text axis's ranks the series stand a little apart, so that
      // their error bars do not hide each other.
      const double shift = static_cast<double>(i) - 0.5 * (series.size() - 1);
      const std::string series_x =
          !numeric ? fmt::format("({} + {:.3f})", x, 0.06 * shift)
          : log_x  ? fmt::format("({} * {:.4f})", x, std::pow(1.03, shift))
                   : fmt::format("({} + {:.6g})", x, 0.012 * x_span * shift);
      // Every column filtered: autoscaling counts the error bars too.
      const std::string style =
          series.size() == 1 ? fmt::format("ls {}", kStyleSimulation)
                             : fmt::format("lc palette frac {:.3f} pt {} lw 1.5",
                                           0.85 * i / (series.size() - 1), 4 + 2 * (i % 6));
      plot += fmt::format(
          "{0}DATA using {1}:({2} ? {3} : NaN):({2} ? {4} : NaN):({2} ? {5} : NaN) with yerrorlines "
          "{6} title {7} noenhanced",
          i ? ", \\\n  " : "", series_x, only, col("mean"), col("mean_ci_low"),
          col("mean_ci_high"), style, gp_string(series_title(other)));
      ++i;
    }
    plot += "\nunset key\n";
  }
  f.plot = plot + "unset multiplot\n";
  return f;
}

}  // namespace

std::vector<Figure> sweep_figures(ReportSource& source) {
  std::vector<Figure> figures;
  for (const auto& path : source.swept_paths()) figures.push_back(sweep_figure(source, path));
  return figures;
}

}  // namespace ppipe::report
