// Small scenes for the tests that run LAMMPS: a bidisperse sample placed as
// `place` would place it, and driver controls with the thesis protocol
// except where a test needs faster convergence (the thesis tolerances and
// pressure are kept; checks are every 5 000 steps instead of 25 000, the
// initial period is 20 000 steps instead of 100 000, and the exit
// tolerances are tightened to C < 1e-3, PR < 1e-4 so that 200 particles
// reach a jammed state, Z_nr ~ 6, rather than a fluctuation below 1e-2).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "stages/lammps/driver_control.h"
#include "stages/lammps/lammps_data_file.h"
#include "stages/lammps/run_artifact.h"
#include "stages/physics/adhesion_release.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/physics/collection_intervals.h"
#include "stages/physics/random_placement.h"

namespace ppipe::lammps::scenes {

// Diameters 1..1.2 (small) and 3..3.4 (large), like the means 5 and 15 um
// of the bimodal scene of Sec. 4.2 after normalisation, half of each.
inline DataFileState bidisperse_scene(int particles, std::uint64_t seed,
                                      std::vector<double>& collection_upper) {
  physics::RandomStream stream(seed);
  std::vector<double> diameters;
  for (int i = 0; i < particles; ++i) {
    diameters.push_back(i % 2 == 0 ? 1.0 + 0.2 * stream.uniform01()
                                   : 3.0 + 0.4 * stream.uniform01());
  }
  const double smallest = *std::min_element(diameters.begin(), diameters.end());
  for (double& d : diameters) d /= smallest;
  physics::PlacementRequest request;
  request.diameters = diameters;
  request.packing_fraction = 0.05;
  const double box = physics::cubic_box_length(diameters, request.packing_fraction);
  collection_upper = physics::choose_collection_intervals(diameters, box).upper_diameters;
  request.level_upper = collection_upper;
  const physics::Placement placed = physics::place_randomly(request, stream);

  DataFileState s;
  s.positions = placed.positions;
  s.diameters = diameters;
  for (int i = 0; i < particles; ++i) s.types.push_back(i % 2 == 0 ? 1 : 2);
  s.atom_types = 2;
  s.box_h = {placed.box_length, 0, 0, 0, placed.box_length, 0, 0, 0, placed.box_length};
  return s;
}

inline DriverControl compression_control(const std::filesystem::path& run_dir,
                                         const std::vector<double>& collection_upper) {
  DriverControl c;
  c.phase = "compress";
  c.run_identity = "test-compress";
  c.artifact_stage = "compress";
  c.artifact_stage_version = 1;
  c.start_data = run_dir / "start.data";
  c.run_dir = run_dir;
  c.atom_types = 2;
  c.barostat.enabled = true;
  c.neighbor.collection_upper_diameters = collection_upper;
  c.timestep.initial_steps = 20000;
  c.timestep.update_interval = 5000;
  c.check_interval = 5000;
  c.checkpoint_interval = 50000;
  c.max_steps = 600000;
  c.exit = {{{Criterion::Cundall, 1e-3}, {Criterion::PressureRatio, 1e-4}}, Combination::All};
  return c;
}

// The adhere stage's start on a compressed packing (Sec. 3.1): the
// zero-contact particles released at the thesis speed, the JKR model with
// the thesis surface energy and the scripts' three exit criteria; writes
// `start.data` into run_dir.
inline DriverControl adhesion_control(const std::filesystem::path& run_dir,
                                      const RunFinalState& compressed,
                                      const std::vector<double>& collection_upper,
                                      std::size_t* released = nullptr) {
  const double gamma = physics::surface_energy_for_relative_overlap(5.0, 1e-2);
  const double r_max =
      0.5 * *std::max_element(compressed.diameters.begin(), compressed.diameters.end());
  auto velocities = compressed.velocities;
  physics::RandomStream stream(3);
  const std::size_t count = physics::release_zero_contact_particles(
      velocities, compressed.contact_counts, physics::adhesion_release_speed(gamma, r_max, 2.5, 10),
      physics::ReleaseScaling::EachParticle, stream);
  if (released) *released = count;

  DataFileState start;
  start.positions = compressed.positions;
  start.images = compressed.images;
  start.velocities = velocities;
  start.diameters = compressed.diameters;
  for (std::size_t i = 0; i < start.size(); ++i) start.types.push_back(1);
  start.box_h = compressed.box_h;
  start.box_origin = compressed.box_origin;
  write_lammps_data_file(run_dir / "start.data", start, "adhesion test");
  DriverControl c = compression_control(run_dir, collection_upper);
  c.phase = "adhere";
  c.run_identity = "test-adhere";
  c.atom_types = 1;
  c.barostat.enabled = false;
  c.contact.model = ContactModel::Jkr;
  c.contact.surface_energy = gamma;
  c.timestep.initial_steps = 0;
  c.timestep.initial_max_speed = 0.0;
  c.timestep.update_interval = 0;
  c.max_relative_overlap = 3e-2;
  c.exit = {{{Criterion::ZeroContactFraction, 0.01},
             {Criterion::RattlerFractionChange, 0.01},
             {Criterion::CoordinationChange, 0.01}},
            Combination::All};
  return c;
}

// ppipe-lammps sits beside build/ppipe; the stage runner finds it there
// from the ppipe executable, a test executable is told.
inline void point_at_the_driver() {
  const auto driver = std::filesystem::path(PPIPE_BINARY).parent_path() / "ppipe-lammps";
  ::setenv("PPIPE_LAMMPS_DRIVER", driver.c_str(), 1);
}

}  // namespace ppipe::lammps::scenes
