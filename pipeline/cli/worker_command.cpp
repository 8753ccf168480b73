// `ppipe worker JOB_DIR`: the child side of a job (not for people).
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include "pipeline/cli/absolute_paths.h"
#include "pipeline/cli/commands.h"
#include "pipeline/worker.h"
#include "stages/registry.h"

namespace ppipe::cli {

void add_worker_command(CLI::App& app, int& exit_code) {
  auto job_dir = std::make_shared<std::string>();
  auto parent = std::make_shared<int>(0);
  CLI::App* command = app.add_subcommand("worker", "Run one prepared stage job (internal)");
  command->group("");  // hidden from --help
  command->add_option("job_dir", *job_dir, "the job folder")->required();
  command->add_option("--parent-pid", *parent, "die when this process dies");
  command->callback([job_dir, parent, &exit_code] {
    if (*parent > 0) {
      // If the orchestrator is killed (even with -9), the kernel kills us:
      // no orphan keeps computing into a folder nobody will publish.
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != *parent) {
        exit_code = pipeline::kWorkerFailed;  // it died before we got here
        return;
      }
    }
    make_absolute(*job_dir);
    exit_code = pipeline::run_job(*job_dir, stages::default_registry());
  });
}

}  // namespace ppipe::cli
