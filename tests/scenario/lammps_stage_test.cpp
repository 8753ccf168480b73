// The LAMMPS stages through the real ppipe binary: compress then adhere on
// a 200-particle bimodal scene (Sec. 4.2: means 5 and 15 um, std 1), the
// LAMMPS driver killed midway and the campaign resumed from its
// checkpoint, and a LAMMPS error and an instability reported per scene
// while the other scenes go on. Faster-converging test settings: checks
// every 5 000 steps, 20 000 initial steps, C < 1e-3 and PR < 1e-4 (see
// tests/lammps/lammps_scene_support.h); the physics is the thesis's.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <thread>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

std::string lammps_recipe(const std::string& extra_sections, const std::string& sweep,
                          const std::string& outputs) {
  return "campaign: lammps\n"
         "seed: 5\n"
         "components:\n"
         "  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5, std_um: 1}\n"
         "  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}\n"
         "sampling: {target_n: 200}\n"
         "compression:\n"
         "  check_interval: 5000\n"
         "  initial_steps: 20000\n"
         "  timestep_update_interval: 5000\n"
         "  checkpoint_interval: 20000\n"
         "  cundall_tolerance: 0.001\n"
         "  pressure_ratio_tolerance: 0.0001\n"
         "  max_steps: 1000000\n"
         "adhesion:\n"
         "  check_interval: 5000\n"
         "  checkpoint_interval: 20000\n" +
         extra_sections + "sweep:\n  replicates: 1\n" + sweep + "outputs: [" + outputs + "]\n";
}

double result(const fs::path& store, int scene, const std::string& stage, const std::string& name) {
  const auto out = ppipe({"query", "--store", store.string(), "--csv",
                          "SELECT value FROM results WHERE scene_id = " + std::to_string(scene) +
                              " AND stage = '" + stage + "' AND name = '" + name + "'"});
  const auto newline = out.out.find('\n');
  if (newline == std::string::npos || newline + 1 >= out.out.size()) return std::nan("");
  return std::stod(out.out.substr(newline + 1));
}

std::string run_status(const fs::path& store, int scene, const std::string& stage) {
  const auto out = ppipe({"query", "--store", store.string(), "--csv",
                          "SELECT status || '|' || coalesce(error, '') FROM stage_runs WHERE "
                          "scene_id = " +
                              std::to_string(scene) + " AND stage = '" + stage + "'"});
  const auto newline = out.out.find('\n');
  if (newline == std::string::npos) return "";
  std::string row = out.out.substr(newline + 1);
  if (row.size() >= 2 && row.front() == '"') row = row.substr(1, row.find_last_of('"') - 1);
  return row;
}

// The running LAMMPS drivers of this store (their control file is in it).
std::vector<pid_t> drivers_of(const fs::path& store) {
  std::vector<pid_t> pids;
  for (const auto& entry : fs::directory_iterator("/proc")) {
    const std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "cmdline");
    const std::string cmdline((std::istreambuf_iterator<char>(in)),
                              std::istreambuf_iterator<char>());
    if (cmdline.find("ppipe-lammps") != std::string::npos &&
        cmdline.find(store.string()) != std::string::npos) {
      pids.push_back(std::stoi(name));
    }
  }
  return pids;
}

bool has_checkpoint(const fs::path& store) {
  if (!fs::exists(store / "staging")) return false;
  for (const auto& job : fs::directory_iterator(store / "staging")) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(job.path() / "checkpoints", ec)) {
      if (f.path().extension() == ".json" &&
          f.path().filename().string().rfind("checkpoint-", 0) == 0) {
        return true;
      }
    }
  }
  return false;
}

