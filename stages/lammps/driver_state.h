// What the driver knows about a run beyond LAMMPS's own state: the time
// series so far, the timestep in force, the previous check's values (for
// the "change" criteria) and the attempts before this one. It is saved
// beside every restart file (checkpoint_files.h), so that a resumed run
// continues its series and its exit logic where the last one stopped.
#pragma once

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stages/lammps/exit_criteria.h"

namespace ppipe::lammps {

// One row of the time series, written every check_interval steps.
struct TimeSeriesRow {
  std::int64_t step = 0;
  double time = 0.0;      // simulated time since the start of the stage
  double timestep = 0.0;  // dt of the steps that led here
  double packing_fraction = 0.0;
  double mean_coordination = 0.0;        // Z = 2M/N
  double nonrattler_coordination = 0.0;  // Z_nr
  double rattler_fraction = 0.0;
  double zero_contact_fraction = 0.0;
  double cundall = 0.0;          // Eq. 3.2
  double pressure_ratio = 0.0;   // Eq. 3.3, with LAMMPS's pressure
  double pressure = 0.0;         // LAMMPS thermo `press`
  double virial_pressure = 0.0;  // Eq. 2.19 from the project's contact list
  double kinetic_energy = 0.0;   // total, translational
  double max_speed = 0.0;
  double max_relative_overlap = 0.0;
  double contacts = 0.0;          // M
  double bonded_pairs = 0.0;      // JKR pairs bonded beyond contact
  // PackingAnalysis::isostatic_excess: whether the packing at this check
  // is rigid (>= 0) rather than near Z_nr = 6 (docs/analysis.md).
  double isostatic_excess = 0.0;
  // Contacts between small and large particles (contact_classes.h, Fig. 4.4).
  double contacts_small_small = 0.0;
  double contacts_small_large = 0.0;
  double contacts_large_large = 0.0;
  double neighbor_skin = 0.0;  // of the steps that led here (neighbor_skin_rule.h)
  std::array<double, 9> box_h{};  // row-major, Eq. 2.16
  // components x kContactNumberBins particles by contact number
  // (contact_classes.h; Figs. 4.5, 4.7b), row-major.
  std::vector<std::int32_t> contact_numbers;
};

// The cell's volume at a row: det H of the upper-triangular box_h.
double cell_volume(const TimeSeriesRow& row);

// The columns of the time series in run.h5, in this order (all but box_h).
const std::vector<std::string>& time_series_columns();
std::vector<double> time_series_values(const TimeSeriesRow& row);

nlohmann::json to_json(const TimeSeriesRow& row);
TimeSeriesRow time_series_row_from_json(const nlohmann::json& json);

struct DriverState {
  std::int64_t step = 0;
  double time = 0.0;
  double timestep = 0.0;
  std::vector<TimeSeriesRow> rows;
  std::vector<Criterion> satisfied;  // at the last check
  bool has_previous = false;         // the previous-check values below are set
  double previous_rattler_fraction = 0.0;
  double previous_mean_coordination = 0.0;
  double wall_seconds_before = 0.0;   // spent by earlier attempts
  double loop_seconds_before = 0.0;   // of which in LAMMPS runs
  double check_seconds_before = 0.0;  // ... in the driver's checks
  double checkpoint_seconds_before = 0.0;  // ... writing and reading checkpoints
  std::int64_t steps_run_before = 0;  // steps computed by earlier attempts
  int attempts_before = 0;
  std::int64_t resumed_from_step = -1;  // -1: this attempt started fresh
  // Whether any earlier attempt ran on another number of MPI ranks than the
  // one after it. A resume is bit-identical to an uninterrupted run only on
  // the same rank count; a result says when it is not.
  bool rank_count_changed = false;
  // In the first stage of a staged compression (precompression_factor > 1),
  // and the step at which the run went on at P (-1: not yet, or unstaged).
  bool precompressing = false;
  std::int64_t precompression_end_step = -1;
  int mpi_ranks = 1;  // of the attempt that wrote this state
};

nlohmann::json to_json(const DriverState& state);
DriverState driver_state_from_json(const nlohmann::json& json);

}  // namespace ppipe::lammps
