#include "stages/lammps/timestep_schedule.h"

#include <algorithm>

#include "stages/physics/contact_mechanics.h"
#include "stages/physics/equilibrium_criteria.h"

namespace ppipe::lammps {

using nlohmann::json;

json to_json(const TimestepSchedule& s) {
  return {{"initial_fraction", s.initial_fraction},
          {"initial_steps", s.initial_steps},
          {"initial_max_speed", s.initial_max_speed},
          {"fraction", s.fraction},
          {"update_interval", s.update_interval},
          {"resolve_contact_stiffness", s.resolve_contact_stiffness},
          {"min_resolved_relative_overlap", s.min_resolved_relative_overlap},
          {"smallest_diameter", s.smallest_diameter},
          {"max_growth_per_update", s.max_growth_per_update},
          {"unsettled_growth_per_update", s.unsettled_growth_per_update},
          {"settled_volume_change", s.settled_volume_change}};
}

TimestepSchedule timestep_schedule_from_json(const json& j) {
  TimestepSchedule s;
  s.initial_fraction = j.at("initial_fraction").get<double>();
  s.initial_steps = j.at("initial_steps").get<std::int64_t>();
  s.initial_max_speed = j.at("initial_max_speed").get<double>();
  s.fraction = j.at("fraction").get<double>();
  s.update_interval = j.at("update_interval").get<std::int64_t>();
  s.resolve_contact_stiffness = j.at("resolve_contact_stiffness").get<bool>();
  s.min_resolved_relative_overlap = j.at("min_resolved_relative_overlap").get<double>();
  s.smallest_diameter = j.at("smallest_diameter").get<double>();
  s.max_growth_per_update = j.at("max_growth_per_update").get<double>();
  s.unsettled_growth_per_update = j.at("unsettled_growth_per_update").get<double>();
  s.settled_volume_change = j.at("settled_volume_change").get<double>();
  return s;
}

bool timestep_update_due(const TimestepSchedule& s, std::int64_t step) {
  if (step <= 0) return false;
  if (s.initial_steps > 0 && step == s.initial_steps) return true;
  if (s.update_interval <= 0 || step < s.initial_steps) return false;
  return (step - s.initial_steps) % s.update_interval == 0;
}

double timestep_reference_speed(const TimestepSchedule& s, double effective_modulus,
                                double max_speed, double max_relative_overlap) {
  double speed = max_speed;
  const double resolved_overlap = std::max(max_relative_overlap, s.min_resolved_relative_overlap);
  if (s.resolve_contact_stiffness && resolved_overlap > 0.0) {
    // Two of the smallest spheres (unit density, the thesis authors' scripts) with the
    // largest relative overlap of the packing: the stiffest contact per
    // unit mass there can be (stiffness over mass falls with size).
    const double d = s.smallest_diameter;
    const double m = physics::sphere_mass(d, 1.0);
    const double overlap = resolved_overlap * 0.5 * d;
    speed = std::max(
        speed, physics::hertz_impact_speed_for_overlap(physics::effective_mass(m, m),
                                                       physics::effective_radius(0.5 * d, 0.5 * d),
                                                       effective_modulus, overlap));
  }
  if (speed > 0.0) return speed;
  return s.initial_max_speed > 0.0 ? s.initial_max_speed : 1.0;
}

double scheduled_timestep(const TimestepSchedule& s, double effective_modulus, std::int64_t step,
                          double reference_speed) {
  const bool initial_period = step < s.initial_steps;
  const double fraction = initial_period ? s.initial_fraction : s.fraction;
  const double speed =
      initial_period && s.initial_max_speed > 0.0 ? s.initial_max_speed : reference_speed;
  // Eq. 3.1.
  return physics::hertz_timestep(effective_modulus, speed, fraction, s.smallest_diameter, 1.0);
}

double relative_volume_range(const std::vector<double>& volumes) {
  if (volumes.size() < 2) return 0.0;
  const auto [low, high] = std::minmax_element(volumes.begin(), volumes.end());
  return (*high - *low) / *low;
}

double timestep_growth_limit(const TimestepSchedule& s, double volume_range) {
  const bool unsettled = s.unsettled_growth_per_update > 0.0 &&
                         !(volume_range <= s.settled_volume_change);  // NaN: not settled
  return unsettled ? s.unsettled_growth_per_update : s.max_growth_per_update;
}

double limited_timestep(double current, double proposed, double growth_limit) {
  if (!(current > 0.0) || !(growth_limit > 0.0)) return proposed;
  return std::min(proposed, growth_limit * current);
}

}  // namespace ppipe::lammps
