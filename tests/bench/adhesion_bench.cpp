// Times an adhesion run (ppipe/jkr) under `neighbor multi` and `neighbor
// bin` side by side, on the same compressed packing and the same released
// velocities, with the driver ppipe-lammps as the adhere stage starts it:
//
//   adhesion_bench DIR bidisperse|loguniform N [size_ratio=10] [repeats=1] [seed=5]
//
// bidisperse: the scene of tests/lammps/driver_run_test (diameters 1..1.2
// and 3..3.4, half of each); loguniform: diameters log-uniform in
// [1, size_ratio]. Both placed at phi0 = 0.05 and compressed (Hertz, multi,
// the driver test's exit rule C < 1e-3, PR < 1e-4), then released as the
// adhere stage releases (Sec. 3.1) and run to the driver test's adhesion
// criteria, alternating multi and bin `repeats` times. One line per run and
// one with the ratios of atom-steps per second, multi over bin: per wall
// second (the driver's own number) and per CPU second of the driver, which
// other work on a shared machine disturbs less.
//
// With $ADHESION_BENCH_BASELINE_DRIVER naming another build of ppipe-lammps
// (say, of the previous commit), each repeat instead runs adhesion under
// `neighbor multi` with that driver and with $PPIPE_LAMMPS_DRIVER, one after
// the other from the same state, and prints the ratios current / baseline.
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/run_artifact.h"
#include "stages/physics/adhesion_release.h"
#include "stages/physics/contact_mechanics.h"
#include "tests/lammps/lammps_scene_support.h"

namespace {

namespace fs = std::filesystem;
using namespace ppipe::lammps;
namespace physics = ppipe::physics;

void quiet(const std::string&) {}

// User + system CPU seconds of the children waited for so far (the driver).
double children_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage);
  return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
         1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

struct Rates {
  double per_wall_second = 0.0, per_cpu_second = 0.0;
};

DataFileState loguniform_scene(int particles, double ratio, std::uint64_t seed,
                               std::vector<double>& collection_upper) {
  physics::RandomStream stream(seed);
  std::vector<double> diameters(particles);
  for (double& d : diameters) d = std::exp(std::log(ratio) * stream.uniform01());
  const double smallest = *std::min_element(diameters.begin(), diameters.end());
  for (double& d : diameters) d /= smallest;
  physics::PlacementRequest request;
  request.diameters = diameters;
  request.packing_fraction = 0.05;
  const double box = physics::cubic_box_length(diameters, request.packing_fraction);
  collection_upper = physics::choose_collection_intervals(diameters, box).upper_diameters;
  request.level_upper = collection_upper;
  const physics::Placement placed = physics::place_randomly(request, stream);
  DataFileState s;
  s.positions = placed.positions;
  s.diameters = diameters;
  s.types.assign(diameters.size(), 1);
  s.box_h = {placed.box_length, 0, 0, 0, placed.box_length, 0, 0, 0, placed.box_length};
  return s;
}

// The released start of an adhesion run, as driver_run_test builds it.
DataFileState released_start(const RunFinalState& compressed, double gamma) {
  const double r_max =
      0.5 * *std::max_element(compressed.diameters.begin(), compressed.diameters.end());
  DataFileState start;
  start.velocities = compressed.velocities;
  physics::RandomStream stream(3);
  physics::release_zero_contact_particles(
      start.velocities, compressed.contact_counts,
      physics::adhesion_release_speed(gamma, r_max, 2.5, 10), physics::ReleaseScaling::EachParticle,
      stream);
  start.positions = compressed.positions;
  start.images = compressed.images;
  start.diameters = compressed.diameters;
  start.types.assign(start.size(), 1);
  start.box_h = compressed.box_h;
  start.box_origin = compressed.box_origin;
  return start;
}

