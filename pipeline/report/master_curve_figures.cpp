// Figs. 4.10-4.11: the master curve of structural universality (Sec.
// 2.5.1): the bins' specific volume e_i and its standard deviation s_e,i
// against the normalised area A_i^(2) and volume A_i^(3), one curve per
// scene, so that whether they collapse is seen at once; for the campaign
// and for each packing group (the replicates of a sweep point).
#include <fmt/format.h>

#include <algorithm>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

Figure master_curve_figure(ReportSource& source, const std::vector<const SceneInfo*>& scenes,
                           const std::string& name, const std::string& group,
                           const std::vector<CurveSeries>& series) {
  Figure f;
  f.name = name;
  f.group = group;
  f.title = "Master curve: specific volume against normalised area and volume";
  f.thesis_figures = "Figs. 4.10-4.11";
  std::string ids, shows;
  for (const SceneInfo* scene : scenes) {
    ids += (ids.empty() ? "" : ", ") + std::to_string(scene->id);
    shows += (shows.empty() ? "" : "; ") + scene_shows(*scene);
  }
  f.shows = shows;
  f.sql = fmt::format(
      "SELECT scene_id, bin, particles, mean_diameter, normalised_area, normalised_volume, "
      "specific_volume, specific_volume_std FROM master_curve_bins WHERE scene_id IN ({}) "
      "ORDER BY scene_id, bin",
      ids);
  f.data = source.query(f.sql);
  if (f.data.rows.empty()) {
    return not_computed(f.name, f.group, f.title, f.thesis_figures, "master_curve");
  }
  f.description =
      "Each scene's size bins: top, the bin's mean specific volume e_i (V_cell / V_particle) "
      "against A_i^(2) = mean D^2 of the bin / mean D^2 (left) and A_i^(3) (right); bottom, "
      "the standard deviation s_e,i of the specific volume in the bin. Log x axes.";
  // A bin of one particle has s_e,i = 0. With as many bins as particles
  // every bin has one, and the spread's panels are left out rather than
  // drawn flat at zero.
  const bool spread_known = column_max(f.data, "specific_volume_std") > 0;
  if (!spread_known) {
    f.description = "Each scene's size bins: the bin's mean specific volume e_i (V_cell / V_particle) "
                    "against A_i^(2) = mean D^2 of the bin / mean D^2 (left) and A_i^(3) (right), log "
                    "x axes. Every bin holds a single particle here, so s_e,i (Fig. 4.11) is not "
                    "drawn: fewer master_curve.bins than particles per scene give a spread.";
  }
  f.width_px = 1100;
  f.height_px = spread_known ? 800 : 420;
  // One colour per series from the viridis map (a scene, or the scenes of
  // one sweep point), points differing too; the legend names each series once.
  int classes = 0;
  for (const CurveSeries& s : series) classes = std::max(classes, s.colour + 1);
  std::string series_e2, series_e3, series_s2, series_s3;
  const std::size_t n = scenes.size();
  for (std::size_t s = 0; s < n; ++s) {
    const int c = series[s].colour;
    const double fraction = classes > 1 ? 0.85 * c / (classes - 1) : 0.0;
    const std::string only = fmt::format("{} == {}", col("scene_id"), scenes[s]->id);
    const std::string style = fmt::format("with linespoints lc palette frac {:.3f} pt {} lw 1.5",
                                          fraction, 4 + 2 * (c % 6));
    const std::string title =
        series[s].title.empty() ? std::string("notitle") : "title " + gp_string(series[s].title) + " noenhanced";
    const std::string sep = s ? ", \\\n  " : "";
    series_e2 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} {}", sep, col("normalised_area"), only, col("specific_volume"), style, title);
    series_e3 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} {}", sep, col("normalised_volume"), only, col("specific_volume"), style, title);
    series_s2 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} {}", sep, col("normalised_area"), only, col("specific_volume_std"), style, title);
    series_s3 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} {}", sep, col("normalised_volume"), only, col("specific_volume_std"), style, title);
  }
  const std::string key = classes > 8 ? "unset key\n" : "set key top right\n";
  f.plot = std::string(spread_known ? "set multiplot layout 2,2\n" : "set multiplot layout 1,2\n") +
           "set logscale x\nunset colorbox\n" + key +
           "set xlabel 'normalised area A_i^{(2)}'\nset ylabel 'specific volume e_i'\nplot " +
           series_e2 + "\n" +
           "set xlabel 'normalised volume A_i^{(3)}'\nset ylabel 'specific volume e_i'\nplot " +
           series_e3 + "\n";
  if (spread_known) {
    f.plot += "set xlabel 'normalised area A_i^{(2)}'\nset ylabel 'standard deviation s_{e,i}'\nplot " +
              series_s2 + "\n" +
              "set xlabel 'normalised volume A_i^{(3)}'\nset ylabel 'standard deviation s_{e,i}'\nplot " +
              series_s3 + "\n";
  }
  f.plot += "unset multiplot\n";
  return f;
}

std::vector<Figure> master_curve_figures(ReportSource& source,
                                         const std::vector<const SceneInfo*>& scenes) {
  // The replicates of a sweep point share a colour: with a sweep, whether
  // the curves of different points collapse is the question (Fig. 4.10).
  std::vector<CurveSeries> series;
  std::vector<const nlohmann::json*> points;
  for (const SceneInfo* scene : scenes) {
    std::size_t c = 0;
    while (c < points.size() && *points[c] != scene->point) ++c;
    const bool first = c == points.size();
    if (first) points.push_back(&scene->point);
    const std::string label = scene->label.substr(0, scene->label.rfind(", rep "));
    series.push_back({static_cast<int>(c), first ? label : std::string()});
  }
  if (points.size() == scenes.size()) {  // no replicates: one curve per scene
    for (std::size_t s = 0; s < scenes.size(); ++s) series[s].title = fmt::format("scene {}", scenes[s]->id);
  }
  Figure f = master_curve_figure(source, scenes, "campaign-master-curve", "Campaign " + source.campaign(), series);
  if (f.computed() && points.size() < scenes.size()) {
    f.description += " One colour per sweep point, its replicates drawn alike.";
  }
  return {f};
}

}  // namespace ppipe::report
