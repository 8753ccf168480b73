#include "stages/lammps/mpi_launch.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "stages/stage.h"

namespace ppipe::lammps {

namespace fs = std::filesystem;

namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value ? value : "";
}

bool executable_on_path(const std::string& program) {
  std::istringstream path(environment("PATH"));
  std::string dir;
  while (std::getline(path, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

}  // namespace

const std::vector<std::string>& mpi_launcher_settings() {
  static const std::vector<std::string> settings = {"auto", "mpirun", "srun"};
  return settings;
}

std::optional<MpiLauncher> choose_mpi_launcher(const std::string& setting,
                                               bool in_slurm_allocation, bool srun_found) {
  if (setting == "mpirun") return MpiLauncher::Mpirun;
  if (setting == "srun") return MpiLauncher::Srun;
  if (setting == "auto") {
    return in_slurm_allocation && srun_found ? MpiLauncher::Srun : MpiLauncher::Mpirun;
  }
  return std::nullopt;
}

std::vector<std::string> launch_command(const LaunchPlan& plan, const fs::path& driver,
                                        const fs::path& control_file, int ranks) {
  std::vector<std::string> argv;
  if (ranks > 1) {
    const std::string k = std::to_string(ranks);
    if (plan.launcher == MpiLauncher::Srun) {
      // One cpu per rank; a rank that dies ends the step at once instead
      // of leaving the others waiting in a collective call.
      argv = {plan.program, "--ntasks=" + k, "--cpus-per-task=1", "--kill-on-bad-exit=1"};
    } else {
      argv = {plan.program, "--oversubscribe", "-np", k};
      if (plan.as_root) argv.push_back("--allow-run-as-root");
    }
  }
  argv.push_back(driver.string());
  argv.push_back(control_file.string());
  return argv;
}

LaunchPlan launch_plan_from_environment() {
  std::string setting = environment(kMpiLauncherVariable);
  if (setting.empty()) setting = "auto";
  const bool in_allocation = !environment("SLURM_JOB_ID").empty();
  const bool srun_found = executable_on_path("srun");
  const auto launcher = choose_mpi_launcher(setting, in_allocation, srun_found);
  if (!launcher) {
    throw stages::StageFailure(std::string("$") + kMpiLauncherVariable +
                               " must be auto, mpirun or srun, not '" + setting + "'");
  }
  LaunchPlan plan;
  plan.launcher = *launcher;
  plan.as_root = ::geteuid() == 0;
  if (plan.launcher == MpiLauncher::Srun) {
    if (!srun_found) {
      throw stages::StageFailure("the MPI launcher is srun, and no srun is on the PATH");
    }
    plan.program = "srun";
  } else {
    const std::string mpirun = environment("PPIPE_MPIRUN");
    plan.program = mpirun.empty() ? "mpirun" : mpirun;
  }
  return plan;
}

}  // namespace ppipe::lammps
