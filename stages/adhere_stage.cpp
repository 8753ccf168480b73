#include "stages/adhere_stage.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stages/lammps/lammps_stage_params.h"
#include "stages/lammps_protocols.h"
#include "stages/lammps/lammps_stage_results.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps_stage_io.h"
#include "stages/physics/adhesion_release.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/physics/random_stream.h"

namespace ppipe::stages {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSection = "adhesion";

// The stage exists only to run adhesion; the interval rule as in compress.
void check_section(const json& section) {
  if (!section.at("enabled").get<bool>()) {
    throw ParamError({"adhesion.enabled"},
                     "adhesion.enabled is false, yet the recipe asks for output adhere");
  }
  lammps::require_multiple_of(section, kSection, "checkpoint_interval", "check_interval");
  lammps::require_multiple_of(section, kSection, "change_window", "check_interval");
}

lammps::DriverControl adhesion_control(const json& section, const ParticleState& packed,
                                       double surface_energy, const StageContext& context,
                                       const fs::path& run_dir) {
  lammps::DriverControl c = lammps_stage_control("adhere", section, packed, context, run_dir);
  c.contact = lammps::contact_settings_from(section, lammps::ContactModel::Jkr);
  c.contact.surface_energy = surface_energy;
  c.barostat.enabled = false;
  // One timestep for the whole stage, from the speeds after the release.
  c.timestep.initial_steps = 0;
  c.timestep.initial_max_speed = 0.0;
  c.timestep.initial_fraction = c.timestep.fraction;
  c.timestep.update_interval = 0;
  c.timestep.min_resolved_relative_overlap =
      adhesion_equilibrium_relative_overlap(surface_energy, c.contact.youngs_modulus,
                                            c.contact.poisson_ratio, c.timestep.smallest_diameter);
  c.exit.combine = section.at("exit_when").get<std::string>() == "any" ? lammps::Combination::Any
                                                                       : lammps::Combination::All;
  c.exit.criteria = {
      {lammps::Criterion::ZeroContactFraction, section.at("zero_contact_tolerance").get<double>()},
      {lammps::Criterion::RattlerFractionChange,
       section.at("rattler_change_tolerance").get<double>()},
      {lammps::Criterion::CoordinationChange,
       section.at("coordination_change_tolerance").get<double>()}};
  c.change_window = section.at("change_window").get<std::int64_t>();
  return c;
}

}  // namespace

double adhesion_surface_energy(const json& section) {
  if (!section.at("surface_energy").is_null()) return section.at("surface_energy").get<double>();
  const double e = section.at("youngs_modulus").get<double>();
  const double nu = section.at("poisson_ratio").get<double>();
  const double modulus = section.at("surface_energy_modulus").get<std::string>() == "effective"
                             ? physics::effective_modulus_of_like_pair(e, nu)
                             : e;
  return physics::surface_energy_for_relative_overlap(
      modulus, section.at("equilibrium_relative_overlap").get<double>());
}

double adhesion_equilibrium_relative_overlap(double surface_energy, double youngs_modulus,
                                             double poisson_ratio, double smallest_diameter) {
  const double radius = 0.5 * smallest_diameter;
  // R* -> r: a smallest sphere on a much larger one, the worst case of
  // Eq. A.1's bound (two smallest spheres, R* = r/2, reach 2^(-1/3) of it).
  const physics::JkrContact pair{
      .surface_energy = surface_energy,
      .effective_radius = radius,
      .effective_modulus = physics::effective_modulus_of_like_pair(youngs_modulus, poisson_ratio)};
  return physics::jkr_equilibrium_overlap(pair) / radius;
}

