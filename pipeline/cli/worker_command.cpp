// `ppipe worker JOB_DIR`: the child side of a job (not for people). A Slurm
// array task runs `ppipe worker --task-list FILE` and takes the job folder
// on line SLURM_ARRAY_TASK_ID + 1 of that file.
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/slurm/slurm_submission.h"
#include "pipeline/worker.h"
#include "stages/registry.h"

namespace ppipe::cli {

namespace {

// The job folder of this array task, or empty after saying why not.
std::string job_dir_from_task_list(const std::string& task_list) {
  const char* task = std::getenv("SLURM_ARRAY_TASK_ID");
  if (!task || !*task) {
    std::fprintf(stderr, "ppipe worker: --task-list needs SLURM_ARRAY_TASK_ID (a Slurm array task)\n");
    return "";
  }
  try {
    return pipeline::job_dir_of_task(task_list, std::stoi(task)).string();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppipe worker: %s\n", e.what());
    return "";
  }
}

}  // namespace

void add_worker_command(CLI::App& app, int& exit_code) {
  auto job_dir = std::make_shared<std::string>();
  auto task_list = std::make_shared<std::string>();
  auto parent = std::make_shared<int>(0);
  CLI::App* command = app.add_subcommand("worker", "Run one prepared stage job (internal)");
  command->group("");  // hidden from --help
  auto* dir_option = command->add_option("job_dir", *job_dir, "the job folder");
  command->add_option("--task-list", *task_list, "the job folders of a Slurm job array")
      ->excludes(dir_option);
  command->add_option("--parent-pid", *parent, "die when this process dies");
  command->callback([job_dir, task_list, parent, &exit_code] {
    if (*parent > 0) {
      // If the orchestrator is killed (even with -9), the kernel kills us:
      // no orphan keeps computing into a folder nobody will publish.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != *parent) {
        exit_code = pipeline::kWorkerFailed;  // it died before we got here
        return;
      }
    }
    if (!task_list->empty()) {
      *job_dir = job_dir_from_task_list(*task_list);
      if (job_dir->empty()) {
        exit_code = pipeline::kWorkerFailed;
        return;
      }
      char host[256] = "";
      ::gethostname(host, sizeof host - 1);
      std::printf("ppipe worker: %s on %s\n", job_dir->c_str(), host);
      std::fflush(stdout);
    }
    if (job_dir->empty()) {
      std::fprintf(stderr, "ppipe worker: give a job folder or --task-list\n");
      exit_code = pipeline::kWorkerFailed;
      return;
    }
    make_absolute(*job_dir);
    exit_code = pipeline::run_job(*job_dir, stages::default_registry());
  });
}

}  // namespace ppipe::cli
