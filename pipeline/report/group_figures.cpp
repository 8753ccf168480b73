// The figures of a packing group: the replicates of one sweep point (the
// group of stage ensemble). Its master curves, one per replicate, show how
// far a single packing's curve is from another of the same recipe, and the
// content uniformity over the replicates shows the mean curves with the
// spread of the shells' COV (thesis Figs. 4.10-4.11, 4.16-4.17: "per scene
// or packing group").
#include <fmt/format.h>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"

namespace ppipe::report {

namespace {

// "sampling.target_n=200" from "sampling.target_n=200, rep 3".
std::string point_label(const SceneInfo& scene) {
  const auto rep = scene.label.rfind(", rep ");
  if (rep != std::string::npos) return scene.label.substr(0, rep);
  return scene.label.rfind("rep ", 0) == 0 ? std::string("the campaign's one sweep point") : scene.label;
}

}  // namespace

std::vector<Figure> group_figures(ReportSource& source, const std::vector<const SceneInfo*>& members) {
  const SceneInfo& first = *members.front();
  std::string ids;
  for (const SceneInfo* scene : members) ids += (ids.empty() ? "" : ", ") + std::to_string(scene->id);
  const std::string group =
      fmt::format("Packing group of scene {}: {} ({} replicates, scenes {})", first.id,
                  point_label(first), members.size(), ids);
  const std::string shows = fmt::format("the {} replicates of {}: scenes {}", members.size(),
                                        point_label(first), ids);
  std::vector<CurveSeries> series;
  for (const SceneInfo* scene : members) {
    series.push_back({static_cast<int>(series.size()), fmt::format("rep {} (scene {})", scene->replicate, scene->id)});
  }
  Figure master = master_curve_figure(source, members, fmt::format("group-{}-master-curve", first.id), group, series);
  if (master.computed()) master.shows = shows;
  return {std::move(master),
          group_uniformity_figure(source, members, fmt::format("group-{}-content-uniformity", first.id),
                                  group, shows)};
}

}  // namespace ppipe::report
