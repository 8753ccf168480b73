// The structure of one packing: the local packing fraction (stage
// local_packing) and the content uniformity of each component (stage
// uniformity), Figs. 4.16-4.17 and C.1-C.9.
#include <fmt/format.h>

#include <cmath>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

Figure local_packing_histogram(ReportSource& source, const SceneInfo& scene) {
  Figure f;
  f.name = fmt::format("scene-{}-local-packing", scene.id);
  f.group = scene_group(scene);
  f.title = "Local packing fraction";
  f.thesis_figures = "Sec. 3.3 (no figure in the thesis)";
  f.shows = scene_shows(scene);
  f.sql = fmt::format(
      "SELECT component, name, bin, lower, upper, particles, fraction FROM "
      "local_packing_histogram WHERE scene_id = {} ORDER BY component, bin",
      scene.id);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "local_packing");
  }
  f.description =
      "Share of the particles (all, and of each component) by local packing fraction "
      "phi_i = V_particle / V_cell of their radical Voronoi cell; the last bin holds phi_i >= 1.";
  f.plot = fmt::format(
               "set xlabel 'local packing fraction φ_i = V_p / V_{{cell}}'\n"
               "set ylabel 'share of particles'\nset yrange [0:*]\nset xrange [0:1.05]\n"
               "{3}"
               "plot DATA using {0}:({1} == -1 ? {2} : NaN) with steps lc rgb '#000000' lw 2.5 "
               "title 'all', \\\n  ",
               col("lower"), col("component"), col("fraction"), kComponentKey) +
           per_component_clauses(source.components(), col("lower"), col("fraction"), "steps") +
           "\n";
  return f;
}

// How the content-uniformity panels read their table: the ratios to the
// bulk concentration as gnuplot expressions (a scene's rows hold the
// concentrations, a group's the replicates' mean ratios), and, for a group,
// the range of the shells' COV over its replicates.
struct UniformityColumns {
  std::string mean_over_bulk;
  std::string p10_over_bulk;
  std::string p90_over_bulk;
  bool cov_range = false;  // columns cov_min, cov_max
  std::string mean_title = "mean";
};

// Figs. 4.16-4.17 (and C.1-C.9): for each component, left: the mean and
// the 10th and 90th percentiles of the local concentration over the bulk
// concentration against the sampling radius; right: the COV of the
// concentric shells with Stange's (Eq. 2.26) and Hilden's (Eq. 2.29)
// estimates, the value at r = L (the largest radius) marked. Beside the
// concentration's COV (the thesis's curve) the volume fraction's: Stange
// describes the fraction at fixed phi, Hilden the concentration
// (docs/content-uniformity.md, "Which measured COV each model predicts").
void draw_uniformity(Figure& f, const std::vector<std::string>& names, const UniformityColumns& c) {
  const int radius = column_index(f.data, "radius");
  const int component = column_index(f.data, "component");
  const int cov = column_index(f.data, "cov");
  const int stange = column_index(f.data, "stange_cov");
  f.width_px = 1100;
  f.height_px = 70 + 330 * static_cast<int>(names.size());
  std::string plot = fmt::format("set multiplot layout {},2\nset key top right font ',10'\nset autoscale xfix\n", names.size());
  for (std::size_t k = 0; k < names.size(); ++k) {
    double L = NAN, cov_L = NAN, stange_L = NAN;
    for (const auto& row : f.data.rows) {
      if (number(row[component]) != static_cast<double>(k)) continue;
      if (!(number(row[radius]) <= L)) {
        L = number(row[radius]);
        cov_L = number(row[cov]);
        stange_L = number(row[stange]);
      }
    }
    const std::string only = fmt::format("{} == {}", col("component"), k);
    plot += fmt::format(
        // Room above the curves for the legend, which would cover them.
        "unset arrow\nunset logscale y\nset format y '%g'\nset yrange [*:*]\n"
        "set offsets 0, 0, graph 0.3, 0\n"
        "set title {0}\nset xlabel 'sampling radius r (d_{{min}})'\n"
        "set ylabel 'concentration / bulk'\n"
        "plot DATA using {1}:({2} ? {3} : NaN) with lines ls 101 title {6}, \\\n"
        "  DATA using {1}:({2} ? {4} : NaN) with lines ls 103 title '10th, 90th percentile', \\\n"
        "  DATA using {1}:({2} ? {5} : NaN) with lines ls 103 notitle, \\\n"
        "  1 with lines ls 112 title 'bulk'\n",
        gp_string(names[k] + ": local concentration"), col("radius"), only, c.mean_over_bulk,
        c.p10_over_bulk, c.p90_over_bulk, gp_string(c.mean_title));
    std::string marks;
    if (std::isfinite(L)) {
      marks += fmt::format("set arrow 1 from {0},graph 0 to {0},graph 1 nohead ls 104\n", L);
      if (std::isfinite(cov_L) && cov_L > 0) {
        marks += fmt::format("set arrow 2 from graph 0,first {0} to graph 1,first {0} nohead ls 114\n", cov_L);
      }
      if (std::isfinite(stange_L) && stange_L > 0) {
        marks += fmt::format("set arrow 3 from graph 0,first {0} to graph 1,first {0} nohead ls 111\n", stange_L);
      }
    }
    const std::string range =
        c.cov_range
            ? fmt::format("DATA using {0}:({1} && {2} > 0 ? {2} : NaN):({1} && {2} > 0 ? {3} : NaN) "
                          "with filledcurves fs transparent solid 0.2 noborder lc rgb '#D55E00' "
                          "title 'concentric shells, range over replicates', \\\n  ",
                          col("radius"), only, col("cov_min"), col("cov_max"))
            : std::string();
    plot += fmt::format(
        "set title {0}\nset ylabel 'COV'\nset logscale y\nset offsets 0, 0, graph 0.45, 0\n"
        "set format y '10^{{%L}}'\n{1}"
        "plot {10}DATA using {2}:({3} && {4} > 0 ? {4} : NaN) with lines ls 103 title 'concentric shells', \\\n"
        "  DATA using {2}:({3} && {9} > 0 ? {9} : NaN) with lines ls 103 dt 2 title 'concentric shells, volume fraction', \\\n"
        "  DATA using {2}:({3} && {5} > 0 ? {5} : NaN) with lines ls 112 title 'Stange', \\\n"
        "  DATA using {2}:({3} && {6} > 0 ? {6} : NaN) with lines ls 113 title 'Hilden', \\\n"
        "  NaN with lines ls 114 title {7}, NaN with lines ls 111 title {8}\n",
        gp_string(fmt::format("{}: COV, r = L = {:.3g} d_{{min}}", names[k], L)), marks,
        col("radius"), only, col("cov"), col("stange_cov"), col("hilden_cov"),
        gp_string(fmt::format("shells at r = L: {:.3g}", cov_L)),
        gp_string(fmt::format("Stange at r = L: {:.3g}", stange_L)), col("fraction_cov"), range);
  }
  f.plot = plot + "unset multiplot\n";
}

