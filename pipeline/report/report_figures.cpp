#include "pipeline/report/report_figures.h"

#include <fmt/format.h>

#include <stdexcept>

#include "pipeline/report/figure_families.h"

namespace ppipe::report {

std::vector<Figure> report_figures(ReportSource& source, const std::vector<std::int64_t>& scene_ids) {
  std::vector<const SceneInfo*> scenes;
  for (const std::int64_t id : scene_ids) {
    const SceneInfo* scene = source.scene(id);
    if (!scene) {
      throw std::invalid_argument(fmt::format("scene {} is not an active scene of campaign {}",
                                              id, source.campaign()));
    }
    scenes.push_back(scene);
  }
  if (scenes.empty() && !source.scenes().empty()) scenes.push_back(&source.scenes().front());

  std::vector<Figure> figures;
  const auto add = [&figures](std::vector<Figure> more) {
    for (auto& figure : more) figures.push_back(std::move(figure));
  };
  for (const SceneInfo* scene : scenes) {
    add(sample_figures(source, *scene));
    add(run_figures(source, *scene));
    add(contact_figures(source, *scene));
    add(structure_figures(source, *scene));
  }
  // The master curves of every scene of the campaign: whether they collapse
  // is the question (Sec. 2.5.1).
  std::vector<const SceneInfo*> all;
  for (const auto& scene : source.scenes()) all.push_back(&scene);
  add(master_curve_figures(source, all));
  add(sweep_figures(source));
  add(variability_figures(source));
  add(lmpm_fit_figures(source));
  return figures;
}

}  // namespace ppipe::report