TEST(LammpsStages, CompressThenAdhereEndToEnd) {
  TempDir dir;
  const auto recipe = write_recipe(dir, lammps_recipe("", "", "adhere"));
  const fs::path store = dir / ".ppipe";
  const auto run = ppipe({"run", recipe.string()});
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ(stages_ran(run.out), 4);  // sample, place, compress, adhere

  EXPECT_LT(result(store, 1, "compress", "C"), 1e-3);
  EXPECT_LT(result(store, 1, "compress", "PR"), 1e-4);
  EXPECT_LT(result(store, 1, "compress", "max_relative_overlap"), 1e-2);
  EXPECT_NEAR(result(store, 1, "compress", "Z_nr"), 6.0, 0.5);
  // Throughput: 200 atoms times the steps over the time inside LAMMPS's
  // loop (an unresumed run: all its steps ran in this attempt). Guards the
  // atom count and the clock the rate is taken over (wall time, which
  // includes start-up, is longer).
  const double steps = result(store, 1, "compress", "steps");
  const double loop_seconds = result(store, 1, "compress", "lammps_seconds");
  ASSERT_GT(loop_seconds, 0.0);
  EXPECT_NEAR(result(store, 1, "compress", "atom_steps_per_second") / (200 * steps / loop_seconds),
              1.0, 1e-3);
  EXPECT_EQ(result(store, 1, "compress", "resumed"), 0.0);
  // The wall time's breakdown: LAMMPS's runs, the driver's checks (one per
  // check_interval, each gathers and analyses the atoms) and its
  // checkpoints are disjoint parts of the attempt, so they add up to no
  // more than it; a run with checks and checkpoints spends time in both.
  const double check_seconds = result(store, 1, "compress", "driver_check_seconds");
  const double checkpoint_seconds = result(store, 1, "compress", "driver_checkpoint_seconds");
  EXPECT_GT(check_seconds, 0.0);
  EXPECT_GT(checkpoint_seconds, 0.0);
  EXPECT_LE(loop_seconds + check_seconds + checkpoint_seconds,
            result(store, 1, "compress", "wall_seconds"));
  EXPECT_LT(result(store, 1, "adhere", "zero_contact_fraction"), 0.01);
  // The adhere stage releases exactly the particles that the compression
  // left without a contact: 200 times its zero-contact fraction.
  const double released = result(store, 1, "adhere", "released_particles");
  EXPECT_NEAR(released, 200 * result(store, 1, "compress", "zero_contact_fraction"), 1e-3);
  EXPECT_GT(released, 0.0);
  const auto exits = ppipe({"query", "--store", store.string(), "--csv",
                            "SELECT criterion, satisfied FROM compress_exit_criteria "
                            "ORDER BY criterion"});
  EXPECT_NE(exits.out.find("cundall,1"), std::string::npos) << exits.out;
  EXPECT_NE(exits.out.find("pressure_ratio,1"), std::string::npos) << exits.out;

  // The compressed packing exports like any other.
  const auto exported = ppipe({"export", "1", "--stage", "compress", "--store", store.string()});
  EXPECT_EQ(exported.exit_code, 0) << exported.err;
  EXPECT_NE(exported.out.find("200 atoms"), std::string::npos);

  const auto again = ppipe({"run", recipe.string()});
  EXPECT_EQ(stages_ran(again.out), 0);
}

TEST(LammpsStages, KilledDriverIsACrashAndTheRerunResumes) {
  TempDir dir;
  const auto recipe = write_recipe(dir, lammps_recipe("", "", "compress"));
  const fs::path store = dir / ".ppipe";
  const pid_t pid =
      start_process({kPpipe, "run", "-j", "1", recipe.string()}, dir / "out1", dir / "err1");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!has_checkpoint(store) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const std::vector<pid_t> drivers = drivers_of(store);
  ASSERT_EQ(drivers.size(), 1u) << "no LAMMPS driver running with a checkpoint";
  ::kill(drivers[0], SIGKILL);
  const auto first = wait_process(pid, dir / "out1", dir / "err1");
  EXPECT_NE(first.exit_code, 0);
  const std::string said = first.out + first.err;
  EXPECT_NE(said.find("compress scene 1"), std::string::npos) << said;
  EXPECT_NE(said.find("signal 9"), std::string::npos) << said;
  EXPECT_EQ(run_status(store, 1, "compress").rfind("failed|", 0), 0u);

  const auto second = ppipe({"run", recipe.string()});
  ASSERT_EQ(second.exit_code, 0) << second.out << second.err;
  EXPECT_EQ(stages_ran(second.out), 1);
  EXPECT_EQ(result(store, 1, "compress", "resumed"), 1.0);
  EXPECT_GE(result(store, 1, "compress", "resumed_from_step"), 20000.0);
  EXPECT_EQ(result(store, 1, "compress", "attempts"), 2.0);
  EXPECT_LT(result(store, 1, "compress", "C"), 1e-3);
  EXPECT_EQ(run_status(store, 1, "compress"), "done|\n");
}

