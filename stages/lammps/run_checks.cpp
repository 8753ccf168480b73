#include "stages/lammps/run_checks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "stages/physics/contact_mechanics.h"
#include "stages/physics/equilibrium_criteria.h"

namespace ppipe::lammps {

using nlohmann::json;

TimeSeriesRow time_series_row(const DriverState& state, const PackingAnalysis& a,
                              double lammps_pressure, const std::array<double, 9>& box_h) {
  TimeSeriesRow row;
  row.step = state.step;
  row.time = state.time;
  row.timestep = state.timestep;
  row.packing_fraction = a.packing_fraction;
  row.mean_coordination = a.mean_coordination;
  row.nonrattler_coordination = a.nonrattler_coordination;
  row.rattler_fraction = a.rattler_fraction;
  row.zero_contact_fraction = a.zero_contact_fraction;
  row.cundall = a.cundall;
  row.pressure_ratio = physics::pressure_ratio(a.kinetic_energy, a.volume, lammps_pressure);
  row.pressure = lammps_pressure;
  row.virial_pressure = a.virial_pressure;
  row.kinetic_energy = a.kinetic_energy;
  row.max_speed = a.max_speed;
  row.max_relative_overlap = a.max_relative_overlap;
  row.contacts = static_cast<double>(a.lists.contacts.size());
  row.bonded_pairs = static_cast<double>(a.lists.near_pairs.size());
  row.isostatic_excess = static_cast<double>(a.isostatic_excess);
  row.box_h = box_h;
  return row;
}

CriterionValues criterion_values(const TimeSeriesRow& row, const PackingAnalysis& a,
                                 const DriverState& state, std::int64_t change_window) {
  const double inf = std::numeric_limits<double>::infinity();
  CriterionValues v;
  v.cundall = a.cundall;
  v.pressure_ratio = row.pressure_ratio;
  v.zero_contact_fraction = a.zero_contact_fraction;
  v.rattler_fraction_change = inf;
  v.coordination_change = inf;
  if (change_window <= 0) {
    if (state.has_previous) {
      v.rattler_fraction_change =
          physics::relative_change(state.previous_rattler_fraction, a.rattler_fraction);
      v.coordination_change =
          physics::relative_change(state.previous_mean_coordination, a.mean_coordination);
    }
    return v;
  }
  const std::int64_t then = row.step - change_window;
  const auto earlier = std::find_if(state.rows.rbegin(), state.rows.rend(),
                                    [then](const TimeSeriesRow& r) { return r.step == then; });
  if (then >= 0 && earlier != state.rows.rend()) {
    v.rattler_fraction_change =
        physics::relative_change(earlier->rattler_fraction, a.rattler_fraction);
    v.coordination_change =
        physics::relative_change(earlier->mean_coordination, a.mean_coordination);
  }
  return v;
}

double exploding_kinetic_energy(double total_mass, double smallest_diameter,
                                double effective_modulus, double unstable_relative_overlap) {
  const double d = smallest_diameter;
  const double m = physics::sphere_mass(d, 1.0);
  const double speed = physics::hertz_impact_speed_for_overlap(
      physics::effective_mass(m, m), physics::effective_radius(0.5 * d, 0.5 * d),
      effective_modulus, unstable_relative_overlap * 0.5 * d);
  return 0.5 * total_mass * speed * speed;
}

std::optional<std::string> lost_atoms(std::int64_t step, std::int64_t atoms,
                                      std::int64_t initial_atoms) {
  if (atoms == initial_atoms) return std::nullopt;
  return fmt::format("lost atoms at step {}: {} of {} left", step, atoms, initial_atoms);
}

std::optional<std::string> unstable_state(std::int64_t step, bool box_finite, double pressure,
                                          const PackingAnalysis& a,
                                          double unstable_relative_overlap) {
  if (!box_finite || !a.finite || !std::isfinite(pressure)) {
    return fmt::format("non-finite positions, velocities, box or pressure at step {}", step);
  }
  if (a.max_relative_overlap > unstable_relative_overlap) {
    return fmt::format("simulation unstable: largest relative overlap {:.4g} above {:.4g} at step {}",
                       a.max_relative_overlap, unstable_relative_overlap, step);
  }
  return std::nullopt;
}

std::optional<std::string> final_overlap_too_large(std::int64_t step, const PackingAnalysis& a,
                                                   double max_relative_overlap) {
  if (!(a.max_relative_overlap > max_relative_overlap)) return std::nullopt;
  return fmt::format(
      "the exit rule held at step {}, but the largest relative overlap {:.4g} exceeds the limit "
      "{:.4g}",
      step, a.max_relative_overlap, max_relative_overlap);
}

std::string halt_reason(std::int64_t step, double timestep, const GatheredAtoms& atoms,
                        bool box_finite, double volume, const HaltLimits& limits) {
  const std::string where =
      fmt::format("simulation unstable at step {} (timestep {:.4g}): ", step, timestep);
  // The gather leaves zeros where atoms are missing: diameters are never 0.
  for (double d : atoms.diameters) {
    if (!(d > 0.0)) return where + "atoms were lost (particles moved too far in one step)";
  }
  if (!box_finite || volume > limits.volume_limit) {
    // The start volume is named: on a resumed run it comes from the time
    // series, not from the checkpoint's cell, and a reader can check it.
    return where + fmt::format("the cell grew to {:.3g} times its start volume {:.6g}",
                               box_finite ? volume / limits.initial_volume
                                          : std::numeric_limits<double>::infinity(),
                               limits.initial_volume);
  }
  double kinetic_energy = 0.0;
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const auto& v = atoms.velocities[i];
    kinetic_energy += 0.5 * physics::sphere_mass(atoms.diameters[i], 1.0) * geometry::dot(v, v);
  }
  return where + fmt::format(
                     "the kinetic energy reached {:.3g}, above the {:.3g} of particles fast "
                     "enough to overlap by more than {:.3g} of a radius",
                     kinetic_energy, limits.kinetic_energy_limit, limits.unstable_relative_overlap);
}

json criteria_report(const ExitRule& rule, const ExitDecision& decision,
                     const CriterionValues& values) {
  auto has = [](const std::vector<Criterion>& list, Criterion c) {
    return std::find(list.begin(), list.end(), c) != list.end();
  };
  json report = json::array();
  for (const auto& limit : rule.criteria) {
    const Criterion c = limit.criterion;
    const double value = value_of(values, c);
    report.push_back({{"criterion", criterion_name(c)},
                      {"value", std::isfinite(value) ? json(value) : json(nullptr)},
                      {"tolerance", limit.tolerance},
                      {"satisfied", has(decision.satisfied, c)},
                      {"fired", has(decision.fired, c)}});
  }
  return report;
}

}  // namespace ppipe::lammps
