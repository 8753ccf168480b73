#include "stages/lammps/lammps_stage_params.h"

#include <fmt/format.h>

namespace ppipe::lammps {

using stages::ParamSpec;
using stages::ParamType;

std::vector<ParamSpec> contact_material_params() {
  return {
      {"youngs_modulus", ParamType::Float, 5.0, 0.0, false, std::nullopt, true, {}, "lj",
       "Young's modulus E (Sec. 3.1: 5, so that relative overlaps stay below 1e-2 at P = 1e-6)"},
      {"poisson_ratio", ParamType::Float, 0.0, 0.0, true, 0.5, false, {}, "",
       "Poisson ratio nu; E* = E / (2 (1 - nu^2))"},
      {"restitution", ParamType::Float, 0.1, 0.0, false, 1.0, true, {}, "",
       "nominal restitution e of the Tsuji damping; with damping_map tsuji (Eq. 2.9, as "
       "LAMMPS and the thesis) 0.1 realises 0.235 (docs/contact-models.md)"},
      {"damping_map", ParamType::String, "tsuji", std::nullopt, true, std::nullopt, true,
       {"tsuji", "tsuji/exact"}, "",
       "e to damping factor: 'tsuji' = thesis Eq. 2.9; 'tsuji/exact' realises e exactly "
       "(project pair style ppipe/jkr)"},
  };
}

std::vector<ParamSpec> run_control_params(double default_max_relative_overlap,
                                          const std::string& overlap_doc) {
  return {
      {"neighbor_skin", ParamType::Float, 0.5, 0.0, false, std::nullopt, true, {}, "d_min",
       "neighbour-list skin (`neighbor SKIN multi`; the authors' scripts: 0.5)"},
      // At most 2^31 - 1: LAMMPS's `run N` and `thermo N` take an int.
      {"check_interval", ParamType::Int, 25000, 1.0, true, 2147483647.0, true, {}, "steps",
       "steps between analyses: time-series row, guards and exit checks (thesis: 25000)"},
      {"max_steps", ParamType::Int, 8000000, 1.0, true, std::nullopt, true, {}, "steps",
       "the stage is physically invalid if its exit rule has not held by then (scripts: 8e6)"},
      {"max_relative_overlap", ParamType::Float, default_max_relative_overlap, 0.0, false,
       std::nullopt, true, {}, "", overlap_doc},
      {"unstable_relative_overlap", ParamType::Float, 0.1, 0.0, false, std::nullopt, true, {}, "",
       "physically invalid (simulation unstable) once any contact's overlap over the smaller "
       "radius exceeds this at a check; collisions on the way may pass max_relative_overlap"},
      {"checkpoint_interval", ParamType::Int, 100000, 0.0, true, std::nullopt, true, {},
       "steps",
       "steps between restart files in the staging folder (a multiple of check_interval; 0: "
       "none); a rerun continues from the newest. In the key: every run passes through its "
       "own checkpoints, so that a resumed run is bit-identical to an uninterrupted one"},
      {"mpi_ranks", ParamType::Int, 1, 1.0, true, 4096.0, true, {}, "ranks",
       "MPI ranks for LAMMPS (mpirun -np K when > 1; $PPIPE_MPI_RANKS overrides); speed only",
       false},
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

int mpi_ranks_from(const nlohmann::json& section) { return section.at("mpi_ranks").get<int>(); }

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
