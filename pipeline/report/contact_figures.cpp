// Figs. 4.8 and 4.7a: the coordination matrix and the contact-number
// distribution per component (stage coordination's tables).
#include <fmt/format.h>

#include <cmath>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

namespace {

// Four tics spread evenly on the log colour scale, which may span less than
// a decade (gnuplot then shows none of its own).
std::string colour_tics(double low, double high) {
  std::string tics;
  for (int i = 0; i < 4; ++i) {
    const double v = low * std::pow(high / low, i / 3.0);
    tics += fmt::format("{}'{:.3g}' {}", i ? ", " : "", v, v);
  }
  return tics;
}

// Fig. 4.8: Z_ij read row-wise (contacts of i particles with j particles
// over N_i), a log colour scale, and the numbers written in the cells.
Figure coordination_matrix(ReportSource& source, const SceneInfo& scene) {
  Figure f;
  f.name = fmt::format("scene-{}-coordination-matrix", scene.id);
  f.group = scene_group(scene);
  f.title = "Coordination matrix";
  f.thesis_figures = "Fig. 4.8";
  f.shows = scene_shows(scene);
  f.sql = fmt::format(
      "SELECT component_i, name_i, component_j, name_j, particles_i, contacts, coordination "
      "FROM coordination_matrix WHERE scene_id = {} ORDER BY component_i, component_j",
      scene.id);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "coordination");
  }
  const auto& names = source.components();
  const std::size_t k = names.size();
  f.description =
      "Z_ij, the contacts of component i's particles with component j's particles divided by "
      "the number of i particles; read row-wise (N_i Z_ij = N_j Z_ji). Colour on a log scale; "
      "a white cell has no contact.";
  const double lo = column_min_positive(f.data, "coordination");
  const double hi = column_max(f.data, "coordination");
  const double low_end = std::isfinite(lo) ? lo : 0.1;
  const double high_end = std::isfinite(hi) && hi > low_end ? hi : low_end * 10;
  // Dark cells (the lower half of the log scale in viridis) get white text.
  const double text_threshold = std::sqrt(low_end * high_end);
  f.width_px = 300 + 130 * static_cast<int>(k);
  f.height_px = 160 + 110 * static_cast<int>(k);
  f.plot = fmt::format(
      "set size ratio -1\n"
      "set xrange [-0.5:{0}]\nset yrange [{0}:-0.5]\n"
      "unset xtics\nset x2tics {1}\nset link x2\nset ytics {1}\nunset grid\n"
      "set x2label 'contacts with particles of component j'\nset ylabel 'particles of component i'\n"
      "set logscale cb\nset cbrange [{2}:{3}]\nset cblabel 'Z_{{ij}} (contacts per particle of i)'\n"
      "set format cb '%.3g'\nset cbtics ({8})\nunset key\nset tics scale 0\nunset xtics\n"
      "plot DATA using {4}:{5}:({6} > 0 ? {6} : NaN) with image, \\\n"
      "  DATA using {4}:{5}:(sprintf('%.2f', {6})):({6} > {7} ? 0x000000 : 0xffffff) "
      "with labels tc rgb variable font ',13'\n",
      static_cast<double>(k) - 0.5, component_tics(names), low_end, high_end, col("component_j"),
      col("component_i"), col("coordination"), text_threshold, colour_tics(low_end, high_end));
  return f;
}

// Fig. 4.7a: share of each component's particles with z contacts.
Figure contact_number_distribution(ReportSource& source, const SceneInfo& scene) {
  Figure f;
  f.name = fmt::format("scene-{}-contact-numbers", scene.id);
  f.group = scene_group(scene);
  f.title = "Contact-number distribution per component";
  f.thesis_figures = "Fig. 4.7a";
  f.shows = scene_shows(scene);
  f.sql = fmt::format(
      "SELECT component, name, contacts, particles, fraction FROM contact_number_distribution "
      "WHERE scene_id = {} ORDER BY component, contacts",
      scene.id);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "coordination");
  }
  f.description =
      "Share of each component's particles that have z contacts, at the end of the packing the "
      "analysis read.";
  f.plot = "set xlabel 'contact number z'\nset ylabel 'share of the component''s particles'\n"
           "set yrange [0:*]\nset xrange [-0.5:*]\n" + std::string(kComponentKey) + "plot " +
           per_component_clauses(source.components(), col("contacts"), col("fraction"),
                                 "linespoints") +
           "\n";
  return f;
}

}  // namespace

std::vector<Figure> contact_figures(ReportSource& source, const SceneInfo& scene) {
  return {coordination_matrix(source, scene), contact_number_distribution(source, scene)};
}

}  // namespace ppipe::report
