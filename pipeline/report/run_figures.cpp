// Figures from the run.h5 of the LAMMPS stages (stages/lammps/run_artifact.h):
// the time series written at every check and the final contact list.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"
#include "store/hdf5_artifact.h"

namespace fs = std::filesystem;

namespace ppipe::report {

namespace {

constexpr const char* kRunFile = "run.h5";

std::string artifact_text(ReportSource& source, std::int64_t scene, const std::string& stage,
                          const std::string& datasets) {
  return run_artifact_text(source, scene, stage, datasets);
}

Table time_series(const fs::path& file, const std::vector<std::string>& columns) {
  return run_time_series(file, columns);
}

// Fig. 4.2: phi, Z and Z_nr against step, Z = 6 marked.
Figure compression_coordination(ReportSource& source, const SceneInfo& scene, const fs::path& run) {
  Figure f;
  f.name = fmt::format("scene-{}-compression-phi-z", scene.id);
  f.group = scene_group(scene);
  f.title = "Packing fraction and coordination during compression";
  f.thesis_figures = "Fig. 4.2";
  f.description =
      "Packing fraction phi (left axis), mean coordination number Z = 2M/N and non-rattler "
      "coordination number Z_nr (right axis) at every check of the compression; the dashed "
      "grey line is the isostatic Z = 6.";
  f.shows = scene_shows(scene);
  f.artifact_source = artifact_text(source, scene.id, "compress",
                                    "timeseries/step, packing_fraction, mean_coordination, "
                                    "nonrattler_coordination");
  f.data = time_series(run, {"step", "packing_fraction", "mean_coordination",
                             "nonrattler_coordination"});
  // Room above the largest coordination number and above Z = 6, so that the
  // isostatic line is never hidden in the frame.
  const double z_top = std::max(6.0, column_max(f.data, "nonrattler_coordination"));
  f.plot = fmt::format(
      "set xlabel 'step (10^3 steps)'\n"
      "set ylabel 'packing fraction φ'\n"
      "set y2label 'coordination number'\n"
      "set ytics nomirror\nset y2tics\nset y2range [0:{4:.3g}]\nset yrange [0:*]\n"
      "set key bottom right\n"
      "plot DATA using ({0}/1e3):{1} with lines ls 101 title 'φ (left axis)', \\\n"
      "  DATA using ({0}/1e3):{2} axes x1y2 with lines ls 103 title 'Z_{{nr}} (right axis)', \\\n"
      "  DATA using ({0}/1e3):{3} axes x1y2 with lines ls 102 title 'Z (right axis)', \\\n"
      "  6 axes x1y2 with lines ls 104 title 'Z = 6 (isostatic)'\n",
      col("step"), col("packing_fraction"), col("nonrattler_coordination"),
      col("mean_coordination"), std::ceil(z_top * 1.1));
  return f;
}

// Figs. 4.3 and A.5: C and PR against step on a log scale, with tolerances.
Figure compression_exit_criteria(ReportSource& source, const SceneInfo& scene, const fs::path& run) {
  Figure f;
  f.name = fmt::format("scene-{}-compression-exit-criteria", scene.id);
  f.group = scene_group(scene);
  f.title = "Exit criteria during compression";
  f.thesis_figures = "Figs. 4.3 and A.5";
  f.description =
      "Cundall parameter C (Eq. 3.2) and kinetic pressure ratio PR (Eq. 3.3) at every check, "
      "log scale; the horizontal lines are their tolerances (the run may end once both are below).";
  f.shows = scene_shows(scene);
  f.artifact_source = artifact_text(source, scene.id, "compress", "timeseries/step, cundall, pressure_ratio");
  f.data = time_series(run, {"step", "cundall", "pressure_ratio"});
  f.reference_sql = fmt::format(
      "SELECT criterion, value, tolerance, satisfied, ended_stage FROM compress_exit_criteria "
      "WHERE scene_id = {} ORDER BY criterion",
      scene.id);
  const Table criteria = source.query(f.reference_sql);
  std::string references;
  for (const auto& row : criteria.rows) {
    const std::string criterion = cli::value_text(row[0]);
    const double tolerance = number(row[2]);
    if (!std::isfinite(tolerance)) continue;
    if (criterion == "cundall") {
      references += fmt::format(", \\\n  {} with lines ls 105 dt (3,3) lw 1.5 title 'C tolerance {:g}'",
                                tolerance, tolerance);
    } else if (criterion == "pressure_ratio") {
      references += fmt::format(", \\\n  {} with lines ls 106 dt (3,3) lw 1.5 title 'PR tolerance {:g}'",
                                tolerance, tolerance);
    }
  }
  f.plot = fmt::format(
      "set xlabel 'step (10^3 steps)'\n"
      "set ylabel 'criterion value'\n"
      "set logscale y\nset format y '10^{{%L}}'\n"
      "set key top right\n"
      "plot DATA using ({0}/1e3):({1} > 0 ? {1} : NaN) with linespoints ls 105 title 'Cundall parameter C', \\\n"
      "  DATA using ({0}/1e3):({2} > 0 ? {2} : NaN) with linespoints ls 106 title 'pressure ratio PR'{3}\n",
      col("step"), col("cundall"), col("pressure_ratio"), references);
  return f;
}

// Fig. 4.6: Z and the change in the non-rattler fraction during adhesion,
// log step scale (the shares of every contact number: adhesion_figures.cpp,
// Fig. 4.5).
Figure adhesion_development(ReportSource& source, const SceneInfo& scene, const fs::path& run) {
  Figure f;
  f.name = fmt::format("scene-{}-adhesion-contacts", scene.id);
  f.group = scene_group(scene);
  f.title = "Coordination and non-rattlers during adhesion";
  f.thesis_figures = "Fig. 4.6";
  f.shows = scene_shows(scene);
  f.artifact_source = artifact_text(source, scene.id, "adhere",
                                    "timeseries/step, mean_coordination, rattler_fraction");
  const Table series = time_series(run, {"step", "mean_coordination", "rattler_fraction"});
  // The non-rattler fraction (at least 4 contacts) and its change from the
  // check before: what the exit criterion rattler_fraction_change follows
  // (it compares checks change_window steps apart).
  std::vector<double> step, z, nonrattler, change;
  for (const auto& row : series.rows) {
    step.push_back(number(row[0]));
    z.push_back(number(row[1]));
    nonrattler.push_back(1.0 - number(row[2]));
    change.push_back(nonrattler.size() > 1
                         ? std::abs(nonrattler.back() - nonrattler[nonrattler.size() - 2])
                         : std::nan(""));
  }
  f.data = numeric_table({"step", "mean_coordination", "nonrattler_fraction", "nonrattler_change"},
                         {step, z, nonrattler, change});
  f.reference_sql = fmt::format(
      "SELECT tolerance FROM adhere_exit_criteria WHERE scene_id = {} AND criterion = "
      "'rattler_fraction_change'",
      scene.id);
  const Table tolerance = source.query(f.reference_sql);
  const double limit = tolerance.rows.empty() ? std::nan("") : number(tolerance.rows[0][0]);
  f.description =
      "During the adhesion stage, from the state the compression left (step 0) on: the mean "
      "coordination number Z and the share of non-rattlers N_{Z>=4}/N (left), and the change "
      "of that share from the check before, log scale (right; a check without change is marked at the bottom), with "
      "the tolerance of the exit criterion rattler_fraction_change (which compares checks "
      "adhesion.change_window steps apart). Step + 1 on a log scale, so that step 0 is drawn.";
  f.width_px = 1100;
  f.height_px = 480;
  // The log axis reaches below the tolerance and the smallest change drawn,
  // so that the tolerance line is never on the frame.
  double floor = std::isfinite(limit) && limit > 0 ? limit : 1.0;
  for (double c : change) {
    if (c > 0) floor = std::min(floor, c);
  }
  const std::string tolerance_line =
      std::isfinite(limit) && limit > 0
          ? fmt::format(", \\\n  {0} with lines ls 114 title 'tolerance {0:g}'", limit)
          : std::string();
  f.plot = fmt::format(
      "set multiplot layout 1,2\n"
      "set logscale x\nset autoscale xfix\nset xlabel 'step + 1 (log scale)'\nset format x '10^{{%L}}'\n"
      "set ylabel 'mean coordination number Z'\nset y2label 'share of non-rattlers N_{{Z≥4}}/N'\n"
      "set ytics nomirror\nset y2tics\nset y2range [0:1]\nset key bottom right\n"
      "plot DATA using ({0} + 1):{1} with linespoints ls 102 title 'Z (left axis)', \\\n"
      "  DATA using ({0} + 1):{2} axes x1y2 with linespoints ls 117 title 'N_{{Z≥4}}/N (right axis)'\n"
      "unset y2tics\nunset y2label\nset ytics mirror\n"
      "set ylabel 'change of N_{{Z≥4}}/N from the check before'\nset logscale y\n"
      "set format y '10^{{%L}}'\nset yrange [{5:g}:*]\nset key top right\n"
      "plot DATA using ({0} + 1):({3} > 0 ? {3} : NaN) with linespoints ls 116 "
      "title '|Δ N_{{Z≥4}}/N|', \\\n"
      "  DATA using ({0} + 1):({3} == 0 ? {6:g} : NaN) with points lc rgb '#D55E00' pt 11 ps 1.2 "
      "title 'no change (at the bottom)'{4}\n"
      "unset multiplot\n",
      col("step"), col("mean_coordination"), col("nonrattler_fraction"), col("nonrattler_change"),
      tolerance_line, floor / 5, floor / 3.5);
  return f;
}

// Fig. A.3 (A.4 after adhesion), left: histogram of the relative overlaps
// delta / min(r_i, r_j) of the final contacts, on log-spaced bins, with
// the largest marked.
Figure relative_overlaps(ReportSource& source, const SceneInfo& scene, const std::string& stage,
                         const fs::path& run) {
  const store::Hdf5Reader reader(run);
  const auto overlap = reader.read_doubles("contacts/overlap");
  const auto pairs = reader.read_ints("contacts/pairs");
  const auto diameters = reader.read_doubles("particles/diameters");
  std::vector<double> relative;
  for (std::size_t m = 0; m < overlap.size(); ++m) {
    const double smaller_radius = 0.5 * std::min(diameters.at(pairs.at(2 * m)), diameters.at(pairs.at(2 * m + 1)));
    if (overlap[m] > 0 && smaller_radius > 0) relative.push_back(overlap[m] / smaller_radius);
  }
  Figure f;
  f.name = fmt::format("scene-{}-relative-overlaps", scene.id);
  f.group = scene_group(scene);
  f.title = "Relative overlaps of the final contacts (" + stage + ")";
  f.thesis_figures = stage == "adhere" ? "Fig. A.4 (left)" : "Fig. A.3 (left)";
  f.shows = scene_shows(scene);
  f.artifact_source = artifact_text(source, scene.id, stage,
                                    "contacts/overlap, contacts/pairs, particles/diameters");
  if (relative.empty()) {
    f.missing_output = stage;
    f.missing_reason = "the packing of stage " + stage + " has no overlapping contact";
    return f;
  }
  const double lo = *std::min_element(relative.begin(), relative.end());
  const double hi = *std::max_element(relative.begin(), relative.end());
  const int bins = 30;
  const double log_lo = std::floor(std::log10(lo) * 4) / 4;
  const double log_hi = std::max(std::ceil(std::log10(hi) * 4) / 4, log_lo + 0.25);
  std::vector<double> lower(bins), upper(bins), count(bins, 0.0), fraction(bins);
  for (int b = 0; b < bins; ++b) {
    lower[b] = std::pow(10.0, log_lo + (log_hi - log_lo) * b / bins);
    upper[b] = std::pow(10.0, log_lo + (log_hi - log_lo) * (b + 1) / bins);
  }
  for (double r : relative) {
    int b = static_cast<int>((std::log10(r) - log_lo) / (log_hi - log_lo) * bins);
    count[std::clamp(b, 0, bins - 1)] += 1;
  }
  for (int b = 0; b < bins; ++b) fraction[b] = count[b] / relative.size();
  f.data = numeric_table({"lower", "upper", "contacts", "fraction"}, {lower, upper, count, fraction});
  f.description = fmt::format(
      "Share of the {} contacts at the end of stage {} by relative overlap delta / min(r_i, r_j) "
      "(overlap over the smaller radius), on log-spaced bins; the dashed line marks the largest, "
      "{:.3g} (the stage requires it below its max_relative_overlap).",
      relative.size(), stage, hi);
  // boxxyerror: x:y:xlow:xhigh:ylow:yhigh, a bar from 0 to its height.
  f.plot = fmt::format(
      "set logscale x\nset format x '10^{{%L}}'\n"
      "set xlabel 'relative overlap δ / min(r_i, r_j)'\n"
      "set ylabel 'share of contacts'\nset yrange [0:*]\n"
      "set style fill solid 0.5 border lc rgb '#0072B2'\nset key top left\n"
      "set arrow 1 from {0},graph 0 to {0},graph 1 nohead ls 114\n"
      "plot DATA using (sqrt({1}*{2})):{3}:{1}:{2}:(0):{3} with boxxyerror lc rgb '#0072B2' "
      "title 'contacts', \\\n"
      "  NaN with lines ls 114 title sprintf('largest: %.3g', {0})\n",
      hi, col("lower"), col("upper"), col("fraction"));
  return f;
}

// Fig. A.3 (A.4 after adhesion), right: each particle's largest relative
// overlap delta / r_i over its contacts against its radius r_i (Appendix
// A.3 divides by the particle's own radius), log-log.
Figure overlap_against_radius(ReportSource& source, const SceneInfo& scene, const std::string& stage,
                              const fs::path& run) {
  const store::Hdf5Reader reader(run);
  const auto overlap = reader.read_doubles("contacts/overlap");
  const auto pairs = reader.read_ints("contacts/pairs");
  const auto diameters = reader.read_doubles("particles/diameters");
  std::vector<double> largest(diameters.size(), 0.0);
  for (std::size_t m = 0; m < overlap.size(); ++m) {
    for (const int i : {pairs.at(2 * m), pairs.at(2 * m + 1)}) {
      const double radius = 0.5 * diameters.at(i);
      if (radius > 0) largest[i] = std::max(largest[i], overlap[m] / radius);
    }
  }
  // The components are in the particles.h5 beside run.h5, in the same order.
  const store::Hdf5Reader particles(run.parent_path() / "particles.h5");
  const auto components = particles.read_ints("particles/components");
  std::vector<double> particle, component, radius, relative;
  for (std::size_t i = 0; i < diameters.size(); ++i) {
    if (largest[i] <= 0) continue;  // no overlapping contact
    particle.push_back(static_cast<double>(i));
    component.push_back(i < components.size() ? components[i] : -1);
    radius.push_back(0.5 * diameters[i]);
    relative.push_back(largest[i]);
  }
  Figure f;
  f.name = fmt::format("scene-{}-relative-overlap-radius", scene.id);
  f.group = scene_group(scene);
  f.title = "Largest relative overlap of each particle against its radius (" + stage + ")";
  f.thesis_figures = stage == "adhere" ? "Fig. A.4 (right)" : "Fig. A.3 (right)";
  f.shows = scene_shows(scene);
  f.artifact_source = artifact_text(source, scene.id, stage,
                                    "contacts/overlap, contacts/pairs, particles/diameters; "
                                    "particles/components of particles.h5 beside it");
  if (relative.empty()) {
    f.missing_output = stage;
    f.missing_reason = "the packing of stage " + stage + " has no overlapping contact";
    return f;
  }
  f.data = numeric_table({"particle", "component", "radius", "relative_overlap"},
                         {particle, component, radius, relative});
  f.description = fmt::format(
      "For each of the {} particles with an overlapping contact at the end of stage {}: the "
      "largest delta / r_i over its contacts, against r_i (in smallest diameters d_min), log-log.",
      relative.size(), stage);
  f.plot = fmt::format("set logscale xy\nset format '%g'\nset xtics {}\nset ytics {}\n",
                       log_tics(column_min_positive(f.data, "radius"), column_max(f.data, "radius")),
                       log_tics(column_min_positive(f.data, "relative_overlap"),
                                column_max(f.data, "relative_overlap"))) +
           "set xlabel 'particle radius r_i (d_{min})'\n"
           "set ylabel 'largest relative overlap δ / r_i'\n" + std::string(kComponentKey) +
           "set autoscale fix\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\nplot " +
           per_component_clauses(source.components(), col("radius"), col("relative_overlap"),
                                 "points ps 0.7") +
           "\n";
  return f;
}

}  // namespace

std::vector<Figure> run_figures(ReportSource& source, const SceneInfo& scene) {
  std::vector<Figure> figures;
  const std::string group = scene_group(scene);
  const auto compress = source.artifact(scene.id, "compress", kRunFile);
  if (compress) {
    figures.push_back(compression_coordination(source, scene, *compress));
    figures.push_back(compression_exit_criteria(source, scene, *compress));
  } else {
    figures.push_back(not_computed(fmt::format("scene-{}-compression-phi-z", scene.id), group,
                                   "Packing fraction and coordination during compression",
                                   "Fig. 4.2", "compress"));
    figures.push_back(not_computed(fmt::format("scene-{}-compression-exit-criteria", scene.id), group,
                                   "Exit criteria during compression", "Figs. 4.3 and A.5",
                                   "compress"));
  }
  const auto adhere = source.artifact(scene.id, "adhere", kRunFile);
  if (adhere) {
    figures.push_back(adhesion_development(source, scene, *adhere));
  } else {
    figures.push_back(not_computed(fmt::format("scene-{}-adhesion-contacts", scene.id), group,
                                   "Coordination and non-rattlers during adhesion", "Fig. 4.6",
                                   "adhere"));
  }
  if (adhere || compress) {
    figures.push_back(relative_overlaps(source, scene, adhere ? "adhere" : "compress",
                                        adhere ? *adhere : *compress));
    figures.push_back(overlap_against_radius(source, scene, adhere ? "adhere" : "compress",
                                             adhere ? *adhere : *compress));
  } else {
    figures.push_back(not_computed(fmt::format("scene-{}-relative-overlaps", scene.id), group,
                                   "Relative overlaps of the final contacts", "Fig. A.3 (left)",
                                   "compress"));
    figures.push_back(not_computed(fmt::format("scene-{}-relative-overlap-radius", scene.id), group,
                                   "Largest relative overlap of each particle against its radius",
                                   "Fig. A.3 (right)", "compress"));
  }
  return figures;
}

}  // namespace ppipe::report
