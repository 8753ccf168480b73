#include "stages/place_stage.h"

#include <fmt/format.h>

#include "stages/particle_artifact.h"
#include "stages/physics/collection_intervals.h"
#include "stages/physics/random_placement.h"
#include "stages/sample_stage.h"

namespace ppipe::stages {

PlaceStage::PlaceStage() {
  spec_.name = "place";
  spec_.version = 1;
  spec_.section = "placement";
  spec_.summary = "random non-overlapping positions in a periodic cubic box at phi0";
  spec_.inputs = {"sample"};
  spec_.provides = {"place"};
  spec_.uses_seed = true;
  spec_.params = {
      {.name = "phi0",
       .type = ParamType::Float,
       .default_value = 0.05,
       .min = 0.0,
       .min_inclusive = false,
       .max = 0.6,
       .doc = "initial packing fraction (Sec. 3.1 uses 0.05)"},
      // Bounded: the placement's running time is up to this times N.
      {.name = "max_attempts",
       .type = ParamType::Int,
       .default_value = 100000,
       .min = 1.0,
       .max = 1e8,
       .unit = "attempts",
       .doc = "random positions tried per particle before phi0 is declared too high"},
  };
}

StageResult PlaceStage::run(const StageContext& context) const {
  const auto& placement = context.params.at("placement");
  store::Hdf5Reader sample(context.input("sample") / kSampleFileName);

  ParticleState state;
  state.diameters = sample.read_doubles("diameters");
  state.components = sample.read_ints("components");
  state.component_names = sample.read_strings("component_names");
  state.length_unit_um = sample.read_double_attribute("d_min_um");

  physics::PlacementRequest request;
  request.diameters = state.diameters;
  request.packing_fraction = placement.at("phi0").get<double>();
  request.max_attempts_per_particle = placement.at("max_attempts").get<std::uint64_t>();
  const double box_length = physics::cubic_box_length(state.diameters, request.packing_fraction);
  const auto intervals = physics::choose_collection_intervals(state.diameters, box_length);
  request.level_upper = intervals.upper_diameters;

  physics::RandomStream stream(context.seed);
  physics::Placement placed;
  try {
    placed = physics::place_randomly(request, stream, [&](std::size_t n) {
      context.report_progress(fmt::format("placed {}/{}", n, state.size()));
    });
  } catch (const physics::PlacementError& e) {
    // phi0 too high for the sample, or its largest particle wider than the
    // box: no placement exists to find (the parameters were checked when
    // the recipe was read), so the run is physically invalid, not a crash.
    throw StageFailure(e.what(), true);
  }

  state.positions = placed.positions;
  state.box_h = {placed.box_length, 0, 0, 0, placed.box_length, 0, 0, 0, placed.box_length};
  state.box_origin = {0, 0, 0};
  state.collection_upper_diameters = intervals.upper_diameters;
  write_particle_state(context.output_dir / kParticleFileName, context.identity, state);

  StageResult result;
  result.add("n_total", static_cast<double>(state.size()), "particles");
  result.add("box_length", placed.box_length, "d_min");
  result.add("box_length_um", placed.box_length * state.length_unit_um, "um");
  result.add("phi0", placed.packing_fraction);
  result.add("collection_levels", static_cast<double>(intervals.upper_diameters.size()));
  result.add("particles_per_cell", intervals.particles_per_cell);
  result.add("attempts_per_particle",
             static_cast<double>(placed.attempts) / static_cast<double>(state.size()));
  for (std::size_t l = 0; l < intervals.upper_diameters.size(); ++l) {
    result.add(fmt::format("level_{}_upper_diameter", l + 1), intervals.upper_diameters[l],
               "d_min");
    result.add(fmt::format("level_{}_particles", l + 1),
               static_cast<double>(intervals.particles_per_level[l]), "particles");
  }
  return result;
}

}  // namespace ppipe::stages
