#include "stages/lammps/two_sphere_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "stages/lammps/contact_model_commands.h"
#include "stages/lammps/lammps_input.h"

namespace ppipe::lammps {

TwoSphereScene::TwoSphereScene(const TwoSphereSetup& setup) : setup_(setup) {
  const double d_max = std::max(setup.diameter_1, setup.diameter_2);
  const double half_box = 4.0 * d_max;
  session_.commands("units lj\n" + contact_model_prerequisite_commands() +
                    "dimension 3\n"
                    "boundary f f f\n");
  session_.commands(
      fmt::format("region box block {0} {1} {0} {1} {0} {1}\n"
                  "create_box {2} box\n"
                  "create_atoms 1 single 0 0 0\n"
                  "create_atoms {3} single {4:.17g} 0 0\n"
                  "set atom 1 diameter {5:.17g}\n"
                  "set atom 2 diameter {6:.17g}\n"
                  "set group all density {7:.17g}\n"
                  "velocity all set 0 0 0\n"
                  "group first id 1\n"
                  "group second id 2\n",
                  -half_box, half_box, setup.two_types ? 2 : 1, setup.two_types ? 2 : 1,
                  2.0 * radius_sum(), setup.diameter_1, setup.diameter_2, setup.density));
  session_.commands(setup.pair_commands);
  NeighborSettings neighbor;
  neighbor.skin = setup.neighbor_skin;
  neighbor.style = setup.neighbor_style;
  neighbor.collection_upper_diameters = {std::min(setup.diameter_1, setup.diameter_2)};
  if (setup.diameter_1 != setup.diameter_2) neighbor.collection_upper_diameters.push_back(d_max);
  session_.commands(neighbor_commands(neighbor) +
                    fmt::format("timestep {:.17g}\nthermo 0\n", setup.timestep));
}

double TwoSphereScene::radius_sum() const { return 0.5 * (setup_.diameter_1 + setup_.diameter_2); }

double TwoSphereScene::centre_distance() const {
  return session_.position(2)[0] - session_.position(1)[0];
}

double TwoSphereScene::normal_force_on_pair() const {
  // Repulsion pushes sphere 2 towards +x and sphere 1 towards -x.
  return 0.5 * (session_.force(2)[0] - session_.force(1)[0]);
}

double TwoSphereScene::static_normal_force(double overlap) {
  session_.set_position(1, {0.0, 0.0, 0.0});
  session_.set_position(2, {radius_sum() - overlap, 0.0, 0.0});
  session_.set_velocity(1, {0.0, 0.0, 0.0});
  session_.set_velocity(2, {0.0, 0.0, 0.0});
  session_.command("run 0");
  return normal_force_on_pair();
}

std::vector<ForceSample> TwoSphereScene::sweep(double from_overlap, double to_overlap, double speed,
                                               int samples) {
  session_.set_position(1, {0.0, 0.0, 0.0});
  session_.set_position(2, {radius_sum() - from_overlap, 0.0, 0.0});
  session_.set_velocity(1, {0.0, 0.0, 0.0});
  const double direction = to_overlap > from_overlap ? -1.0 : 1.0;  // along x
  session_.command(fmt::format("fix sweep second move linear {:.17g} 0 0", direction * speed));
  const double duration = std::abs(to_overlap - from_overlap) / speed;
  const int total_steps =
      std::max(samples, static_cast<int>(std::ceil(duration / setup_.timestep)));
  const int steps_per_sample = std::max(1, total_steps / samples);
  std::vector<ForceSample> out;
  session_.command("run 0");  // set up the new fix; forces at the start point
  out.push_back({radius_sum() - centre_distance(), normal_force_on_pair()});
  for (int s = 0; s < samples; ++s) {
    session_.command(fmt::format("run {} pre no post no", steps_per_sample));
    out.push_back({radius_sum() - centre_distance(), normal_force_on_pair()});
  }
  session_.command("unfix sweep");
  return out;
}

CollisionOutcome TwoSphereScene::collide(double impact_speed, double release_distance,
                                         double max_time) {
  const double start_gap = 1e-3 * radius_sum();
  session_.set_position(1, {0.0, 0.0, 0.0});
  session_.set_position(2, {radius_sum() + start_gap, 0.0, 0.0});
  session_.set_velocity(1, {0.5 * impact_speed, 0.0, 0.0});
  session_.set_velocity(2, {-0.5 * impact_speed, 0.0, 0.0});
  session_.command("fix move_free all nve/sphere");
  session_.command("run 0");
  CollisionOutcome outcome;
  outcome.impact_speed = impact_speed;
  const int chunk = 20;
  const double chunk_time = chunk * setup_.timestep;
  double time = 0.0;
  bool touched = false;
  while (time < max_time) {
    session_.command(fmt::format("run {} pre no post no", chunk));
    time += chunk_time;
    const double gap = centre_distance() - radius_sum();
    const double separating_speed = session_.velocity(2)[0] - session_.velocity(1)[0];
    if (gap <= 0.0) touched = true;
    if (touched) outcome.contact_time += chunk_time;
    if (touched && gap > release_distance && separating_speed > 0.0) {
      outcome.rebound_speed = separating_speed;
      session_.command("unfix move_free");
      return outcome;
    }
  }
  outcome.stuck = true;
  session_.command("unfix move_free");
  return outcome;
}

}  // namespace ppipe::lammps