// A rebuild during a campaign replaces build/ppipe and build/ppipe-lammps;
// the LAMMPS stages started afterwards still run the build the campaign
// started with: its driver, copied into the store's bin/ under its digest.
// Here both files are replaced, once the first driver runs, by files that
// cannot be executed at all.
TEST(LammpsStages, ReplacingTheBuildMidwayKeepsTheCampaignsDriver) {
  TempDir dir;
  const fs::path ppipe_copy = dir / "ppipe";
  const fs::path driver_copy = dir / "ppipe-lammps";
  fs::copy_file(kPpipe, ppipe_copy);
  fs::copy_file(fs::path(kPpipe).parent_path() / "ppipe-lammps", driver_copy);
  const auto recipe = write_recipe(
      dir, lammps_recipe("", "  grid:\n    placement.phi0: [0.05, 0.06]\n", "compress"));
  const fs::path store = dir / ".ppipe";
  const pid_t pid = start_process({ppipe_copy.string(), "run", "-j", "1", recipe.string()},
                                  dir / "out", dir / "err");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::vector<pid_t> drivers;
  while (drivers.empty() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    drivers = drivers_of(store);
  }
  ASSERT_EQ(drivers.size(), 1u) << "no LAMMPS driver started";
  for (const fs::path& file : {ppipe_copy, driver_copy}) {
    fs::remove(file);
    std::ofstream(file) << "not a program\n";  // mode 0644
  }
  const auto finished = wait_process(pid, dir / "out", dir / "err");
  EXPECT_EQ(finished.exit_code, 0) << finished.out << finished.err;
  EXPECT_EQ(run_status(store, 1, "compress"), "done|\n");
  EXPECT_EQ(run_status(store, 2, "compress"), "done|\n");
  std::vector<std::string> pinned;
  for (const auto& f : fs::directory_iterator(store / "bin")) {
    pinned.push_back(f.path().filename().string());
  }
  ASSERT_EQ(pinned.size(), 1u);
  EXPECT_EQ(pinned[0].rfind("ppipe-lammps-", 0), 0u) << pinned[0];
  EXPECT_EQ(pinned[0].size(), std::string("ppipe-lammps-").size() + 16);
}

// A relative --store: the pinned driver's path was relative, and the stage
// starts the driver after changing into its run folder, so every LAMMPS
// stage failed with "cannot start relstore/bin/ppipe-lammps-...".
TEST(LammpsStages, RelativeStoreRunsTheDriver) {
  TempDir dir;
  write_recipe(dir, lammps_recipe("", "", "compress"), "qs.yaml");
  const auto run =
      run_process({kPpipe, "run", "qs.yaml", "--store", "relstore", "-j", "1"}, dir.path());
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_EQ((run.out + run.err).find("cannot start"), std::string::npos) << run.out << run.err;
  EXPECT_EQ(run_status(dir / "relstore", 1, "compress"), "done|\n");
  EXPECT_FALSE(fs::exists(dir / ".ppipe"));
}

TEST(LammpsStages, ErrorsAndInstabilitiesAreReportedPerScene) {
  TempDir dir;
  // Scene 1: a timestep of several collision times (T0 = 0.2): unstable.
  // Scene 2: compresses, then its adhesion has a neighbour skin smaller than
  // the JKR tear-off distance, which LAMMPS refuses.
  const auto recipe = write_recipe(
      dir,
      lammps_recipe("  neighbor_skin: 1.0e-6\n",
                    "  grid:\n    compression.initial_timestep_fraction: [0.2, 40]\n", "adhere"));
  const fs::path store = dir / ".ppipe";
  const auto run = ppipe({"run", "--keep-going", recipe.string()});
  EXPECT_NE(run.exit_code, 0);
  const std::string said = run.out + run.err;
  EXPECT_EQ(run_status(store, 1, "compress")
                .rfind("invalid|physically invalid: simulation "
                       "unstable",
                       0),
            0u)
      << run_status(store, 1, "compress");
  EXPECT_EQ(run_status(store, 1, "adhere").rfind("skipped|", 0), 0u);
  EXPECT_EQ(run_status(store, 2, "compress"), "done|\n");
  const std::string adhere = run_status(store, 2, "adhere");
  EXPECT_EQ(adhere.rfind("failed|LAMMPS: ERROR: Pair ppipe/jkr: neighbor skin", 0), 0u) << adhere;
  // One line each on the terminal, naming the stage and the scene.
  EXPECT_NE(said.find("compress scene 1"), std::string::npos) << said;
  EXPECT_NE(said.find("adhere scene 2"), std::string::npos) << said;
}

}  // namespace
}  // namespace ppipe::testing
