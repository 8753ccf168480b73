#include "stages/tessellate_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stages/packing_source.h"
#include "stages/particle_cell.h"
#include "stages/voronoi_artifact.h"

namespace ppipe::stages {

void check_cells_fill_box(const geometry::RadicalVoronoiTessellation& t, double tolerance) {
  if (!(std::abs(t.relative_volume_error) <= tolerance)) {
    throw StageFailure(fmt::format("Voronoi cells add up to {:.17g}, the box is {:.17g} "
                                   "(relative difference {:.3e}, allowed {:.0e})",
                                   t.total_cell_volume, t.box_volume, t.relative_volume_error,
                                   tolerance),
                       true);
  }
}

TessellateStage::TessellateStage() {
  spec_.name = "tessellate";
  spec_.version = 1;
  spec_.section = "tessellation";
  spec_.summary = "radical (Laguerre) Voronoi tessellation of the periodic cell with Voro++";
  spec_.inputs = {packing_input()};
  spec_.provides = {"tessellation"};
  spec_.params = {
      {.name = "spheres_per_block",
       .type = ParamType::Float,
       .default_value = 5.0,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "particles",
       .doc = "mean particles per Voro++ computational block (speed only; Voro++ suggests ~5)",
       .affects_result = false},
      {.name = "record_faces",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "store face areas and neighbours in voronoi.h5 (volumes and face counts always)"},
  };
}

StageResult TessellateStage::run(const StageContext& context) const {
  const auto& section = context.params.at(spec_.section);
  const ParticleState state = read_packing(context.input("packing"));
  const geometry::PeriodicCell cell = periodic_cell_of(state);

  geometry::RadicalVoronoiOptions options;
  options.spheres_per_block = section.at("spheres_per_block").get<double>();
  options.record_faces = section.at("record_faces").get<bool>();
  context.report_progress(fmt::format("tessellating {} particles", state.size()));
  geometry::RadicalVoronoiTessellation t;
  try {
    t = geometry::tessellate_radical_voronoi(cell, state.positions, state.diameters, options);
  } catch (const std::invalid_argument& e) {
    throw StageFailure(e.what());
  }
  check_cells_fill_box(t);
  write_voronoi_tessellation(context.output_dir / kVoronoiFileName, context.identity, t);

  StageResult result;
  const std::size_t n = state.size();
  std::size_t faces = 0;
  int max_faces = 0;
  for (int f : t.face_count) {
    faces += static_cast<std::size_t>(f);
    max_faces = std::max(max_faces, f);
  }
  const std::size_t nonempty = n - t.empty_cell_count;
  result.add("n_cells", static_cast<double>(n), "particles");
  result.add("box_volume", t.box_volume, "d_min^3");
  result.add("total_cell_volume", t.total_cell_volume, "d_min^3");
  result.add("relative_volume_error", t.relative_volume_error);
  result.add("empty_cells", static_cast<double>(t.empty_cell_count), "particles");
  result.add("empty_cell_fraction", n ? static_cast<double>(t.empty_cell_count) / n : 0.0);
  result.add("mean_face_count", nonempty ? static_cast<double>(faces) / nonempty : 0.0, "faces");
  result.add("max_face_count", static_cast<double>(max_faces), "faces");

  const std::size_t k_count = state.component_names.size();
  std::vector<double> volume(k_count, 0.0), face_sum(k_count, 0.0);
  std::vector<std::size_t> count(k_count, 0), empty(k_count, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(state.components[i]);
    ++count[k];
    volume[k] += t.cell_volume[i];
    face_sum[k] += t.face_count[i];
    if (t.face_count[i] == 0) ++empty[k];
  }
  for (std::size_t k = 0; k < k_count; ++k) {
    const int c = static_cast<int>(k);
    const std::size_t with_cell = count[k] - empty[k];
    result.add_component(c, "mean_cell_volume", count[k] ? volume[k] / count[k] : 0.0, "d_min^3");
    result.add_component(c, "cell_volume_fraction", volume[k] / t.box_volume);
    result.add_component(c, "mean_face_count", with_cell ? face_sum[k] / with_cell : 0.0, "faces");
    result.add_component(c, "empty_cells", static_cast<double>(empty[k]), "particles");
  }
  return result;
}

}  // namespace ppipe::stages
