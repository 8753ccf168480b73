// `ppipe export --format lammps-data` writes what a LAMMPS stage would
// read: one writer for both (stages/lammps/lammps_data_file.h), the cell
// reduced to LAMMPS's tilt limits, and image flags that keep every
// unwrapped position.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "stages/particle_export.h"

namespace ppipe::stages {
namespace {

struct ParsedDataFile {
  std::string title;
  int atoms = 0;
  int atom_types = 0;
  double xlo = 0, xhi = 0, ylo = 0, yhi = 0, zlo = 0, zhi = 0, xy = 0, xz = 0, yz = 0;
  struct Atom {
    int id, type;
    double diameter, density, x, y, z;
    int ix, iy, iz;
  };
  std::vector<Atom> lines;
};

// A reader of exactly the layout documented in lammps_data_file.h.
ParsedDataFile parse(const std::string& text) {
  ParsedDataFile f;
  std::istringstream in(text);
  std::getline(in, f.title);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    if (line.find(" atoms") != std::string::npos) words >> f.atoms;
    if (line.find(" atom types") != std::string::npos) words >> f.atom_types;
    if (line.find("xlo xhi") != std::string::npos) words >> f.xlo >> f.xhi;
    if (line.find("ylo yhi") != std::string::npos) words >> f.ylo >> f.yhi;
    if (line.find("zlo zhi") != std::string::npos) words >> f.zlo >> f.zhi;
    if (line.find("xy xz yz") != std::string::npos) words >> f.xy >> f.xz >> f.yz;
    if (line == "Atoms # sphere") break;
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream words(line);
    ParsedDataFile::Atom a{};
    words >> a.id >> a.type >> a.diameter >> a.density >> a.x >> a.y >> a.z >> a.ix >> a.iy >> a.iz;
    EXPECT_FALSE(words.fail()) << "not 10 fields: " << line;
    f.lines.push_back(a);
  }
  return f;
}

// A cell whose tilt xy = 7 is beyond LAMMPS's limit of half the edge (5):
// read_data would refuse it. The same lattice has b' = b - a, tilt -3.
ParticleState tilted_state() {
  ParticleState s;
  s.component_names = {"small", "large"};
  s.box_h = {10.0, 7.0, 0.0, 0.0, 10.0, 0.0, 0.0, 0.0, 10.0};
  s.box_origin = {0.0, 0.0, 0.0};
  // Inside the tilted cell: fractional (0.2, 0.9, 0.5), (0.9, 0.2, 0.1),
  // (0.4, 0.5, 0.9); in the reduced cell the first two lie at fractional
  // x 1.1 (image 1), the third at 0.9 (none), clear of the edges.
  for (const auto& f : std::vector<std::array<double, 3>>{
           {0.2, 0.9, 0.5}, {0.9, 0.2, 0.1}, {0.4, 0.5, 0.9}}) {
    s.positions.push_back({10.0 * f[0] + 7.0 * f[1], 10.0 * f[1], 10.0 * f[2]});
  }
  s.diameters = {1.0, 3.0, 1.25};
  s.components = {0, 1, 0};
  return s;
}

TEST(ParticleExport, LammpsDataIsTheReducedCellWithImageFlags) {
  const ParticleState state = tilted_state();
  std::ostringstream out;
  write_lammps_data(out, state, "export test");
  const ParsedDataFile f = parse(out.str());
  EXPECT_EQ(f.title, "export test");
  EXPECT_EQ(f.atoms, 3);
  EXPECT_EQ(f.atom_types, 2);
  EXPECT_DOUBLE_EQ(f.xhi - f.xlo, 10.0);
  EXPECT_DOUBLE_EQ(f.yhi - f.ylo, 10.0);
  EXPECT_DOUBLE_EQ(f.zhi - f.zlo, 10.0);
  EXPECT_DOUBLE_EQ(f.xy, -3.0);
  EXPECT_DOUBLE_EQ(f.xz, 0.0);
  EXPECT_DOUBLE_EQ(f.yz, 0.0);
  ASSERT_EQ(f.lines.size(), 3u);
  bool some_image_nonzero = false;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& a = f.lines[i];
    EXPECT_EQ(a.id, static_cast<int>(i) + 1);
    EXPECT_EQ(a.type, state.components[i] + 1);
    EXPECT_EQ(a.diameter, state.diameters[i]);
    EXPECT_EQ(a.density, 1.0);
    // Inside the reduced cell: 0 <= fractional < 1 along each vector.
    const double fz = (a.z - f.zlo) / 10.0;
    const double fy = (a.y - f.ylo) / 10.0;
    const double fx = (a.x - f.xlo - f.xy * fy - f.xz * fz) / 10.0;
    for (const double frac : {fx, fy, fz}) {
      EXPECT_GE(frac, -1e-12);
      EXPECT_LT(frac, 1.0 + 1e-12);
    }
    // x + ix a + iy b' + iz c, with a = (10, 0, 0), b' = (-3, 10, 0),
    // c = (0, 0, 10): the stored (unwrapped) position.
    const double x = a.x + 10.0 * a.ix + f.xy * a.iy + f.xz * a.iz;
    const double y = a.y + 10.0 * a.iy + f.yz * a.iz;
    const double z = a.z + 10.0 * a.iz;
    EXPECT_NEAR(x, state.positions[i][0], 1e-12);
    EXPECT_NEAR(y, state.positions[i][1], 1e-12);
    EXPECT_NEAR(z, state.positions[i][2], 1e-12);
    if (a.ix != 0 || a.iy != 0 || a.iz != 0) some_image_nonzero = true;
  }
  EXPECT_TRUE(some_image_nonzero);
  EXPECT_EQ(f.lines[0].ix, 1);
  EXPECT_EQ(f.lines[1].ix, 1);
  EXPECT_EQ(f.lines[2].ix, 0);
}

TEST(ParticleExport, ABoxThatIsNotACellIsRefused) {
  ParticleState state = tilted_state();
  state.box_h = {};  // a sample's particles: sizes, no cell
  std::ostringstream out;
  EXPECT_THROW(write_lammps_data(out, state, "no cell"), std::exception);
}

}  // namespace
}  // namespace ppipe::stages
