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

// Figs. 4.16-4.17 (and C.1-C.9): for each component, left: the mean and
// the 10th and 90th percentiles of the local concentration over the bulk
// concentration against the sampling radius; right: the COV of the
// concentric shells with Stange's (Eq. 2.26) and Hilden's (Eq. 2.29)
// estimates, the value at r = L (the largest radius) marked. Beside the
// concentration's COV (the thesis's curve) the volume fraction's: Stange
// describes the fraction at fixed phi, Hilden the concentration
// (docs/content-uniformity.md, "Which measured COV each model predicts").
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
  const auto& names = source.components();
  const int radius = column_index(f.data, "radius");
  const int component = column_index(f.data, "component");
  const int cov = column_index(f.data, "cov");
  const int stange = column_index(f.data, "stange_cov");
  f.description =
      "Per component, left: mean (blue) and 10th/90th percentiles (red) of the local concentration "
      "in sampling spheres of radius r, over the bulk concentration (black); right: the COV of the "
      "concentric shells' concentration (red, the thesis's curve; Hilden's Eq. 2.29, blue, "
      "estimates it) and of their volume fraction (red, dashed; Stange's Eq. 2.26, black, "
      "estimates it), log scale; the dotted lines mark r = L, the largest radius, and the "
      "shells' and Stange's COV there. Lengths in smallest diameters d_min.";
  f.width_px = 1100;
  f.height_px = 70 + 330 * static_cast<int>(names.size());
  std::string plot = fmt::format("set multiplot layout {},2\nset key top right\nset autoscale xfix\n", names.size());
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
    const std::string bulk = col("bulk_concentration");
    plot += fmt::format(
        "unset arrow\nunset logscale y\nset format y '%g'\nset yrange [*:*]\n"
        "set title {0}\nset xlabel 'sampling radius r (d_{{min}})'\n"
        "set ylabel 'concentration / bulk'\n"
        "plot DATA using {1}:({2} ? {3}/{4} : NaN) with lines ls 101 title 'mean', \\\n"
        "  DATA using {1}:({2} ? {5}/{4} : NaN) with lines ls 103 title '10th, 90th percentile', \\\n"
        "  DATA using {1}:({2} ? {6}/{4} : NaN) with lines ls 103 notitle, \\\n"
        "  1 with lines ls 112 title 'bulk'\n",
        gp_string(names[k] + ": local concentration"), col("radius"), only,
        col("mean_concentration"), bulk, col("p10_concentration"), col("p90_concentration"));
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
    plot += fmt::format(
        "set title {0}\nset ylabel 'COV'\nset logscale y\n"
        "set format y '10^{{%L}}'\n{1}"
        "plot DATA using {2}:({3} && {4} > 0 ? {4} : NaN) with lines ls 103 title 'concentric shells', \\\n"
        "  DATA using {2}:({3} && {9} > 0 ? {9} : NaN) with lines ls 103 dt 2 title 'concentric shells, volume fraction', \\\n"
        "  DATA using {2}:({3} && {5} > 0 ? {5} : NaN) with lines ls 112 title 'Stange', \\\n"
        "  DATA using {2}:({3} && {6} > 0 ? {6} : NaN) with lines ls 113 title 'Hilden', \\\n"
        "  NaN with lines ls 114 title {7}, NaN with lines ls 111 title {8}\n",
        gp_string(fmt::format("{}: COV, r = L = {:.3g} d_{{min}}", names[k], L)), marks,
        col("radius"), only, col("cov"), col("stange_cov"), col("hilden_cov"),
        gp_string(fmt::format("shells at r = L: {:.3g}", cov_L)),
        gp_string(fmt::format("Stange at r = L: {:.3g}", stange_L)), col("fraction_cov"));
  }
  f.plot = plot + "unset multiplot\n";
  return f;
}

}  // namespace

std::vector<Figure> structure_figures(ReportSource& source, const SceneInfo& scene) {
  return {uniformity_curves(source, scene), local_packing_histogram(source, scene)};
}

}  // namespace ppipe::report
