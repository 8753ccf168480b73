#include "stages/compress_stage.h"

#include <fmt/format.h>

#include <cmath>

#include "stages/geometry/periodic_cell.h"
#include "stages/lammps/lammps_stage_params.h"
#include "stages/lammps_protocols.h"
#include "stages/lammps/lammps_stage_results.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps_stage_io.h"
#include "stages/particle_artifact.h"

namespace ppipe::stages {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kSection = "compression";

// What the schema's ranges cannot say. The driver acts only at checks, so
// what happens between them cannot be scheduled: these intervals must fall
// on checks.
void check_section(const json& section) {
  for (const char* name : {"initial_steps", "timestep_update_interval", "checkpoint_interval"}) {
    lammps::require_multiple_of(section, kSection, name, "check_interval");
  }
  // A limit below 1 would shorten dt at every update of a moving cell.
  const double unsettled = section.at("timestep_growth_limit_unsettled").get<double>();
  if (unsettled != 0.0 && unsettled < 1.0) {
    throw ParamError({std::string(kSection) + ".timestep_growth_limit_unsettled"},
                     fmt::format("{}.timestep_growth_limit_unsettled = {} must be 0 (off) or at "
                                 "least 1",
                                 kSection, unsettled));
  }
}

}  // namespace

void apply_compression_section(const json& section, lammps::DriverControl& c) {
  // These three lammps_stage_control sets as well; here too, so that the
  // protocol tests can drive the driver from a section alone.
  lammps::apply_run_control(section, c);
  c.timestep.fraction = section.at("timestep_fraction").get<double>();
  c.timestep.resolve_contact_stiffness = section.at("resolve_contact_stiffness").get<bool>();
  c.contact = lammps::contact_settings_from(section, lammps::ContactModel::Hertz);
  c.barostat.enabled = true;
  c.barostat.pressure = section.at("pressure").get<double>();
  c.barostat.damping_time = section.at("pressure_damping").get<double>();
  c.barostat.temperature = section.at("barostat_temperature").get<double>();
  c.barostat.drag = section.at("barostat_drag").get<double>();
  c.barostat.precompression_factor = section.at("precompression_pressure_factor").get<double>();
  c.neighbor.max_skin = section.at("neighbor_skin_max").get<double>();
  c.timestep.initial_fraction = section.at("initial_timestep_fraction").get<double>();
  c.timestep.initial_steps = section.at("initial_steps").get<std::int64_t>();
  c.timestep.initial_max_speed = section.at("initial_max_speed").get<double>();
  c.timestep.update_interval = section.at("timestep_update_interval").get<std::int64_t>();
  c.timestep.max_growth_per_update = section.at("timestep_growth_limit").get<double>();
  c.timestep.unsettled_growth_per_update =
      section.at("timestep_growth_limit_unsettled").get<double>();
  c.timestep.settled_volume_change = section.at("settled_volume_change").get<double>();
  c.exit.combine = lammps::Combination::All;
  c.exit.criteria = {
      {lammps::Criterion::Cundall, section.at("cundall_tolerance").get<double>()},
      {lammps::Criterion::PressureRatio, section.at("pressure_ratio_tolerance").get<double>()}};
}