AdhereStage::AdhereStage() {
  spec_.name = "adhere";
  // 2: every run passes through its own checkpoints (bit-identical resume);
  // ppipe/jkr runs under `neighbor multi` (was bin), so the force sums run in
  // another order and trajectories differ at round-off.
  // 3: ppipe/jkr's contact radius in closed form (was a Newton iteration);
  // forces differ at round-off (~1e-15, up to ~1e-12 near tear-off).
  // 4: the monitor's bonded pairs come from ppipe/jkr's contact memory (a
  // pair within delta_c that never touched pulled in the recorded C and
  // virial pressure, though the style applies no force to it); the
  // trajectory and the exit decisions are unchanged, the time series is not;
  // the time series records the pruned network's isostatic excess too.
  // 5: the timestep resolves at least the JKR equilibrium overlap of the
  // smallest pair; a packing with nothing to release took its dt from
  // compress's far smaller overlaps and lost atoms (docs/stability.md). Runs
  // whose release speed already bound the dt are unchanged.
  // 6: run.h5's time series records the contacts between small and large
  // particles and each component's particles by contact number at every
  // check (Figs. 4.4, 4.5, 4.7b); the run itself is unchanged.
  spec_.version = 6;
  spec_.section = kSection;
  spec_.summary = "JKR adhesion (NVE, fixed cell) until the zero-contact particles have settled";
  spec_.inputs = {"compress"};
  spec_.provides = {"adhere"};
  // Only for the direction of a released particle that is exactly at rest.
  spec_.uses_seed = true;
  spec_.tool_identity = kLammpsToolIdentity;
  // The fit over N = 200 ... 10 000 (docs/performance.md, "The full study"):
  // adhesion ends after 50 000-60 000 steps at every N.
  spec_.cost.cpu_seconds = [](double n) { return 0.0233 * std::pow(n, 1.02); };
  spec_.cost.ranks_param = "mpi_ranks";
  spec_.cost.particles_per_rank = lammps::kParticlesPerRank;
  spec_.params = {
      {.name = "enabled",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "run the adhesion stage; false: tessellation and analysis take the compress output",
       .affects_result = false},
  };
  const auto material = lammps::contact_material_params();
  spec_.params.insert(spec_.params.end(), material.begin(), material.end());
  const std::vector<ParamSpec> own = {
      {.name = "surface_energy",
       .type = ParamType::Float,
       .min = 0.0,
       .unit = "lj",
       .doc = "JKR surface energy gamma; absent: from equilibrium_relative_overlap by Eq. A.1"},
      {.name = "equilibrium_relative_overlap",
       .type = ParamType::Float,
       .default_value = 1e-2,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "eps of Eq. A.1: gamma = M/2 (eps / 3.094)^(3/2)"},
      {.name = "surface_energy_modulus",
       .type = ParamType::String,
       .default_value = "effective",
       .choices = {"effective", "youngs"},
       .doc = "M in Eq. A.1: 'effective' = E* as derived (gamma = 2.297e-4 for E = 5: the "
              "largest relative overlap after adhesion is the design 1e-2, as Fig. A.4), "
              "'youngs' = E as the authors' scripts (twice that gamma; overlaps to 1.6e-2)"},
      {.name = "release_speed_factor",
       .type = ParamType::Float,
       .default_value = 10.0,
       .min = 0.0,
       .doc = "zero-contact particles move at factor v_s / sqrt(3) (Sec. 3.1, Appendix A.2: 10)"},
      {.name = "release_scaling",
       .type = ParamType::String,
       .default_value = "each",
       .choices = {"each", "shared_maximum"},
       .doc = "'each': every released particle at the release speed (the scripts); "
              "'shared_maximum': v scaled by speed / v_max of the released (Sec. 3.1's formula)"},
      {.name = "timestep_fraction",
       .type = ParamType::Float,
       .default_value = 10.0,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "T of Eq. 3.1 at the largest speed after the release; fixed for the stage"},
      {.name = "resolve_contact_stiffness",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "as compression.resolve_contact_stiffness"},
      {.name = "zero_contact_tolerance",
       .type = ParamType::Float,
       .default_value = 0.01,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "exit criterion: fraction of particles without a contact below this"},
      {.name = "rattler_change_tolerance",
       .type = ParamType::Float,
       .default_value = 0.01,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "exit criterion: relative change of the fraction with < 4 contacts over "
              "change_window steps"},
      {.name = "coordination_change_tolerance",
       .type = ParamType::Float,
       .default_value = 0.01,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "exit criterion: relative change of Z = 2M/N over change_window steps"},
      {.name = "change_window",
       .type = ParamType::Int,
       .default_value = 25000,
       .min = 0.0,
       .unit = "steps",
       .doc = "the change criteria compare a check with the one this many steps before (a "
              "multiple of check_interval; the thesis: its check interval, 25 000), so that "
              "checking more often does not weaken them"},
      {.name = "exit_when",
       .type = ParamType::String,
       .default_value = "all",
       .choices = {"all", "any"},
       .doc = "end when all three criteria hold, or when any one does"},
  };
  spec_.params.insert(spec_.params.end(), own.begin(), own.end());
  const auto control = lammps::run_control_params(
      3e-2,
      "physically invalid if a contact's overlap over the smaller radius exceeds this at the "
      "end. With the scripts' gamma one adhesive contact of a fine on a large sphere rests at "
      "up to 4^(1/3) eps = 1.59e-2 (Appendix A.1), and a fine held by several is pressed "
      "further: 3e-2 is about twice that bound (1e-2 would fail most adhesive packings)");
  spec_.params.insert(spec_.params.end(), control.begin(), control.end());
  spec_.tables = {lammps::exit_criteria_table(spec_.name)};
  spec_.preset_param = kProtocolParam;
  spec_.presets = adhesion_protocols();
  spec_.params.insert(spec_.params.begin() + 1, protocol_param(spec_.presets));  // after `enabled`
  spec_.validate = [](const json& scene_params) { check_section(scene_params.at(kSection)); };
  spec_.min_particles = lammps::kMinParticles;
}