Figure uniformity_curves(ReportSource& source, const SceneInfo& scene) {
  Figure f;
  f.name = fmt::format("scene-{}-content-uniformity", scene.id);
  f.group = scene_group(scene);
  f.title = "Content uniformity against the sampling radius";
  f.thesis_figures = "Figs. 4.16-4.17, C.1-C.9";
  f.shows = scene_shows(scene);
  f.sql = fmt::format(
      "SELECT component, name, shell, radius, bulk_concentration, mean_concentration, "
      "p10_concentration, p90_concentration, cov, fraction_cov, stange_cov, hilden_cov "
      "FROM uniformity_curve "
      "WHERE scene_id = {} ORDER BY component, shell",
      scene.id);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "uniformity");
  }
  f.description =
      "Per component, left: mean (blue) and 10th/90th percentiles (red) of the local concentration "
      "in sampling spheres of radius r, over the bulk concentration (black); right: the COV of the "
      "concentric shells' concentration (red, the thesis's curve; Hilden's Eq. 2.29, blue, "
      "estimates it) and of their volume fraction (red, dashed; Stange's Eq. 2.26, black, "
      "estimates it), log scale; the dotted lines mark r = L, the largest radius, and the "
      "shells' and Stange's COV there. Lengths in smallest diameters d_min.";
  const std::string bulk = col("bulk_concentration");
  UniformityColumns columns;
  columns.mean_over_bulk = col("mean_concentration") + "/" + bulk;
  columns.p10_over_bulk = col("p10_concentration") + "/" + bulk;
  columns.p90_over_bulk = col("p90_concentration") + "/" + bulk;
  draw_uniformity(f, source.components(), columns);
  return f;
}

}  // namespace

Figure group_uniformity_figure(ReportSource& source, const std::vector<const SceneInfo*>& members,
                               const std::string& name, const std::string& group,
                               const std::string& shows) {
  Figure f;
  f.name = name;
  f.group = group;
  f.title = "Content uniformity against the sampling radius, over the replicates";
  f.thesis_figures = "Figs. 4.16-4.17, C.1-C.9";
  f.shows = shows;
  std::string ids;
  for (const SceneInfo* scene : members) ids += (ids.empty() ? "" : ", ") + std::to_string(scene->id);
  // The shells every replicate has: the largest radius L depends on the
  // replicate's box, and a mean over fewer replicates beyond the smallest
  // L would jump where one drops out.
  f.sql = fmt::format(
      "SELECT component, name, shell, AVG(radius) AS radius, COUNT(*) AS replicates, "
      "AVG(mean_concentration / bulk_concentration) AS mean_over_bulk, "
      "AVG(p10_concentration / bulk_concentration) AS p10_over_bulk, "
      "AVG(p90_concentration / bulk_concentration) AS p90_over_bulk, AVG(cov) AS cov, "
      "MIN(cov) AS cov_min, MAX(cov) AS cov_max, AVG(fraction_cov) AS fraction_cov, "
      "AVG(stange_cov) AS stange_cov, AVG(hilden_cov) AS hilden_cov FROM uniformity_curve "
      "WHERE scene_id IN ({}) GROUP BY component, name, shell HAVING COUNT(*) = {} "
      "ORDER BY component, shell",
      ids, members.size());
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "uniformity");
  }
  f.description = fmt::format(
      "The {} replicates' mean curves, per component: left, the mean (blue) and 10th/90th "
      "percentiles (red) of the local concentration over the bulk concentration (each replicate's "
      "ratio, then their mean); right, the mean COV of the concentric shells' concentration (red; "
      "shaded: the smallest to the largest replicate's) and of their volume fraction (red, "
      "dashed), with the mean of Stange's (black) and Hilden's (blue) estimates, log scale; the "
      "dotted lines mark the largest radius all replicates have, and the values there. Lengths in "
      "smallest diameters d_min.",
      members.size());
  UniformityColumns columns;
  columns.mean_over_bulk = col("mean_over_bulk");
  columns.p10_over_bulk = col("p10_over_bulk");
  columns.p90_over_bulk = col("p90_over_bulk");
  columns.cov_range = true;
  columns.mean_title = fmt::format("mean over {} replicates", members.size());
  draw_uniformity(f, source.components(), columns);
  return f;
}

std::vector<Figure> structure_figures(ReportSource& source, const SceneInfo& scene) {
  return {uniformity_curves(source, scene), local_packing_histogram(source, scene)};
}

}  // namespace ppipe::report
