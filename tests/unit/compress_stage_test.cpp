// The LAMMPS stages without LAMMPS: their parameters and defaults (the
// thesis protocol), what enters their keys, and how the way the driver
// ended becomes a result or a failure. The driver is replaced by small
// scripts (PPIPE_LAMMPS_DRIVER) that end the way LAMMPS runs end.
#include "stages/compress_stage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sys/stat.h>

#include <fstream>

#include "stages/adhere_stage.h"
#include "stages/lammps/driver_control.h"
#include "stages/lammps/lammps_stage_runner.h"
#include "stages/lammps/pinned_driver.h"
#include "stages/packing_source.h"
#include "stages/particle_artifact.h"
#include "tests/support/temp_dir.h"

namespace ppipe::stages {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const ParamSpec& param(const Stage& stage, const std::string& name) {
  for (const auto& p : stage.spec().params) {
    if (p.name == name) return p;
  }
  throw std::runtime_error("no parameter " + name);
}

json defaults(const Stage& stage) {
  json section = json::object();
  for (const auto& p : stage.spec().params) section[p.name] = p.default_value;
  return {{stage.spec().section, section}};
}

TEST(CompressStage, DefaultsAreTheThesisProtocol) {
  const CompressStage stage;
  EXPECT_EQ(stage.spec().section, "compression");
  EXPECT_EQ(stage.spec().tool_identity, "lammps 20210929");
  EXPECT_FALSE(stage.spec().uses_seed);  // the atoms start at rest
  EXPECT_EQ(param(stage, "youngs_modulus").default_value, 5.0);
  EXPECT_EQ(param(stage, "poisson_ratio").default_value, 0.0);
  EXPECT_EQ(param(stage, "restitution").default_value, 0.1);
  EXPECT_EQ(param(stage, "damping_map").default_value, "tsuji");
  EXPECT_EQ(param(stage, "pressure").default_value, 1e-6);
  EXPECT_EQ(param(stage, "pressure_damping").default_value, 1e4);
  EXPECT_EQ(param(stage, "barostat_temperature").default_value, 1e-5);
  EXPECT_EQ(param(stage, "neighbor_skin").default_value, 0.5);
  EXPECT_EQ(param(stage, "initial_timestep_fraction").default_value, 40.0);
  EXPECT_EQ(param(stage, "initial_steps").default_value, 100000);
  EXPECT_EQ(param(stage, "initial_max_speed").default_value, 0.5);
  EXPECT_EQ(param(stage, "timestep_fraction").default_value, 10.0);
  EXPECT_EQ(param(stage, "timestep_update_interval").default_value, 25000);
  EXPECT_EQ(param(stage, "timestep_growth_limit").default_value, 2.0);  // ppipe addition
  // ppipe addition, off: every update may grow dt by timestep_growth_limit.
  EXPECT_EQ(param(stage, "timestep_growth_limit_unsettled").default_value, 0.0);
  EXPECT_EQ(param(stage, "check_interval").default_value, 25000);
  EXPECT_EQ(param(stage, "cundall_tolerance").default_value, 0.01);
  EXPECT_EQ(param(stage, "pressure_ratio_tolerance").default_value, 0.001);
  EXPECT_EQ(param(stage, "max_steps").default_value, 8000000);
  EXPECT_EQ(param(stage, "max_relative_overlap").default_value, 1e-2);
  // Speed only: out of the key.
  EXPECT_FALSE(param(stage, "mpi_ranks").affects_result);
  // Every run passes through its own checkpoints (bit-identical resume),
  // so where they are decides the trajectory.
  EXPECT_TRUE(param(stage, "checkpoint_interval").affects_result);
  EXPECT_TRUE(param(stage, "check_interval").affects_result);  // it decides when to stop
}

TEST(AdhereStage, DefaultsAreTheThesisProtocol) {
  const AdhereStage stage;
  EXPECT_EQ(stage.spec().section, "adhesion");
  EXPECT_EQ(stage.spec().tool_identity, "lammps 20210929");
  ASSERT_EQ(stage.spec().inputs.size(), 1u);
  EXPECT_EQ(stage.spec().inputs[0].stage, "compress");
  EXPECT_EQ(param(stage, "enabled").default_value, true);
  EXPECT_TRUE(param(stage, "surface_energy").default_value.is_null());
  EXPECT_EQ(param(stage, "equilibrium_relative_overlap").default_value, 1e-2);
  // The derived Eq. A.1 (E*), not the scripts' E: docs/contact-models.md.
  EXPECT_EQ(param(stage, "surface_energy_modulus").default_value, "effective");
  EXPECT_EQ(param(stage, "change_window").default_value, 25000);
  EXPECT_EQ(param(stage, "release_speed_factor").default_value, 10.0);
  EXPECT_EQ(param(stage, "timestep_fraction").default_value, 10.0);
  EXPECT_EQ(param(stage, "zero_contact_tolerance").default_value, 0.01);
  EXPECT_EQ(param(stage, "rattler_change_tolerance").default_value, 0.01);
  EXPECT_EQ(param(stage, "coordination_change_tolerance").default_value, 0.01);
  EXPECT_EQ(param(stage, "exit_when").default_value, "all");
}

// Eq. A.1, gamma = M/2 (eps / 3.0937)^(3/2) with eps = 1e-2, by hand:
// (1e-2 / 3.0937)^(3/2) = 1.83773e-4; M = E* = 5 / 2 gives 2.2972e-4 (the
// default), M = E = 5 the scripts' 4.5943e-4; a given gamma wins.
TEST(AdhereStage, SurfaceEnergyFromEquationA1) {
  const json defaults = {{"surface_energy", nullptr},
                         {"youngs_modulus", 5.0},
                         {"poisson_ratio", 0.0},
                         {"equilibrium_relative_overlap", 1e-2},
                         {"surface_energy_modulus", "effective"}};
  EXPECT_NEAR(adhesion_surface_energy(defaults), 2.2972e-4, 1e-7);
  json scripts = defaults;
  scripts["surface_energy_modulus"] = "youngs";
  EXPECT_NEAR(adhesion_surface_energy(scripts), 4.5943e-4, 2e-7);
  json given = defaults;
  given["surface_energy"] = 1e-3;
  EXPECT_EQ(adhesion_surface_energy(given), 1e-3);
}

// The overlap adhesion's timestep resolves: Appendix A.1's delta_e =
// A (gamma/E*)^(2/3) R*^(1/3) for a smallest sphere (r = 1/2) on a much
// larger one (R* = r). With Eq. A.1's gamma = E*/2 (eps/A)^(3/2), by hand,
// delta_e / r = A (eps/A) 2^(-2/3) (1/2)^(1/3) / (1/2) = eps: the design
// overlap itself; the scripts' gamma, twice that, gives 2^(2/3) eps
// (0.0159, the largest overlap Fig. A.4's runs reached: docs/contact-models.md).
TEST(AdhereStage, TimestepResolvesTheEquilibriumOverlapOfEquationA1) {
  json section = {{"surface_energy", nullptr},
                  {"youngs_modulus", 5.0},
                  {"poisson_ratio", 0.0},
                  {"equilibrium_relative_overlap", 1e-2},
                  {"surface_energy_modulus", "effective"}};
  EXPECT_NEAR(adhesion_equilibrium_relative_overlap(adhesion_surface_energy(section), 5.0, 0.0, 1.0),
              1e-2, 1e-12);
  section["surface_energy_modulus"] = "youngs";
  EXPECT_NEAR(adhesion_equilibrium_relative_overlap(adhesion_surface_energy(section), 5.0, 0.0, 1.0),
              1e-2 * std::pow(2.0, 2.0 / 3.0), 1e-12);
  // A relative overlap: the same for any smallest diameter at the same
  // gamma / (E* d), here gamma and d both doubled.
  section["surface_energy_modulus"] = "effective";
  EXPECT_NEAR(adhesion_equilibrium_relative_overlap(2.0 * adhesion_surface_energy(section), 5.0,
                                                    0.0, 2.0),
              1e-2, 1e-12);
}

TEST(PackingSource, AnalysisReadsAdhereUnlessAdhesionIsOff) {
  json params = {{"compression", json::object()}, {"adhesion", {{"enabled", true}}}};
  EXPECT_EQ(packing_stage(params), "adhere");
  params["adhesion"]["enabled"] = false;
  EXPECT_EQ(packing_stage(params), "compress");
  EXPECT_EQ(packing_stage(json::object()), "adhere");  // the schema's default
}

// A compress stage run in its own folders with a fake driver.
class FakeDriverRun {
 public:
  explicit FakeDriverRun(const std::string& script_body, int particles = 10) {
    const fs::path script = dir_ / "fake-ppipe-lammps";
    std::ofstream(script) << "#!/bin/sh\n" << script_body << "\n";
    ::chmod(script.c_str(), 0755);
    ::setenv("PPIPE_LAMMPS_DRIVER", script.c_str(), 1);

    fs::create_directories(dir_ / "place");
    ParticleState placed;
    // Spheres on a lattice of spacing 2: none overlap. At least
    // lammps::kMinParticles unless a test wants fewer.
    for (int i = 0; i < particles; ++i) {
      placed.positions.push_back({1.0 + 2 * (i % 4), 1.0 + 2 * (i / 4), 1.0});
      placed.diameters.push_back(i % 2 ? 1.5 : 1.0);
      placed.components.push_back(i % 2);
    }
    placed.component_names = {"small", "large"};
    placed.box_h = {8, 0, 0, 0, 8, 0, 0, 0, 8};
    placed.collection_upper_diameters = {2.0};
    write_particle_state(dir_ / "place" / kParticleFileName, {"place", 1, "p"}, placed);

    fs::create_directories(dir_ / "out");
    fs::create_directories(dir_ / "checkpoints");
    context_.params = defaults(stage_);
    context_.inputs["place"] = dir_ / "place";
    context_.output_dir = dir_ / "out";
    context_.checkpoint_dir = dir_ / "checkpoints";
    context_.identity = {"compress", 1, "test-key"};
  }
  ~FakeDriverRun() { ::unsetenv("PPIPE_LAMMPS_DRIVER"); }

