#include "stages/lammps/lammps_stage_runner.h"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>

#include "stages/lammps/child_process.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/mpi_launch.h"
#include "stages/lammps/pinned_driver.h"
#include "stages/stage.h"
#include "store/atomic_dir.h"
#include "store/exclusive_file.h"

namespace ppipe::lammps {

namespace fs = std::filesystem;
using stages::StageFailure;

namespace {

constexpr const char* kAttemptHeader = "ppipe: attempt started ";

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string last_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

void append_attempt_header(const fs::path& log, const std::vector<std::string>& argv) {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  std::string command;
  for (const auto& word : argv) command += (command.empty() ? "" : " ") + word;
  const std::string line = kAttemptHeader + std::string(stamp) + ": " + command + "\n";
  try {
    const store::FileDescriptor out = store::open_for_append(log);  // never through a link
    store::write_all(out.get(), line, log);
  } catch (const std::runtime_error& e) {
    throw StageFailure(e.what());
  }
}

// Every start of the driver for this run, the current one included: the
// log keeps a header line per attempt, also for attempts killed before
// their first checkpoint, which the driver's own count cannot see.
int attempts_in_log(const fs::path& log) {
  std::ifstream in(log);
  std::string line;
  int attempts = 0;
  while (std::getline(in, line)) {
    if (line.rfind(kAttemptHeader, 0) == 0) ++attempts;
  }
  return attempts;
}

// One line about how the child ended when it left no outcome.json.
// `attempt_start`: where this attempt's output begins in the log, so that
// an earlier attempt's error is never reported as this one's.
StageFailure failure_without_outcome(const ChildExit& exit, const fs::path& log,
                                     std::uintmax_t attempt_start, const std::string& progress) {
  const std::string where = fmt::format(" (log: {})", log.string());
  const std::string at = progress.empty() ? "" : " at " + progress.substr(0, progress.find(' ', 5));
  const std::string error = last_lammps_error(log, attempt_start);
  if (!error.empty()) {
    return StageFailure("LAMMPS: " + error + where, is_instability_error(error));
  }
  if (!exit.exited) {
    return StageFailure("the LAMMPS driver was ended by " + exit.describe() + at + where);
  }
  if (exit.exit_code == kDriverOrphaned) {
    return StageFailure("the LAMMPS driver stopped: its stage process was gone" + where);
  }
  const std::string line = last_line(log);
  return StageFailure(fmt::format("the LAMMPS driver ended with {}{}{}", exit.describe(),
                                  line.empty() ? "" : ": " + line, where));
}

}  // namespace

fs::path find_lammps_driver() {
  if (const char* given = std::getenv("PPIPE_LAMMPS_DRIVER"); given && *given) {
    if (!fs::exists(given)) {
      throw StageFailure(std::string("PPIPE_LAMMPS_DRIVER names ") + given + ", which is missing");
    }
    return given;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path beside = self.parent_path() / "ppipe-lammps";
  if (ec || !fs::exists(beside)) {
    throw StageFailure("cannot find the LAMMPS driver ppipe-lammps beside " + self.string() +
                       " (build the target ppipe-lammps, or set PPIPE_LAMMPS_DRIVER)");
  }
  return beside;
}

void pin_lammps_driver(const fs::path& copies_dir) {
  if (const char* given = std::getenv("PPIPE_LAMMPS_DRIVER"); given && *given) return;
  fs::path driver;
  try {
    driver = find_lammps_driver();
  } catch (const StageFailure&) {
    return;  // no LAMMPS stage can run; each says so when it is reached
  }
  try {
    const fs::path copy = pin_driver_copy(driver, copies_dir);
    ::setenv("PPIPE_LAMMPS_DRIVER", copy.c_str(), 1);
  } catch (const std::exception&) {
    // The driver in place still works; only a rebuild during the run
    // could then disturb it.
  }
}

std::vector<std::string> mpi_runtime_environment_prefixes() {
  return {"PMIX_",
          "ORTE_",
          "OMPI_COMMAND",
          "OMPI_MCA_ess",
          "OMPI_MCA_orte_",
          "OMPI_MCA_pmix",
          "OMPI_APP_CTX_",
          "OMPI_COMM_WORLD_",
          "OMPI_UNIVERSE_SIZE",
          "OMPI_FIRST_RANKS",
          "OMPI_NUM_APP_CTX",
          "OMPI_FILE_LOCATION",
          "OMPI_MCA_initial_wdir"};
}

int effective_mpi_ranks(int recipe_ranks) {
  if (const char* given = std::getenv("PPIPE_MPI_RANKS"); given && *given) {
    char* end = nullptr;
    const long ranks = std::strtol(given, &end, 10);
    if (*end != '\0' || ranks < 1 || ranks > 4096) {
      throw StageFailure(std::string("PPIPE_MPI_RANKS must be a positive integer, not '") + given +
                         "'");
    }
    return static_cast<int>(ranks);
  }
  return recipe_ranks < 1 ? 1 : recipe_ranks;
}

std::vector<std::string> driver_command(const fs::path& driver, const fs::path& control_file,
                                        int ranks) {
  if (ranks <= 1) return launch_command({}, driver, control_file, ranks);
  return launch_command(launch_plan_from_environment(), driver, control_file, ranks);
}

nlohmann::json run_lammps_driver(const DriverControl& control, int mpi_ranks,
                                 const std::function<void(const std::string&)>& report_progress) {
  const fs::path& dir = control.run_dir;
  const fs::path control_file = dir / kControlFileName;
  const fs::path log = dir / kDriverLogFileName;
  const fs::path progress_file = dir / kProgressFileName;
  const fs::path outcome_file = dir / kOutcomeFileName;
  for (const char* stale : {kOutcomeFileName, kProgressFileName, "run.h5"}) {
    std::error_code ec;
    fs::remove(dir / stale, ec);
  }
  DriverControl launched = control;
  launched.expected_ranks = std::max(1, mpi_ranks);
  write_driver_control(control_file, launched);

  // A pinned driver runs only as the bytes that match its name; the
  // verified copy lives in the run folder for this attempt only.
  remove_verified_copies(dir);
  const fs::path found = find_lammps_driver();
  const bool pinned = pinned_driver_digest(found).has_value();
  const fs::path driver = pinned ? verified_driver_copy(found, dir) : found;
  struct RemoveAfterwards {
    fs::path file;
    ~RemoveAfterwards() {
      std::error_code ec;
      if (!file.empty()) fs::remove(file, ec);
    }
  } remove_copy{pinned ? driver : fs::path()};
  const std::vector<std::string> argv = driver_command(driver, control_file, mpi_ranks);
  std::error_code size_error;
  const std::uintmax_t log_size = fs::file_size(log, size_error);
  const std::uintmax_t attempt_start = size_error ? 0 : log_size;
  append_attempt_header(log, argv);
  ChildOptions options;
  options.working_dir = dir;
  options.log_file = log;
  options.drop_environment_prefixes = mpi_runtime_environment_prefixes();
  std::string progress;
  ChildExit exit;
  try {
    ChildProcess child(argv, options);
    exit = child.wait(std::chrono::milliseconds(200), [&] {
      const std::string line = read_text(progress_file);
      if (!line.empty() && line != progress) {
        progress = line;
        report_progress(progress);
      }
    });
  } catch (const std::runtime_error& e) {
    throw StageFailure(e.what());
  }

  if (const auto outcome = read_driver_outcome(outcome_file)) {
    // Written last, after run.h5: the results are complete even if the
    // process then failed to shut down cleanly.
    if (outcome->status == DriverStatus::Succeeded) {
      nlohmann::json summary = outcome->summary;
      // The driver counts the attempts its checkpoints saw (also those
      // started without this function); the log also those killed before
      // their first checkpoint.
      summary["attempts"] = std::max(summary.value("attempts", 1), attempts_in_log(log));
      return summary;
    }
    if (outcome->status == DriverStatus::PhysicallyInvalid) {
      throw StageFailure(outcome->reason + " (log: " + log.string() + ")", true);
    }
  }
  if (progress.empty()) progress = read_text(progress_file);
  throw failure_without_outcome(exit, log, attempt_start, progress);
}

}  // namespace ppipe::lammps
