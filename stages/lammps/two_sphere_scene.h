// Tiny LAMMPS scenes of two spheres on the x axis, run in process, that
// measure what a contact model does: the normal force at a set overlap, the
// force along a slow approach-and-retract path, and a head-on collision.
// Sphere 1 (ID 1) sits at the origin, sphere 2 (ID 2) on +x.
#pragma once

#include <string>
#include <vector>

#include "stages/lammps/driver_control.h"
#include "stages/lammps/lammps_session.h"

namespace ppipe::lammps {

struct TwoSphereSetup {
  double diameter_1 = 1.0;
  double diameter_2 = 1.0;
  double density = 1.0;
  // The pair_style/pair_coeff lines (contact_model_commands.h).
  std::string pair_commands;
  // Put sphere 2 in atom type 2 (to exercise cross-type coefficients).
  bool two_types = false;
  double neighbor_skin = 0.3;
  // Multi as the stages run it, with one collection per distinct diameter.
  NeighborStyle neighbor_style = NeighborStyle::Multi;
  double timestep = 1e-3;
};

struct ForceSample {
  double overlap = 0.0;       // r_1 + r_2 - distance
  double normal_force = 0.0;  // on the pair, positive = repulsive
};

struct CollisionOutcome {
  double impact_speed = 0.0;
  double rebound_speed = 0.0;  // relative normal speed after release; 0 if stuck
  bool stuck = false;          // still in contact when the time ran out
  double contact_time = 0.0;
  double restitution() const { return rebound_speed / impact_speed; }
};

class TwoSphereScene {
 public:
  explicit TwoSphereScene(const TwoSphereSetup& setup);

  double radius_sum() const;

  // Both spheres at rest at centre distance radius_sum - overlap; `run 0`.
  double static_normal_force(double overlap);

  // Sphere 2 moves along x at constant speed from overlap `from` to `to`
  // while sphere 1 is held; samples the force `samples` times on the way.
  // Contact memory carries over between calls (approach, then retract).
  std::vector<ForceSample> sweep(double from_overlap, double to_overlap, double speed, int samples);

  // Head-on collision of the free spheres with relative speed impact_speed,
  // starting at a small gap. The collision is over once the spheres separate
  // beyond `release_distance` (the model's reach past touching: 0 for Hertz,
  // delta_c for JKR) and move apart; after `max_time` they count as stuck.
  CollisionOutcome collide(double impact_speed, double release_distance, double max_time);

  LammpsSession& session() { return session_; }

 private:
  double centre_distance() const;
  double normal_force_on_pair() const;

  TwoSphereSetup setup_;
  LammpsSession session_;
};

}  // namespace ppipe::lammps
