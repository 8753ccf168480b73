#include "stages/particle_export.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <ostream>

#include "stages/csv_field.h"
#include "stages/lammps/lammps_data_file.h"
#include "stages/lammps_stage_io.h"

namespace ppipe::stages {

void write_lammps_data(std::ostream& out, const ParticleState& state, const std::string& title) {
  // The stages' own start-file writer, on the cell LAMMPS would be given:
  // reduced to its tilt limits, with the image flags that keep every
  // unwrapped position.
  out << lammps::lammps_data_text(lammps_start_state(state, {}, {}), title);
}

void write_particle_csv(std::ostream& out, const ParticleState& state) {
  fmt::print(out, "id,component,component_name,diameter,x,y,z\n");
  for (std::size_t i = 0; i < state.size(); ++i) {
    const auto& x = state.positions[i];
    const auto c = static_cast<std::size_t>(state.components[i]);
    fmt::print(out, "{},{},{},{:.17g},{:.17g},{:.17g},{:.17g}\n", i + 1, c,
               csv_field(c < state.component_names.size() ? state.component_names[c] : ""),
               state.diameters[i],
               x[0], x[1], x[2]);
  }
}

}  // namespace ppipe::stages
