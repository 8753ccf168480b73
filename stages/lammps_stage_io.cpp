#include "stages/lammps_stage_io.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "stages/lammps/driver_control.h"
#include "stages/lammps/lammps_stage_params.h"
#include "stages/lammps/lammps_stage_results.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/stage_ranks.h"

namespace ppipe::stages {

namespace fs = std::filesystem;

lammps::DataFileState lammps_start_state(const ParticleState& state,
                                         const std::vector<std::array<double, 3>>& velocities,
                                         const std::vector<std::array<int, 3>>& images) {
  const geometry::PeriodicCell cell = periodic_cell_of_state(state);
  // LAMMPS reads only cells within its tilt limits; the reduced cell is the
  // same lattice, so the unwrapped positions x + H n are unchanged and only
  // their split into a position in the cell and an image is new.
  const geometry::PeriodicCell reduced = cell.reduced();
  lammps::DataFileState s;
  s.diameters = state.diameters;
  s.atom_types = std::max<int>(1, static_cast<int>(state.component_names.size()));
  for (auto component : state.components) s.types.push_back(component + 1);
  s.velocities = velocities;
  s.positions.reserve(state.size());
  s.images.reserve(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) {
    const geometry::Vec3 unwrapped =
        images.empty() ? state.positions[i]
                       : geometry::add(state.positions[i], cell.image_shift(images[i]));
    const geometry::Vec3 f = reduced.to_fractional(unwrapped);
    const geometry::ImageIndex k = {static_cast<int>(std::floor(f[0])),
                                    static_cast<int>(std::floor(f[1])),
                                    static_cast<int>(std::floor(f[2]))};
    s.positions.push_back(geometry::subtract(unwrapped, reduced.image_shift(k)));
    s.images.push_back(k);
  }
  const geometry::CellShape& r = reduced.shape();
  s.box_h = {r.lx, r.xy, r.xz, 0.0, r.ly, r.yz, 0.0, 0.0, r.lz};
  s.box_origin = state.box_origin;
  return s;
}

geometry::PeriodicCell periodic_cell_of_state(const ParticleState& state) {
  const auto& h = state.box_h;
  return geometry::PeriodicCell({state.box_origin[0], state.box_origin[1], state.box_origin[2]},
                                {h[0], h[4], h[8], h[1], h[2], h[5]});
}

int lammps_stage_ranks(const nlohmann::json& section, std::size_t particles) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return lammps::effective_mpi_ranks(ranks_for(section.at("mpi_ranks"),
                                               static_cast<double>(particles),
                                               lammps::kParticlesPerRank, cores));
}

lammps::DriverControl lammps_stage_control(const std::string& phase, const nlohmann::json& section,
                                           const ParticleState& start,
                                           const StageContext& context, const fs::path& run_dir) {
  lammps::DriverControl c;
  c.phase = phase;
  c.run_identity = context.identity.key;
  c.artifact_stage = context.identity.stage;
  c.artifact_stage_version = context.identity.stage_version;
  c.start_data = run_dir / kLammpsStartDataName;
  c.run_dir = run_dir;
  c.atom_types = std::max<int>(1, static_cast<int>(start.component_names.size()));
  c.neighbor.collection_upper_diameters = start.collection_upper_diameters;
  lammps::apply_run_control(section, c);
  c.timestep.fraction = section.at("timestep_fraction").get<double>();
  c.timestep.resolve_contact_stiffness = section.at("resolve_contact_stiffness").get<bool>();
  c.timestep.smallest_diameter = *std::min_element(start.diameters.begin(), start.diameters.end());
  c.watch_pid = static_cast<int>(::getpid());
  return c;
}

ParticleState packing_after_run(const ParticleState& before, const lammps::RunFinalState& run) {
  if (run.size() != before.size()) {
    throw StageFailure(
        fmt::format("the LAMMPS run returned {} particles for {}", run.size(), before.size()));
  }
  ParticleState after = before;
  after.box_h = run.box_h;
  after.box_origin = run.box_origin;
  const geometry::PeriodicCell cell = periodic_cell_of_state(after);
  for (std::size_t i = 0; i < after.size(); ++i) after.positions[i] = cell.wrap(run.positions[i]);
  after.diameters = run.diameters;
  return after;
}

StageResult finish_lammps_stage(const nlohmann::json& summary, const ParticleState& before,
                                const fs::path& run_dir, const StageContext& context) {
  const fs::path run_file = run_dir / lammps::kRunFileName;
  lammps::RunFinalState final_state;
  try {
    final_state = lammps::read_run_final_state(run_file);
  } catch (const std::runtime_error& e) {
    throw StageFailure(e.what());
  }
  write_particle_state(context.output_dir / kParticleFileName, context.identity,
                       packing_after_run(before, final_state));
  fs::rename(run_file, context.output_dir / lammps::kRunFileName);
  for (const char* kept : {lammps::kDriverLogFileName, kLammpsStartDataName}) {
    fs::copy_file(run_dir / kept, context.output_dir / kept, fs::copy_options::overwrite_existing);
  }
  StageResult result;
  result.add("n_total", static_cast<double>(before.size()), "particles");
  lammps::add_run_results(summary, context.identity.stage, result);
  return result;
}

}  // namespace ppipe::stages
