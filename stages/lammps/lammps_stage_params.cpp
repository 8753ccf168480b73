#include "stages/lammps/lammps_stage_params.h"

#include <fmt/format.h>

namespace ppipe::lammps {

using stages::ParamSpec;
using stages::ParamType;

std::vector<ParamSpec> contact_material_params() {
  return {
      {.name = "youngs_modulus",
       .type = ParamType::Float,
       .default_value = 5.0,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj",
       .doc = "Young's modulus E (Sec. 3.1: 5, so that relative overlaps stay below 1e-2 at P = "
              "1e-6)"},
      {.name = "poisson_ratio",
       .type = ParamType::Float,
       .default_value = 0.0,
       .min = 0.0,
       .max = 0.5,
       .max_inclusive = false,
       .doc = "Poisson ratio nu; E* = E / (2 (1 - nu^2))"},
      {.name = "restitution",
       .type = ParamType::Float,
       .default_value = 0.1,
       .min = 0.0,
       .min_inclusive = false,
       .max = 1.0,
       .doc = "nominal restitution e of the Tsuji damping; with damping_map tsuji (Eq. 2.9, as "
              "LAMMPS and the thesis) 0.1 realises 0.235 (docs/contact-models.md)"},
      {.name = "damping_map",
       .type = ParamType::String,
       .default_value = "tsuji",
       .choices = {"tsuji", "tsuji/exact"},
       .doc = "e to damping factor: 'tsuji' = thesis Eq. 2.9; 'tsuji/exact' realises e exactly "
              "(project pair style ppipe/jkr)"},
  };
}

std::vector<ParamSpec> run_control_params(double default_max_relative_overlap,
                                          const std::string& overlap_doc) {
  return {
      {.name = "neighbor_skin",
       .type = ParamType::Float,
       .default_value = 0.5,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "d_min",
       .doc = "neighbour-list skin (`neighbor SKIN multi`; the authors' scripts: 0.5)"},
      // At most 2^31 - 1: LAMMPS's `run N` and `thermo N` take an int.
      {.name = "check_interval",
       .type = ParamType::Int,
       .default_value = 25000,
       .min = 1.0,
       .max = 2147483647.0,
       .unit = "steps",
       .doc = "steps between analyses: time-series row, guards and exit checks (thesis: 25000)"},
      {.name = "max_steps",
       .type = ParamType::Int,
       .default_value = 8000000,
       .min = 1.0,
       .unit = "steps",
       .doc = "the stage is physically invalid if its exit rule has not held by then (scripts: "
              "8e6)"},
      {.name = "max_relative_overlap",
       .type = ParamType::Float,
       .default_value = default_max_relative_overlap,
       .min = 0.0,
       .min_inclusive = false,
       .doc = overlap_doc},
      {.name = "unstable_relative_overlap",
       .type = ParamType::Float,
       .default_value = 0.1,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "physically invalid (simulation unstable) once any contact's overlap over the "
              "smaller radius exceeds this at a check; collisions on the way may pass "
              "max_relative_overlap"},
      {.name = "checkpoint_interval",
       .type = ParamType::Int,
       .default_value = 100000,
       .min = 0.0,
       .unit = "steps",
       .doc = "steps between restart files in the staging folder (a multiple of check_interval; "
              "0: none); a rerun continues from the newest. In the key: every run passes "
              "through its own checkpoints, so that a resumed run is bit-identical to an "
              "uninterrupted one"},
      {.name = "mpi_ranks",
       .type = ParamType::Int,
       .default_value = "auto",
       .min = 1.0,
       .max = 4096.0,
       .words = {"auto"},
       .unit = "ranks",
       .doc = "MPI ranks for LAMMPS (mpirun or srun with K ranks when > 1); auto: one rank per "
              "1000 particles, at most the -j slots, the Slurm job size and "
              "execution.max_mpi_ranks; $PPIPE_MPI_RANKS overrides; speed only",
       .affects_result = false},
  };
}

ContactSettings contact_settings_from(const nlohmann::json& section, ContactModel model) {
  ContactSettings c;
  c.model = model;
  c.youngs_modulus = section.at("youngs_modulus").get<double>();
  c.poisson_ratio = section.at("poisson_ratio").get<double>();
  c.restitution = section.at("restitution").get<double>();
  c.exact_damping_map = section.at("damping_map").get<std::string>() == "tsuji/exact";
  return c;
}

void apply_run_control(const nlohmann::json& section, DriverControl& control) {
  control.neighbor.skin = section.at("neighbor_skin").get<double>();
  control.check_interval = section.at("check_interval").get<std::int64_t>();
  control.max_steps = section.at("max_steps").get<std::int64_t>();
  control.max_relative_overlap = section.at("max_relative_overlap").get<double>();
  control.unstable_relative_overlap = section.at("unstable_relative_overlap").get<double>();
  control.checkpoint_interval = section.at("checkpoint_interval").get<std::int64_t>();
}

void require_multiple_of(const nlohmann::json& section, const std::string& section_name,
                         const std::string& name, const std::string& base) {
  const auto value = section.at(name).get<std::int64_t>();
  const auto step = section.at(base).get<std::int64_t>();
  if (step > 0 && value % step != 0) {
    throw stages::ParamError({section_name + "." + name, section_name + "." + base},
                             fmt::format("{0}.{1} = {2} must be a multiple of {0}.{3} = {4}",
                                         section_name, name, value, base, step));
  }
}

void require_min_particles(std::uint64_t count, const std::string& stage) {
  if (count < kMinParticles) {
    throw stages::StageFailure(fmt::format("{} needs at least {} particles; the packing has {}",
                                           stage, kMinParticles, count));
  }
}

}  // namespace ppipe::lammps
