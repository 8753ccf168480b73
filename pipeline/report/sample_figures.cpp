// Fig. 4.1: the sampled diameters of each component (sample.h5).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "pipeline/report/figure_families.h"
#include "pipeline/report/figure_support.h"
#include "pipeline/report/plot_style.h"
#include "store/hdf5_artifact.h"

namespace ppipe::report {

namespace {

// Rice's rule, 2 N^(1/3) bins, between 8 and 60: enough to show the shape
// of a few hundred thousand diameters without leaving the bins of a
// hundred empty.
int bin_count(std::size_t particles) {
  return std::clamp(static_cast<int>(std::lround(2.0 * std::cbrt(static_cast<double>(particles)))), 8, 60);
}

// Probability density per micrometre of each component's diameters, on
// bins shared by all components (so the curves compare bin by bin).
Figure diameter_distributions(ReportSource& source, const SceneInfo& scene,
                              const std::filesystem::path& file) {
  const store::Hdf5Reader reader(file);
  const auto diameters_um = reader.read_doubles("diameters_um");
  const auto components = reader.read_ints("components");
  const auto names = source.components();
  const double lo = *std::min_element(diameters_um.begin(), diameters_um.end());
  const double hi = *std::max_element(diameters_um.begin(), diameters_um.end());
  const int bins = bin_count(diameters_um.size());
  const double width = (hi - lo) / bins > 0 ? (hi - lo) / bins : 1.0;
  std::vector<std::vector<double>> counts(names.size(), std::vector<double>(bins, 0.0));
  std::vector<double> totals(names.size(), 0.0);
  for (std::size_t i = 0; i < diameters_um.size(); ++i) {
    const auto k = static_cast<std::size_t>(components.at(i));
    if (k >= names.size()) continue;
    const int b = std::clamp(static_cast<int>((diameters_um[i] - lo) / width), 0, bins - 1);
    counts[k][b] += 1;
    totals[k] += 1;
  }
  std::vector<double> component, lower, upper, particles, density;
  for (std::size_t k = 0; k < names.size(); ++k) {
    for (int b = 0; b < bins; ++b) {
      component.push_back(static_cast<double>(k));
      lower.push_back(lo + b * width);
      upper.push_back(lo + (b + 1) * width);
      particles.push_back(counts[k][b]);
      density.push_back(totals[k] > 0 ? counts[k][b] / (totals[k] * width) : 0.0);
    }
  }
  Figure f;
  f.name = fmt::format("scene-{}-diameter-distributions", scene.id);
  f.group = scene_group(scene);
  f.title = "Sampled diameter distributions per component";
  f.thesis_figures = "Fig. 4.1";
  f.description = fmt::format(
      "Probability density of the sampled particle diameters of each component ({} particles in "
      "all), on {} bins of {:.3g} um shared by the components.",
      diameters_um.size(), bins, width);
  f.shows = scene_shows(scene);
  f.artifact_source = fmt::format(
      "objects/{0:.2}/{0}/sample.h5 (diameters_um, components; SELECT key FROM scene_stages "
      "WHERE scene_id = {1} AND stage = 'sample')",
      source.object_key(scene.id, "sample"), scene.id);
  f.data = numeric_table({"component", "lower_um", "upper_um", "particles", "density_per_um"},
                         {component, lower, upper, particles, density});
  // The outer bin edges are the range: histeps draws half a bin beyond the
  // first and last centres.
  f.plot = fmt::format("set xrange [{}:{}]\n", lo, lo + bins * width) +
           "set xlabel 'diameter d (µm)'\nset ylabel 'probability density (1/µm)'\n"
           "set yrange [0:*]\n" + std::string(kComponentKey) + "plot " +
           per_component_clauses(names, "(" + col("lower_um") + " + " + col("upper_um") + ") / 2",
                                 col("density_per_um"), "histeps") +
           "\n";
  return f;
}

}  // namespace

std::vector<Figure> sample_figures(ReportSource& source, const SceneInfo& scene) {
  const auto file = source.artifact(scene.id, "sample", "sample.h5");
  if (!file) {
    return {not_computed(fmt::format("scene-{}-diameter-distributions", scene.id),
                         scene_group(scene), "Sampled diameter distributions per component",
                         "Fig. 4.1", "sample")};
  }
  return {diameter_distributions(source, scene, *file)};
}

}  // namespace ppipe::report