CompressStage::CompressStage() {
  spec_.name = "compress";
  // 3: the time series (and the results) record the rattler-pruned
  // network's isostatic excess at every check (docs/analysis.md).
  // 4: ... and the contacts between small and large particles and each
  // component's particles by contact number (stages/lammps/contact_classes.h).
  spec_.version = 4;
  spec_.section = kSection;
  spec_.summary = "NPH compression with frictionless Hertz contacts until C and PR are small";
  spec_.inputs = {"place"};
  spec_.provides = {"compress"};
  // Deterministic given the placement: the atoms start at rest (ptemp
  // stands in for their temperature), so no random numbers are drawn.
  spec_.uses_seed = false;
  spec_.tool_identity = kLammpsToolIdentity;
  // The fit over N = 200 ... 10 000 (docs/performance.md, "The full study"):
  // more steps as N grows, hence the exponent above 1.
  spec_.cost.cpu_seconds = [](double n) { return 0.0113 * std::pow(n, 1.24); };
  spec_.cost.ranks_param = "mpi_ranks";
  spec_.cost.particles_per_rank = lammps::kParticlesPerRank;
  spec_.params = lammps::contact_material_params();
  const std::vector<ParamSpec> own = {
      {.name = "pressure",
       .type = ParamType::Float,
       .default_value = 1e-6,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj pressure",
       .doc = "external pressure P of the barostat on x, y, z; the tilts are held at 0 (Sec. "
              "3.1)"},
      {.name = "pressure_damping",
       .type = ParamType::Float,
       .default_value = 1e4,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj time",
       .doc = "barostat damping time Pdamp (Sec. 3.1; cell inertia, Eq. 2.20)"},
      {.name = "barostat_temperature",
       .type = ParamType::Float,
       .default_value = 1e-5,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj",
       .doc = "ptemp: the temperature in the barostat's mass, needed as the atoms start at rest"},
      {.name = "barostat_drag",
       .type = ParamType::Float,
       .default_value = 0.0,
       .min = 0.0,
       .doc = "drag factor of fix nph on the barostat (LAMMPS fix nh `drag`; 0: none, the "
              "thesis): damps the cell's oscillation about the jammed volume"},
      {.name = "neighbor_skin_max",
       .type = ParamType::Float,
       .default_value = 0.0,
       .min = 0.0,
       .max = 10.0,
       .unit = "d_min",
       .doc = "while the cell collapses, the neighbour skin widens so that a list rebuild is "
              "due about every 20 steps, up to this (a ppipe addition; 0 or at most "
              "neighbor_skin: the skin stays neighbor_skin, the thesis). The forces are the "
              "same with any skin; at N = 1e5 a 2 d_min skin ran the collapse 2.3 times as "
              "fast (docs/performance.md, \"Scale\")"},
      {.name = "precompression_pressure_factor",
       .type = ParamType::Float,
       .default_value = 1.0,
       .min = 1.0,
       .max = 1e4,
       .doc = "staged compression (a ppipe addition): first at this multiple of P until the "
              "exit rule holds there, then on at P until it holds again (1: one stage, the "
              "thesis). Under P the settling is slow because the forces that rearrange the "
              "packing are small"},
      {.name = "initial_timestep_fraction",
       .type = ParamType::Float,
       .default_value = 40.0,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "T0: dt = Hertz collision time (Eq. 2.10) / T0 during the first initial_steps"},
      {.name = "initial_steps",
       .type = ParamType::Int,
       .default_value = 100000,
       .min = 0.0,
       .unit = "steps",
       .doc = "steps at T0 with the assumed initial_max_speed (a multiple of check_interval)"},
      {.name = "initial_max_speed",
       .type = ParamType::Float,
       .default_value = 0.5,
       .min = 0.0,
       .min_inclusive = false,
       .unit = "lj",
       .doc = "v_max assumed for the first timestep (the scripts: 1/2; the thesis text: 1)"},
      {.name = "timestep_fraction",
       .type = ParamType::Float,
       .default_value = 10.0,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "T of Eq. 3.1 after the initial steps (thesis: 10)"},
      {.name = "timestep_update_interval",
       .type = ParamType::Int,
       .default_value = 25000,
       .min = 0.0,
       .unit = "steps",
       .doc = "dt is recomputed from the current v_max this often (0: never)"},
      {.name = "timestep_growth_limit",
       .type = ParamType::Float,
       .default_value = 2.0,
       .min = 1.0,
       .doc = "an update may raise dt by at most this factor, so that the switch from T0 to T "
              "during the cell's collapse cannot jump it (1e9: the scripts' unlimited schedule)"},
      {.name = "timestep_growth_limit_unsettled",
       .type = ParamType::Float,
       .default_value = 0.0,
       .min = 0.0,
       .doc = "while the cell still moves (its volume ranged by more than "
              "settled_volume_change over the update interval), an update may raise dt by at "
              "most this instead of timestep_growth_limit (a ppipe addition; 0: off, the "
              "thesis). Eq. 3.1 sees slow particles in a swinging cell and would lengthen dt "
              "until the cell comes back (docs/stability.md, finding 2)"},
      {.name = "settled_volume_change",
       .type = ParamType::Float,
       .default_value = 0.02,
       .min = 0.0,
       .max = 1.0,
       .doc = "the relative range of the cell volume over an update interval below which the "
              "cell counts as settled for timestep_growth_limit_unsettled"},
      {.name = "resolve_contact_stiffness",
       .type = ParamType::Bool,
       .default_value = true,
       .doc = "let Eq. 3.1 use at least the impact speed whose Hertz collision reaches the "
              "largest relative overlap, so a packing at rest keeps a timestep that resolves "
              "its contacts"},
      {.name = "cundall_tolerance",
       .type = ParamType::Float,
       .default_value = 0.01,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "exit once the Cundall parameter C (Eq. 3.2) is below this"},
      {.name = "pressure_ratio_tolerance",
       .type = ParamType::Float,
       .default_value = 0.001,
       .min = 0.0,
       .min_inclusive = false,
       .doc = "... and the kinetic pressure ratio PR (Eq. 3.3) below this"},
  };
  spec_.params.insert(spec_.params.end(), own.begin(), own.end());
  const auto control = lammps::run_control_params(
      1e-2, "physically invalid if a contact's overlap over the smaller radius exceeds this when "
            "the exit rule holds (Sec. 3.1 / Appendix A.3: 1e-2)");
  spec_.params.insert(spec_.params.end(), control.begin(), control.end());
  spec_.tables = {lammps::exit_criteria_table(spec_.name)};
  spec_.preset_param = kProtocolParam;
  spec_.presets = compression_protocols();
  spec_.params.insert(spec_.params.begin(), protocol_param(spec_.presets));
  spec_.validate = [](const json& scene_params) { check_section(scene_params.at(kSection)); };
  spec_.min_particles = lammps::kMinParticles;
}

StageResult CompressStage::run(const StageContext& context) const {
  const json& section = context.params.at(kSection);
  check_section(section);  // the recipe loader checked it too; a stage stands on its own
  const ParticleState placed = read_particle_state(context.input("place") / kParticleFileName);
  lammps::require_min_particles(placed.size(), "compress");
  const fs::path run_dir = context.checkpoint_dir;
  fs::create_directories(run_dir);
  lammps::write_lammps_data_file(run_dir / kLammpsStartDataName,
                                 lammps_start_state(placed, {}, {}),
                                 "ppipe compress start state (placement, at rest)");
  lammps::DriverControl control =
      lammps_stage_control("compress", section, placed, context, run_dir);
  apply_compression_section(section, control);
  const json summary = lammps::run_lammps_driver(
      control, lammps_stage_ranks(section, placed.size()),
      context.report_progress);
  return finish_lammps_stage(summary, placed, run_dir, context);
}

}  // namespace ppipe::stages
