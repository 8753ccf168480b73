#include "stages/lammps/lammps_data_file.h"

#include <fmt/format.h>

#include <iterator>
#include <stdexcept>

#include "store/atomic_dir.h"

namespace ppipe::lammps {

namespace {

void check(const DataFileState& s) {
  const std::size_t n = s.size();
  if (s.positions.size() != n || s.types.size() != n ||
      (!s.images.empty() && s.images.size() != n) ||
      (!s.velocities.empty() && s.velocities.size() != n)) {
    throw std::runtime_error("data file: particle arrays differ in length");
  }
  for (int t : s.types) {
    if (t < 1 || t > s.atom_types) throw std::runtime_error("data file: atom type out of range");
  }
  const auto& h = s.box_h;
  if (!(h[0] > 0 && h[4] > 0 && h[8] > 0) || h[3] != 0 || h[6] != 0 || h[7] != 0) {
    throw std::runtime_error("data file: the box is not upper triangular with positive edges");
  }
}

}  // namespace

std::string lammps_data_text(const DataFileState& s, const std::string& title) {
  check(s);
  std::string text;
  auto out = std::back_inserter(text);
  const auto& h = s.box_h;
  const auto& lo = s.box_origin;
  fmt::format_to(out, "{}\n\n", title);
  fmt::format_to(out, "{} atoms\n{} atom types\n\n", s.size(), s.atom_types);
  fmt::format_to(out, "{:.17g} {:.17g} xlo xhi\n", lo[0], lo[0] + h[0]);
  fmt::format_to(out, "{:.17g} {:.17g} ylo yhi\n", lo[1], lo[1] + h[4]);
  fmt::format_to(out, "{:.17g} {:.17g} zlo zhi\n", lo[2], lo[2] + h[8]);
  // xy xz yz: H[0][1], H[0][2], H[1][2].
  fmt::format_to(out, "{:.17g} {:.17g} {:.17g} xy xz yz\n\n", h[1], h[2], h[5]);
  fmt::format_to(out, "Atoms # sphere\n\n");
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto& x = s.positions[i];
    const std::array<int, 3> image = s.images.empty() ? std::array<int, 3>{0, 0, 0} : s.images[i];
    fmt::format_to(out, "{} {} {:.17g} 1 {:.17g} {:.17g} {:.17g} {} {} {}\n", i + 1, s.types[i],
                   s.diameters[i], x[0], x[1], x[2], image[0], image[1], image[2]);
  }
  if (!s.velocities.empty()) {
    fmt::format_to(out, "\nVelocities\n\n");
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto& v = s.velocities[i];
      fmt::format_to(out, "{} {:.17g} {:.17g} {:.17g} 0 0 0\n", i + 1, v[0], v[1], v[2]);
    }
  }
  return text;
}

void write_lammps_data_file(const std::filesystem::path& file, const DataFileState& s,
                            const std::string& title) {
  store::write_file_atomic(file, lammps_data_text(s, "LAMMPS data file: " + title));
}

}  // namespace ppipe::lammps
