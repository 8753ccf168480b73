// The control file that a LAMMPS stage hands to the driver executable
// `ppipe-lammps` (control.json in the stage's run folder). It says what to
// simulate in physical terms; the driver turns it into LAMMPS input lines
// (lammps_input.h), so the stages never write LAMMPS syntax themselves.
//
// Format version 1, JSON object:
//   format                 1
//   phase                  "compress" | "adhere" (names, logs)
//   run_identity           the stage key; checkpoints of another identity
//                          in the folder are ignored
//   artifact_stage, artifact_stage_version
//                          written with run_identity into run.h5's
//                          attributes (store/hdf5_artifact.h)
//   start_data             LAMMPS data file of the initial state
//   run_dir                checkpoints, progress.txt, outcome.json, output
//   atom_types             number of atom types in the data file
//   contact                {model: "hertz"|"jkr", youngs_modulus,
//                           poisson_ratio, restitution, damping_map:
//                           "tsuji"|"tsuji/exact", surface_energy}
//   barostat               {enabled, pressure, damping_time, temperature, drag,
//                           precompression_factor}
//   neighbor               {skin, max_skin, collection_upper_diameters: [...],
//                           style: "multi"|"bin"}
//   timestep               TimestepSchedule (timestep_schedule.h)
//   exit                   ExitRule (exit_criteria.h)
//   guards                 {max_relative_overlap: of the final state,
//                           unstable_relative_overlap: at any check}
//   check_interval         steps between analyses (time series, exit checks)
//   checkpoint_interval    steps between restart files (0: none)
//   max_steps              the run fails (physically invalid) beyond it
//   min_contacts           contacts that make a non-rattler (4)
//   watch_pid              stop if this process is gone (0: do not watch)
//   expected_ranks         the MPI job's size the stage started (optional;
//                          0: not checked)
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stages/lammps/contact_force_model.h"
#include "stages/lammps/exit_criteria.h"
#include "stages/lammps/timestep_schedule.h"

namespace ppipe::lammps {

inline constexpr int kDriverControlFormat = 1;

struct BarostatSettings {
  bool enabled = false;
  double pressure = 1e-6;     // P, on x, y, z; the tilts are held at 0
  double damping_time = 1e4;  // Pdamp
  double drag = 0.0;           // fix nh's drag on the barostat (0: none, the thesis)
  double temperature = 1e-5;  // ptemp: the atoms start at rest
  // A staged compression: first at this multiple of P until the exit rule
  // holds there, then at P until it holds again (1: one stage, the thesis).
  double precompression_factor = 1.0;
};

// `multi` (collections by size, Appendix B.2) is what the stages run; `bin`
// (one bin size for all) is kept for comparing the two on the same input
// (tools/bench/adhesion_neighbor_bench.sh, the tests of ppipe/jkr).
enum class NeighborStyle { Multi, Bin };

struct NeighborSettings {
  double skin = 0.5;
  // > skin: the skin widens while the cell collapses, up to this
  // (neighbor_skin_rule.h); otherwise it stays `skin`.
  double max_skin = 0.0;
  std::vector<double> collection_upper_diameters;  // Appendix B.2, ascending
  NeighborStyle style = NeighborStyle::Multi;
};

struct DriverControl {
  std::string phase;
  std::string run_identity;
  std::string artifact_stage;
  int artifact_stage_version = 0;
  std::filesystem::path start_data;
  std::filesystem::path run_dir;
  int atom_types = 1;
  ContactSettings contact;
  BarostatSettings barostat;
  NeighborSettings neighbor;
  TimestepSchedule timestep;
  ExitRule exit;
  double max_relative_overlap = 1e-2;      // the result's contacts
  double unstable_relative_overlap = 0.1;  // any check: the dynamics blew up
  std::int64_t check_interval = 25000;
  // The change criteria (rattler fraction, Z) compare a check with the one
  // this many steps before it (0: the previous check), so that checking more
  // often does not weaken them: a change of 1 % over 25 000 steps is a
  // change over 25 000 steps whether there were checks in between or not.
  std::int64_t change_window = 0;
  std::int64_t checkpoint_interval = 100000;
  std::int64_t max_steps = 8000000;
  int min_contacts = 4;
  int watch_pid = 0;
  // A launcher without MPI wiring (srun with the plug-in `none`) starts K
  // independent one-rank drivers, which would all write the same files:
  // the driver refuses to start unless its MPI job has this many ranks.
  int expected_ranks = 0;
};

nlohmann::json to_json(const DriverControl& control);
// Throws std::runtime_error naming the field when something is missing or
// out of range.
DriverControl driver_control_from_json(const nlohmann::json& json);

void write_driver_control(const std::filesystem::path& file, const DriverControl& control);
DriverControl read_driver_control(const std::filesystem::path& file);

// Files in the run folder.
inline constexpr const char* kControlFileName = "control.json";
inline constexpr const char* kProgressFileName = "progress.txt";
inline constexpr const char* kOutcomeFileName = "outcome.json";
inline constexpr const char* kDriverLogFileName = "lammps.log";

}  // namespace ppipe::lammps
