#include "pipeline/report/report_figures.h"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "pipeline/report/figure_families.h"

namespace ppipe::report {

namespace {

// A figure's stage that the campaign planned (it has stage runs) but that
// did not give data: say how it stands rather than "add it to outputs".
void explain_missing(ReportSource& source, std::vector<Figure>& figures) {
  for (Figure& figure : figures) {
    if (figure.computed() || !figure.missing_reason.empty()) continue;
    const std::string scenes =
        figure.scene_id ? fmt::format("r.scene_id = {}", figure.scene_id)
                        : fmt::format("s.campaign_id = {} AND s.active = 1", source.campaign_id());
    const Table states = source.query(fmt::format(
        "SELECT r.status, COUNT(*) FROM stage_runs r JOIN scenes s USING (scene_id) WHERE {} AND "
        "r.stage = {} GROUP BY r.status ORDER BY r.status",
        scenes, sql_literal(figure.missing_output)));
    std::string counts;
    for (const auto& row : states.rows) {
      counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", cli::value_text(row[1]),
                            cli::value_text(row[0]));
    }
    if (counts.empty()) continue;  // never planned: add it to the outputs
    figure.missing_reason = fmt::format(
        "stage {} has no result for {} ({}; see ppipe status)", figure.missing_output,
        figure.scene_id ? fmt::format("scene {}", figure.scene_id) : std::string("the campaign"), counts);
  }
}

}  // namespace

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
    const std::size_t first = figures.size();
    add(sample_figures(source, *scene));
    add(run_figures(source, *scene));
    add(adhesion_figures(source, *scene));
    add(contact_figures(source, *scene));
    add(structure_figures(source, *scene));
    for (std::size_t i = first; i < figures.size(); ++i) figures[i].scene_id = scene->id;
  }
  // The packing group (the replicates of the sweep point) of each scene
  // shown, once, when it has more than the scene itself.
  std::vector<std::int64_t> groups_drawn;
  for (const SceneInfo* scene : scenes) {
    std::vector<const SceneInfo*> members;
    for (const auto& other : source.scenes()) {
      if (other.point == scene->point) members.push_back(&other);
    }
    if (members.size() < 2) continue;
    if (std::find(groups_drawn.begin(), groups_drawn.end(), members.front()->id) != groups_drawn.end()) continue;
    groups_drawn.push_back(members.front()->id);
    add(group_figures(source, members));
  }
  // The master curves of every scene of the campaign: whether they collapse
  // is the question (Sec. 2.5.1).
  std::vector<const SceneInfo*> all;
  for (const auto& scene : source.scenes()) all.push_back(&scene);
  add(master_curve_figures(source, all));
  add(sweep_figures(source));
  add(variability_figures(source));
  add(lmpm_fit_figures(source));
  explain_missing(source, figures);
  return figures;
}

}  // namespace ppipe::report
