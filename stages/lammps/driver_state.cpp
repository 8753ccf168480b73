#include "stages/lammps/driver_state.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ppipe::lammps {

double cell_volume(const TimeSeriesRow& row) {
  return row.box_h[0] * row.box_h[4] * row.box_h[8];
}

using nlohmann::json;

const std::vector<std::string>& time_series_columns() {
  static const std::vector<std::string> columns = {"step",
                                                   "time",
                                                   "timestep",
                                                   "packing_fraction",
                                                   "mean_coordination",
                                                   "nonrattler_coordination",
                                                   "rattler_fraction",
                                                   "zero_contact_fraction",
                                                   "cundall",
                                                   "pressure_ratio",
                                                   "pressure",
                                                   "virial_pressure",
                                                   "kinetic_energy",
                                                   "max_speed",
                                                   "max_relative_overlap",
                                                   "contacts",
                                                   "bonded_pairs",
                                                   "isostatic_excess",
                                                   "contacts_small_small",
                                                   "contacts_small_large",
                                                   "contacts_large_large",
                                                   "neighbor_skin"};
  return columns;
}

std::vector<double> time_series_values(const TimeSeriesRow& r) {
  return {static_cast<double>(r.step),
          r.time,
          r.timestep,
          r.packing_fraction,
          r.mean_coordination,
          r.nonrattler_coordination,
          r.rattler_fraction,
          r.zero_contact_fraction,
          r.cundall,
          r.pressure_ratio,
          r.pressure,
          r.virial_pressure,
          r.kinetic_energy,
          r.max_speed,
          r.max_relative_overlap,
          r.contacts,
          r.bonded_pairs,
          r.isostatic_excess,
          r.contacts_small_small,
          r.contacts_small_large,
          r.contacts_large_large,
          r.neighbor_skin};
}

namespace {

// JSON has no infinity or NaN; they travel as strings.
json number(double value) {
  if (std::isfinite(value)) return value;
  if (std::isnan(value)) return "nan";
  return value > 0 ? "inf" : "-inf";
}

double number_from(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string text = j.get<std::string>();
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

json to_json(const TimeSeriesRow& row) {
  json values = json::array();
  for (double v : time_series_values(row)) values.push_back(number(v));
  return {{"values", values}, {"box_h", row.box_h}, {"contact_numbers", row.contact_numbers}};
}

TimeSeriesRow time_series_row_from_json(const json& j) {
  const json& v = j.at("values");
  if (v.size() != time_series_columns().size()) {
    throw std::runtime_error("time series row of " + std::to_string(v.size()) + " values");
  }
  TimeSeriesRow r;
  std::size_t k = 0;
  r.step = static_cast<std::int64_t>(number_from(v[k++]));
  for (double* field :
       {&r.time, &r.timestep, &r.packing_fraction, &r.mean_coordination, &r.nonrattler_coordination,
        &r.rattler_fraction, &r.zero_contact_fraction, &r.cundall, &r.pressure_ratio, &r.pressure,
        &r.virial_pressure, &r.kinetic_energy, &r.max_speed, &r.max_relative_overlap, &r.contacts,
        &r.bonded_pairs, &r.isostatic_excess, &r.contacts_small_small, &r.contacts_small_large,
        &r.contacts_large_large, &r.neighbor_skin}) {
    *field = number_from(v[k++]);
  }
  r.box_h = j.at("box_h").get<std::array<double, 9>>();
  r.contact_numbers = j.at("contact_numbers").get<std::vector<std::int32_t>>();
  return r;
}

json to_json(const DriverState& s) {
  json rows = json::array();
  for (const auto& r : s.rows) rows.push_back(to_json(r));
  json satisfied = json::array();
  for (Criterion c : s.satisfied) satisfied.push_back(criterion_name(c));
  return {{"step", s.step},
          {"time", s.time},
          {"timestep", s.timestep},
          {"rows", rows},
          {"satisfied", satisfied},
          {"has_previous", s.has_previous},
          {"previous_rattler_fraction", s.previous_rattler_fraction},
          {"previous_mean_coordination", s.previous_mean_coordination},
          {"wall_seconds_before", s.wall_seconds_before},
          {"loop_seconds_before", s.loop_seconds_before},
          {"check_seconds_before", s.check_seconds_before},
          {"checkpoint_seconds_before", s.checkpoint_seconds_before},
          {"steps_run_before", s.steps_run_before},
          {"attempts_before", s.attempts_before},
          {"resumed_from_step", s.resumed_from_step},
          {"rank_count_changed", s.rank_count_changed},
          {"mpi_ranks", s.mpi_ranks},
          {"precompressing", s.precompressing},
          {"precompression_end_step", s.precompression_end_step}};
}

DriverState driver_state_from_json(const json& j) {
  DriverState s;
  s.step = j.at("step").get<std::int64_t>();
  s.time = j.at("time").get<double>();
  s.timestep = j.at("timestep").get<double>();
  for (const auto& r : j.at("rows")) s.rows.push_back(time_series_row_from_json(r));
  for (const auto& c : j.at("satisfied")) s.satisfied.push_back(criterion_from_name(c));
  s.has_previous = j.at("has_previous").get<bool>();
  s.previous_rattler_fraction = j.at("previous_rattler_fraction").get<double>();
  s.previous_mean_coordination = j.at("previous_mean_coordination").get<double>();
  s.wall_seconds_before = j.at("wall_seconds_before").get<double>();
  s.loop_seconds_before = j.at("loop_seconds_before").get<double>();
  s.check_seconds_before = j.at("check_seconds_before").get<double>();
  s.checkpoint_seconds_before = j.at("checkpoint_seconds_before").get<double>();
  s.steps_run_before = j.at("steps_run_before").get<std::int64_t>();
  s.attempts_before = j.at("attempts_before").get<int>();
  s.resumed_from_step = j.at("resumed_from_step").get<std::int64_t>();
  s.rank_count_changed = j.at("rank_count_changed").get<bool>();
  s.mpi_ranks = j.at("mpi_ranks").get<int>();
  s.precompressing = j.at("precompressing").get<bool>();
  s.precompression_end_step = j.at("precompression_end_step").get<std::int64_t>();
  return s;
}

}  // namespace ppipe::lammps