StageResult AdhereStage::run(const StageContext& context) const {
  const json& section = context.params.at(kSection);
  check_section(section);
  const fs::path compressed = context.input("compress");
  const ParticleState packed = read_particle_state(compressed / kParticleFileName);
  lammps::require_min_particles(packed.size(), "adhere");
  lammps::RunFinalState after_compression;
  try {
    after_compression = lammps::read_run_final_state(compressed / lammps::kRunFileName);
  } catch (const std::runtime_error& e) {
    throw StageFailure(e.what());
  }
  if (after_compression.size() != packed.size()) {
    throw StageFailure("the compress output's particles.h5 and run.h5 differ in size");
  }

  // Appendix A.1: gamma, the sticking-velocity bound of the largest sphere,
  // and the release speed of Sec. 3.1.
  const double gamma = adhesion_surface_energy(section);
  const double e_star = physics::effective_modulus_of_like_pair(
      section.at("youngs_modulus").get<double>(), section.at("poisson_ratio").get<double>());
  const double max_radius = 0.5 * *std::max_element(packed.diameters.begin(), packed.diameters.end());
  const double sticking_bound = physics::sticking_velocity_lower_bound(gamma, max_radius, e_star);
  const double speed = physics::adhesion_release_speed(
      gamma, max_radius, e_star, section.at("release_speed_factor").get<double>());
  std::vector<std::array<double, 3>> velocities = after_compression.velocities;
  physics::RandomStream stream(context.seed);
  const std::size_t released = physics::release_zero_contact_particles(
      velocities, after_compression.contact_counts, speed,
      section.at("release_scaling").get<std::string>() == "each"
          ? physics::ReleaseScaling::EachParticle
          : physics::ReleaseScaling::SharedMaximum,
      stream);

  ParticleState start = packed;
  start.positions = after_compression.positions;  // with their image flags, unwrapped-consistent
  const fs::path run_dir = context.checkpoint_dir;
  fs::create_directories(run_dir);
  lammps::write_lammps_data_file(
      run_dir / kLammpsStartDataName,
      lammps_start_state(start, velocities, after_compression.images),
      fmt::format("ppipe adhere start state (compressed; {} zero-contact particles released)",
                  released));
  const lammps::DriverControl control = adhesion_control(section, packed, gamma, context, run_dir);
  const json summary = lammps::run_lammps_driver(
      control, lammps_stage_ranks(section, packed.size()),
      context.report_progress);

  StageResult result = finish_lammps_stage(summary, packed, run_dir, context);
  result.add("surface_energy", gamma, "lj energy/area");
  result.add("sticking_velocity_bound", sticking_bound, "lj velocity");
  result.add("release_speed", speed, "lj velocity");
  result.add("released_particles", static_cast<double>(released), "particles");
  return result;
}

}  // namespace ppipe::stages
