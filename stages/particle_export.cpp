#include "stages/particle_export.h"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "stages/csv_field.h"

namespace ppipe::stages {

void write_lammps_data(std::ostream& out, const ParticleState& state, const std::string& title) {
  const auto& h = state.box_h;  // [[lx, xy, xz], [0, ly, yz], [0, 0, lz]]
  const auto& o = state.box_origin;
  // Round-trip precision: a reread packing must be the same packing.
  fmt::print(out, "{}\n\n{} atoms\n{} atom types\n\n", title, state.size(),
             state.component_names.size());
  fmt::print(out, "{:.17g} {:.17g} xlo xhi\n", o[0], o[0] + h[0]);
  fmt::print(out, "{:.17g} {:.17g} ylo yhi\n", o[1], o[1] + h[4]);
  fmt::print(out, "{:.17g} {:.17g} zlo zhi\n", o[2], o[2] + h[8]);
  fmt::print(out, "{:.17g} {:.17g} {:.17g} xy xz yz\n\n", h[1], h[2], h[5]);
  fmt::print(out, "Atoms # sphere\n\n");
  for (std::size_t i = 0; i < state.size(); ++i) {
    const auto& x = state.positions[i];
    fmt::print(out, "{} {} {:.17g} 1 {:.17g} {:.17g} {:.17g}\n", i + 1, state.components[i] + 1,
               state.diameters[i], x[0], x[1], x[2]);
  }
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
