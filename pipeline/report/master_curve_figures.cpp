// Figs. 4.10-4.11: the master curve of structural universality (Sec.
// 2.5.1): the bins' specific volume e_i and its standard deviation s_e,i
// against the normalised area A_i^(2) and volume A_i^(3), one curve per
// scene, so that whether they collapse is seen at once.
#include <fmt/format.h>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"

namespace ppipe::report {

std::vector<Figure> master_curve_figures(ReportSource& source,
                                         const std::vector<const SceneInfo*>& scenes) {
  Figure f;
  f.name = "campaign-master-curve";
  f.group = "Campaign " + source.campaign();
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
    return {not_computed(f.name, f.group, f.title, f.thesis_figures, "master_curve")};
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
  // One colour per scene from the viridis map; points differ too.
  std::string series_e2, series_e3, series_s2, series_s3;
  const std::size_t n = scenes.size();
  for (std::size_t s = 0; s < n; ++s) {
    const double fraction = n > 1 ? 0.85 * s / (n - 1) : 0.0;
    const std::string only = fmt::format("{} == {}", col("scene_id"), scenes[s]->id);
    const std::string style = fmt::format("with linespoints lc palette frac {:.3f} pt {} lw 1.5",
                                          fraction, 4 + 2 * (s % 6));
    const std::string title = gp_string(fmt::format("scene {}", scenes[s]->id));
    const std::string sep = s ? ", \\\n  " : "";
    series_e2 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} title {}", sep, col("normalised_area"), only, col("specific_volume"), style, title);
    series_e3 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} title {}", sep, col("normalised_volume"), only, col("specific_volume"), style, title);
    series_s2 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} title {}", sep, col("normalised_area"), only, col("specific_volume_std"), style, title);
    series_s3 += fmt::format("{}DATA using {}:({} ? {} : NaN) {} title {}", sep, col("normalised_volume"), only, col("specific_volume_std"), style, title);
  }
  const std::string key = n > 8 ? "unset key\n" : "set key top right\n";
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
  return {f};
}

}  // namespace ppipe::report
