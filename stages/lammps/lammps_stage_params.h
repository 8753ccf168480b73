// The recipe parameters that both LAMMPS stages have (the contact material,
// the neighbour skin, the check and checkpoint intervals, the limits, the
// MPI ranks), declared once so that `compression` and `adhesion` name and
// document them alike, and read into the driver's control.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stages/lammps/driver_control.h"
#include "stages/stage.h"

namespace ppipe::lammps {

// youngs_modulus, poisson_ratio, restitution, damping_map.
std::vector<stages::ParamSpec> contact_material_params();

// neighbor_skin, check_interval, max_steps, max_relative_overlap,
// unstable_relative_overlap, checkpoint_interval, mpi_ranks.
std::vector<stages::ParamSpec> run_control_params(double default_max_relative_overlap,
                                                  const std::string& overlap_doc);

ContactSettings contact_settings_from(const nlohmann::json& section, ContactModel model);

// Fills skin, check_interval, max_steps, the two overlap limits and
// checkpoint_interval of `control` from the section.
void apply_run_control(const nlohmann::json& section, DriverControl& control);

// The particles one rank should have at least under `mpi_ranks: auto`
// (the stages' CostModel::particles_per_rank). Measured on the bimodal
// scene of Sec. 4.2 (docs/performance.md, "LAMMPS stages"): two ranks run
// 1.74 times the atom-steps per second of one at N = 2000 (1000 per rank),
// and break even at N = 500 (250 per rank; 0.97 for compress). The ghost
// shells that make small sub-domains slow depend on the particles per
// sub-domain, not on N, so the 1000 per rank of the measured gain is kept
// at every rank count: N = 1999 runs on 1 rank, 2000 on 2, 10 000 on 10.
inline constexpr double kParticlesPerRank = 1000.0;

// Throws stages::ParamError naming both recipe parameters unless
// section[name] is a multiple of section[base] (zero counts as one: "never").
void require_multiple_of(const nlohmann::json& section, const std::string& section_name,
                         const std::string& name, const std::string& base);

// The fewest particles a LAMMPS stage runs with. Below it a "packing" is a
// few spheres in a cell of their own size: the exit criteria are
// meaningless and the run only uses up max_steps (docs/recipes.md).
inline constexpr std::uint64_t kMinParticles = 10;

// Throws StageFailure when `count` is below kMinParticles.
void require_min_particles(std::uint64_t count, const std::string& stage);

}  // namespace ppipe::lammps