  // The failure the stage reports (fails the test if it succeeds).
  StageFailure failure() {
    try {
      stage_.run(context_);
    } catch (const StageFailure& f) {
      return f;
    }
    ADD_FAILURE() << "the stage succeeded";
    return StageFailure("");
  }

  StageContext& context() { return context_; }

 private:
  testing::TempDir dir_;
  CompressStage stage_;
  StageContext context_;
};

TEST(LammpsStageFailures, InputErrorIsACrashWithLammpsOwnWords) {
  FakeDriverRun run(
      "echo 'LAMMPS (29 Sep 2021 - Update 2)'\n"
      "echo 'ERROR: Unknown command: pair_stile granular (src/input.cpp:232)'\n"
      "echo 'Last command: pair_stile granular'\nexit 1");
  const StageFailure f = run.failure();
  EXPECT_FALSE(f.physically_invalid());
  EXPECT_EQ(std::string(f.what()).rfind(
                "LAMMPS: ERROR: Unknown command: pair_stile granular (src/input.cpp:232)", 0),
            0u)
      << f.what();
  EXPECT_NE(std::string(f.what()).find("lammps.log"), std::string::npos);
  EXPECT_EQ(std::string(f.what()).find('\n'), std::string::npos);  // one line
}

TEST(LammpsStageFailures, InstabilityErrorIsPhysicallyInvalid) {
  FakeDriverRun run(
      "echo 'ERROR on proc 1: Non-numeric atom coords - simulation unstable "
      "(src/domain.cpp:538)'\nexit 1");
  const StageFailure f = run.failure();
  EXPECT_TRUE(f.physically_invalid()) << f.what();
}

TEST(LammpsStageFailures, GuardOutcomeIsPhysicallyInvalidWithItsReason) {
  FakeDriverRun run(
      "cat > outcome.json <<EOF\n"
      "{\"status\": \"physically_invalid\", \"reason\": \"lost atoms at step 5000: 198 of 200 "
      "left\", \"summary\": {}}\nEOF\nexit 3");
  const StageFailure f = run.failure();
  EXPECT_TRUE(f.physically_invalid());
  EXPECT_EQ(std::string(f.what()).rfind("lost atoms at step 5000: 198 of 200 left", 0), 0u)
      << f.what();
}

TEST(LammpsStageFailures, KilledDriverIsACrashNamingTheSignal) {
  FakeDriverRun run("echo 'step 1e+04 phi=0.6' > progress.txt\nkill -9 $$");
  const StageFailure f = run.failure();
  EXPECT_FALSE(f.physically_invalid());
  EXPECT_NE(std::string(f.what()).find("signal 9"), std::string::npos) << f.what();
  EXPECT_NE(std::string(f.what()).find("at step 1e+04"), std::string::npos) << f.what();
}

// The log keeps every attempt: an error of an earlier one is history, not
// the reason this attempt ended.
TEST(LammpsStageFailures, AnEarlierAttemptsErrorIsNotThisOnesReason) {
  FakeDriverRun run("kill -9 $$");
  std::ofstream(run.context().checkpoint_dir / "lammps.log")
      << "ppipe: attempt started 2026-01-01T00:00:00Z: ppipe-lammps control.json\n"
         "ERROR: Lost atoms: original 200 current 199 (src/thermo.cpp:481)\n";
  const StageFailure f = run.failure();
  EXPECT_FALSE(f.physically_invalid()) << f.what();
  EXPECT_NE(std::string(f.what()).find("signal 9"), std::string::npos) << f.what();
  EXPECT_EQ(std::string(f.what()).find("Lost atoms"), std::string::npos) << f.what();
}

// An attempt killed before its first checkpoint leaves no trace in the
// driver's own count, but a header line in the log: the result counts it.
TEST(LammpsStageRuns, AttemptsCountEveryStartOfTheDriver) {
  testing::TempDir dir;
  const fs::path script = dir / "fake-ppipe-lammps";
  std::ofstream(script) << "#!/bin/sh\ncat > outcome.json <<EOF\n"
                           "{\"status\": \"succeeded\", \"reason\": \"\", "
                           "\"summary\": {\"attempts\": 1}}\nEOF\n";
  ::chmod(script.c_str(), 0755);
  ::setenv("PPIPE_LAMMPS_DRIVER", script.c_str(), 1);
  lammps::DriverControl control;
  control.run_dir = dir / "run";
  fs::create_directories(control.run_dir);
  std::ofstream(control.run_dir / lammps::kDriverLogFileName)
      << "ppipe: attempt started 2026-01-01T00:00:00Z: ppipe-lammps control.json\n"
         "LAMMPS (29 Sep 2021 - Update 2)\n";  // killed before a checkpoint
  const json summary = lammps::run_lammps_driver(control, 1, [](const std::string&) {});
  ::unsetenv("PPIPE_LAMMPS_DRIVER");
  EXPECT_EQ(summary.at("attempts").get<int>(), 2);
}

// The recipe loader refuses a sample it knows to be too small; one left to
// the mass-fraction tolerance is caught here, before LAMMPS starts.
TEST(LammpsStageFailures, TooFewParticlesFailBeforeTheDriverStarts) {
  testing::TempDir marks;
  FakeDriverRun run("touch " + (marks / "started").string(), 9);
  EXPECT_STREQ(run.failure().what(), "compress needs at least 10 particles; the packing has 9");
  EXPECT_FALSE(fs::exists(marks / "started"));
}

TEST(LammpsStageFailures, MissingDriverIsNamed) {
  FakeDriverRun run("exit 0");
  ::setenv("PPIPE_LAMMPS_DRIVER", "/no/such/ppipe-lammps", 1);
  EXPECT_NE(std::string(run.failure().what()).find("/no/such/ppipe-lammps"), std::string::npos);
}

// A file put in place of the pinned driver (STORE/bin/ppipe-lammps-<digest>)
// is never run: its content does not match the digest its name carries.
TEST(LammpsStageFailures, PinnedDriverThatDoesNotMatchItsDigestIsNotStarted) {
  FakeDriverRun run("exit 0");
  testing::TempDir bin;
  const fs::path marker = bin / "marker";
  const fs::path pinned = bin / "ppipe-lammps-0123456789abcdef";
  std::ofstream(pinned) << "#!/bin/sh\ntouch " << marker.string() << "\n";
  ::chmod(pinned.c_str(), 0755);
  ::setenv("PPIPE_LAMMPS_DRIVER", pinned.c_str(), 1);
  const std::string message = run.failure().what();
  EXPECT_NE(message.find("does not match its digest: expected 0123456789abcdef, found "),
            std::string::npos)
      << message;
  EXPECT_NE(message.find(pinned.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(marker));

  // Nor is a link put in its place, whatever it points to.
  fs::remove(pinned);
  const fs::path script = bin / "script";
  std::ofstream(script) << "#!/bin/sh\ntouch " << marker.string() << "\n";
  ::chmod(script.c_str(), 0755);
  fs::create_symlink(script, pinned);
  const std::string linked = run.failure().what();
  EXPECT_NE(linked.find("symbolic link"), std::string::npos) << linked;
  EXPECT_FALSE(fs::exists(marker));
}

// A pinned driver that matches its name runs, from a verified private copy
// in the run folder that is gone afterwards.
TEST(LammpsStageRuns, PinnedDriverThatMatchesItsDigestRuns) {
  testing::TempDir dir;
  const std::string program =
      "#!/bin/sh\ncat > outcome.json <<EOF\n"
      "{\"status\": \"succeeded\", \"reason\": \"\", \"summary\": {\"attempts\": 1}}\nEOF\n";
  const fs::path pinned = dir / ("ppipe-lammps-" + lammps::driver_digest(program));
  std::ofstream(pinned) << program;
  ::chmod(pinned.c_str(), 0755);
  ::setenv("PPIPE_LAMMPS_DRIVER", pinned.c_str(), 1);
  lammps::DriverControl control;
  control.run_dir = dir / "run";
  fs::create_directories(control.run_dir);
  const json summary = lammps::run_lammps_driver(control, 1, [](const std::string&) {});
  ::unsetenv("PPIPE_LAMMPS_DRIVER");
  EXPECT_EQ(summary.at("attempts").get<int>(), 1);
  for (const auto& entry : fs::directory_iterator(control.run_dir)) {
    EXPECT_EQ(entry.path().filename().string().find("verified"), std::string::npos)
        << entry.path();
  }
}

TEST(LammpsStageFailures, IntervalsNotOnTheCheckGridAreRecipeErrors) {
  FakeDriverRun run("exit 0");
  run.context().params["compression"]["initial_steps"] = 30000;
  const std::string message = run.failure().what();
  EXPECT_NE(message.find("compression.initial_steps = 30000"), std::string::npos) << message;
  EXPECT_NE(message.find("compression.check_interval = 25000"), std::string::npos) << message;
}

TEST(LammpsStageFailures, AdhesionSwitchedOffRefusesToRun) {
  const AdhereStage stage;
  StageContext context;
  context.params = defaults(stage);
  context.params["adhesion"]["enabled"] = false;
  EXPECT_THROW(stage.run(context), StageFailure);
}

}  // namespace
}  // namespace ppipe::stages
