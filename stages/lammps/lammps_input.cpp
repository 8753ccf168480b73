#include "stages/lammps/lammps_input.h"

#include <fmt/format.h>

#include "stages/lammps/contact_model_commands.h"

namespace ppipe::lammps {

namespace {

ContactMaterial material_of(const ContactSettings& c) {
  return {c.youngs_modulus, c.poisson_ratio, c.restitution,
          c.model == ContactModel::Jkr ? c.surface_energy : 0.0};
}

std::string pair_commands(const ContactSettings& c) {
  // Hertz with the exact damping map is ppipe/jkr without adhesion: the
  // installed granular style knows only Eq. 2.9.
  if (c.model == ContactModel::Hertz && !c.exact_damping_map) {
    return hertz_tsuji_pair_commands(material_of(c));
  }
  return adhesive_pair_commands(material_of(c), c.exact_damping_map);
}

}  // namespace

std::string neighbor_commands(const NeighborSettings& n) {
  if (n.style == NeighborStyle::Bin) {
    return fmt::format(
        "neighbor {:.17g} bin\n"
        "neigh_modify delay 0 every 1 check yes\n",
        n.skin);
  }
  // Interval bounds are diameters (build-notes); the last must cover the
  // largest sphere, which a relative 1e-9 makes sure of after the round
  // trip through text. The scripts' `reduce/multi` needs newton on, which
  // ppipe/jkr cannot have; it gained nothing measurable anyway (build-notes).
  std::string bounds;
  for (double d : n.collection_upper_diameters) bounds += fmt::format(" {:.17g}", d * (1.0 + 1e-9));
  return fmt::format(
      "neighbor {:.17g} multi\n"
      "neigh_modify delay 0 every 1 check yes collection/interval {}{}\n"
      "comm_modify mode multi vel yes\n",
      n.skin, n.collection_upper_diameters.size(), bounds);
}

std::string integrator_command(const BarostatSettings& b) {
  if (!b.enabled) return fmt::format("fix {} all nve/sphere\n", kIntegratorFixId);
  // Thesis Sec. 3.1 / the thesis authors' scripts: x, y, z at P, the three tilts at 0,
  // all with the same Pdamp; ptemp because the atoms start at rest (the
  // barostat's mass, Eq. 2.20, needs a temperature).
  const std::string p = fmt::format("{0:.17g} {0:.17g} {1:.17g}", b.pressure, b.damping_time);
  const std::string t = fmt::format("0 0 {:.17g}", b.damping_time);
  return "fix " + std::string(kIntegratorFixId) + " all nph/sphere x " + p + " y " + p + " z " + p +
         " xy " + t + " xz " + t + " yz " + t +
         fmt::format(" nreset 1 pchain 0 ptemp {:.17g}", b.temperature) +
         // fix nh's drag damps the barostat's oscillation: the ringing of the
         // cell about the jammed volume that the contacts alone damp slowly.
         (b.drag > 0 ? fmt::format(" drag {:.17g}\n", b.drag) : std::string("\n"));
}

std::string fresh_setup_commands(const DriverControl& control) {
  return "units lj\n" + contact_model_prerequisite_commands() + "boundary p p p\n" +
         fmt::format("read_data {}\n", control.start_data.string());
}

std::string resume_setup_commands(const std::filesystem::path& restart_file) {
  // newton and the atom map must be set before the box exists; the restart
  // file records them too, these lines only keep the two paths alike.
  // `box tilt large`: fix nh flips the cell only once a tilt passes 0.6 of
  // the edge (0.5 plus its margin of 0.1), so a checkpoint may hold a cell
  // with a tilt in (0.5, 0.6], which read_restart refuses without it
  // ("Triclinic box skew is too large"; measured on this LAMMPS).
  return "box tilt large\natom_modify map array\nnewton off\n" +
         fmt::format("read_restart {}\n", restart_file.string());
}

std::string model_commands(const DriverControl& control) {
  return pair_commands(control.contact) + neighbor_commands(control.neighbor) +
         integrator_command(control.barostat) +
         // Totals, not per-atom values (lj units normalise by default);
         // lost atoms are counted by the driver, which then says so.
         "thermo_style custom step dt time atoms ke press vol\n"
         "thermo_modify norm no lost warn flush yes\n" +
         fmt::format("thermo {}\n", control.check_interval) + "compute ppipe_ke all ke\n" +
         halt_limit_commands(1e300, 1e300) +
         // The cell's volume every step (it costs nothing, and an exploding
         // cell makes the next neighbour build allocate without end), the
         // kinetic energy (a sum over the atoms) every kHaltCheckSteps.
         "variable ppipe_cell_blown equal \"vol > v_ppipe_volume_limit\"\n"
         "variable ppipe_too_fast equal \"c_ppipe_ke > v_ppipe_ke_limit\"\n"
         "fix ppipe_halt_cell all halt 1 v_ppipe_cell_blown > 0.5 error soft message yes\n" +
         fmt::format(
             "fix ppipe_halt_speed all halt {} v_ppipe_too_fast > 0.5 error soft message yes\n",
             kHaltCheckSteps);
}

std::string halt_limit_commands(double kinetic_energy_limit, double volume_limit) {
  return fmt::format(
      "variable ppipe_ke_limit delete\nvariable ppipe_ke_limit equal {:.17g}\n"
      "variable ppipe_volume_limit delete\nvariable ppipe_volume_limit equal {:.17g}\n",
      kinetic_energy_limit, volume_limit);
}

std::string timestep_command(double timestep) {
  return fmt::format("timestep {:.17g}\n", timestep);
}

}  // namespace ppipe::lammps
