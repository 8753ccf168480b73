#include "stages/lammps/lammps_stage_results.h"

#include <cmath>
#include <vector>

#include "stages/lammps/driver_state.h"

namespace ppipe::lammps {

using nlohmann::json;
using stages::ColumnSpec;

stages::TableSpec exit_criteria_table(const std::string& stage) {
  return {stage + "_exit_criteria",
          {{"criterion", ColumnSpec::Type::Text, "",
            "cundall, pressure_ratio, zero_contact_fraction, rattler_fraction_change or "
            "coordination_change"},
           {"value", ColumnSpec::Type::Real, "", "its value at the last check (NULL: undefined)"},
           {"tolerance", ColumnSpec::Type::Real, "", "the run may end once value < tolerance"},
           {"satisfied", ColumnSpec::Type::Integer, "", "1 if value < tolerance at the end"},
           {"ended_stage", ColumnSpec::Type::Integer, "",
            "1 if this criterion ended the run (with 'all': the last to hold)"}},
          "the exit rule of the stage and how it ended"};
}

void add_run_results(const json& s, const std::string& stage, stages::StageResult& out) {
  // JSON (result.json) has no infinity: an undefined value (C without any
  // contact force, PR without pressure) is left out rather than stored.
  struct FiniteOnly {
    stages::StageResult& result;
    void add(const std::string& name, double value, const std::string& unit = "") {
      if (std::isfinite(value)) result.add(name, value, unit);
    }
    void add_row(const std::string& table, std::vector<json> row) {
      result.add_row(table, std::move(row));
    }
  } result{out};
  const TimeSeriesRow last = time_series_row_from_json(s.at("final"));
  result.add("steps", s.at("steps").get<double>(), "steps");
  result.add("simulated_time", s.at("time").get<double>(), "lj time");
  result.add("final_timestep", s.at("timestep").get<double>(), "lj time");
  result.add("wall_seconds", s.at("wall_seconds").get<double>(), "s");
  result.add("lammps_seconds", s.at("loop_seconds").get<double>(), "s");
  // The driver's own share of wall_seconds (docs/performance.md, "Scale").
  result.add("driver_check_seconds", s.value("check_seconds", 0.0), "s");
  result.add("driver_checkpoint_seconds", s.value("checkpoint_seconds", 0.0), "s");
  result.add("atom_steps_per_second", s.at("atom_steps_per_second").get<double>(), "1/s");
  result.add("mpi_ranks", s.at("mpi_ranks").get<double>(), "ranks");
  result.add("attempts", s.at("attempts").get<double>());
  result.add("resumed", s.at("resumed").get<bool>() ? 1.0 : 0.0);
  result.add("resumed_from_step", s.at("resumed_from_step").get<double>(), "steps");
  // 1: an attempt resumed a checkpoint written on another rank count, so the
  // result is a valid continuation but not the uninterrupted run's bytes.
  result.add("resumed_on_other_rank_count", s.at("rank_count_changed").get<bool>() ? 1.0 : 0.0);
  // The step at which a staged compression went on at P (-1: one stage).
  result.add("precompression_end_step", s.at("precompression_end_step").get<double>(), "steps");

  result.add("phi", last.packing_fraction);
  result.add("Z", last.mean_coordination, "contacts");
  result.add("Z_nr", last.nonrattler_coordination, "contacts");
  result.add("Z_nr_pruned", s.at("nonrattler_coordination_pruned").get<double>(), "contacts");
  result.add("isostatic_excess", last.isostatic_excess, "contacts");
  result.add("rattler_fraction", last.rattler_fraction);
  result.add("zero_contact_fraction", last.zero_contact_fraction);
  result.add("C", last.cundall);
  result.add("PR", last.pressure_ratio);
  result.add("pressure", last.pressure, "lj pressure");
  result.add("virial_pressure", last.virial_pressure, "lj pressure");
  result.add("kinetic_energy", last.kinetic_energy, "lj energy");
  result.add("max_relative_overlap", last.max_relative_overlap);
  result.add("relative_overlap_p99", s.at("relative_overlap_p99").get<double>());
  result.add("contacts", last.contacts, "contacts");
  result.add("bonded_pairs", last.bonded_pairs, "pairs");
  result.add("cell_volume", cell_volume(last), "d_min^3");
  // Bits of the criteria that ended the run: 1 cundall, 2 pressure_ratio,
  // 4 zero_contact_fraction, 8 rattler_fraction_change, 16
  // coordination_change (the names are in <stage>_exit_criteria).
  result.add("exit_criteria", s.value("exit_criteria_bits", 0));

  const std::string table = stage + "_exit_criteria";
  for (const auto& c : s.value("criteria", json::array())) {
    result.add_row(table,
                   {c.at("criterion"), c.at("value"), c.at("tolerance"),
                    c.at("satisfied").get<bool>() ? 1 : 0, c.at("fired").get<bool>() ? 1 : 0});
  }
}

}  // namespace ppipe::lammps