Rates adhere(const fs::path& dir, const DataFileState& start, double gamma,
              const std::vector<double>& collection_upper, NeighborStyle style,
              const char* label = "") {
  fs::create_directories(dir);
  write_lammps_data_file(dir / "start.data", start, "adhesion bench");
  DriverControl c = scenes::compression_control(dir, collection_upper);
  c.phase = "adhere";
  c.run_identity = "bench-adhere";
  c.atom_types = 1;
  c.barostat.enabled = false;
  c.neighbor.style = style;
  c.contact.model = ContactModel::Jkr;
  c.contact.surface_energy = gamma;
  c.timestep.initial_steps = 0;
  c.timestep.initial_max_speed = 0.0;
  c.timestep.update_interval = 0;
  c.max_relative_overlap = 3e-2;
  c.exit = {{{Criterion::ZeroContactFraction, 0.01},
             {Criterion::RattlerFractionChange, 0.01},
             {Criterion::CoordinationChange, 0.01}},
            Combination::All};
  const double cpu_before = children_cpu_seconds();
  const nlohmann::json s = run_lammps_driver(c, 1, quiet);
  const double cpu = children_cpu_seconds() - cpu_before;
  const long steps = s.at("steps").get<long>();
  Rates rates;
  rates.per_wall_second = s.at("atom_steps_per_second").get<double>();
  rates.per_cpu_second = static_cast<double>(steps) * static_cast<double>(start.size()) / cpu;
  std::printf(
      "adhere%s neighbor=%s steps=%ld wall_seconds=%.2f cpu_seconds=%.2f "
      "atom_steps_per_second=%.3e atom_steps_per_cpu_second=%.3e\n",
      label, style == NeighborStyle::Multi ? "multi" : "bin", steps, s.at("wall_seconds").get<double>(),
      cpu, rates.per_wall_second, rates.per_cpu_second);
  return rates;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line as it is measured
  if (argc < 4) {
    std::fprintf(stderr,
                 "usage: adhesion_bench DIR bidisperse|loguniform N [size_ratio=10] [repeats=1] "
                 "[seed=5]\n");
    return 2;
  }
  const fs::path dir = argv[1];
  const std::string kind = argv[2];
  const int n = std::atoi(argv[3]);
  const double ratio = argc > 4 ? std::atof(argv[4]) : 10.0;
  const int repeats = argc > 5 ? std::atoi(argv[5]) : 1;
  const std::uint64_t seed = argc > 6 ? std::strtoull(argv[6], nullptr, 10) : 5;

  std::vector<double> upper;
  const DataFileState scene = kind == "bidisperse" ? scenes::bidisperse_scene(n, seed, upper)
                                                   : loguniform_scene(n, ratio, seed, upper);
  const fs::path compress_dir = dir / "compress";
  fs::create_directories(compress_dir);
  write_lammps_data_file(compress_dir / "start.data", scene, "adhesion bench");
  DriverControl compression = scenes::compression_control(compress_dir, upper);
  compression.atom_types = *std::max_element(scene.types.begin(), scene.types.end());
  const nlohmann::json compressed_summary = run_lammps_driver(compression, 1, quiet);
  std::printf("compress scene=%s N=%d collections=%zu steps=%ld atom_steps_per_second=%.3e\n",
              kind.c_str(), n, upper.size(), compressed_summary.at("steps").get<long>(),
              compressed_summary.at("atom_steps_per_second").get<double>());

  const double gamma = physics::surface_energy_for_relative_overlap(5.0, 1e-2);
  const DataFileState start =
      released_start(read_run_final_state(compress_dir / kRunFileName), gamma);
  const char* baseline = std::getenv("ADHESION_BENCH_BASELINE_DRIVER");
  const char* current = std::getenv("PPIPE_LAMMPS_DRIVER");
  if (baseline && *baseline) {
    if (!current || !*current) {
      std::fprintf(stderr, "ADHESION_BENCH_BASELINE_DRIVER needs PPIPE_LAMMPS_DRIVER set too\n");
      return 2;
    }
    const std::string current_driver = current;
    for (int r = 0; r < repeats; ++r) {
      const std::string tag = std::to_string(r);
      ::setenv("PPIPE_LAMMPS_DRIVER", baseline, 1);
      const Rates before = adhere(dir / ("adhere-baseline-" + tag), start, gamma, upper,
                                  NeighborStyle::Multi, " driver=baseline");
      ::setenv("PPIPE_LAMMPS_DRIVER", current_driver.c_str(), 1);
      const Rates after = adhere(dir / ("adhere-current-" + tag), start, gamma, upper,
                                 NeighborStyle::Multi, " driver=current");
      std::printf("ratio current/baseline: per wall second %.2f, per cpu second %.2f\n",
                  after.per_wall_second / before.per_wall_second,
                  after.per_cpu_second / before.per_cpu_second);
    }
    return 0;
  }
  for (int r = 0; r < repeats; ++r) {
    const std::string tag = std::to_string(r);
    const Rates multi =
        adhere(dir / ("adhere-multi-" + tag), start, gamma, upper, NeighborStyle::Multi);
    const Rates bin = adhere(dir / ("adhere-bin-" + tag), start, gamma, upper, NeighborStyle::Bin);
    std::printf("ratio multi/bin: per wall second %.2f, per cpu second %.2f\n",
                multi.per_wall_second / bin.per_wall_second,
                multi.per_cpu_second / bin.per_cpu_second);
  }
  return 0;
}
