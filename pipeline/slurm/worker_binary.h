// The ppipe a Slurm task runs: STORE/bin/ppipe-worker-<16 hex digits of
// its content digest>, a copy of the orchestrator's own binary on the
// shared filesystem. A local worker runs /proc/<pid>/exe, which a compute
// node cannot see and which is gone once the orchestrator dies; the copy
// outlives both, and a rebuild of build/ppipe during a campaign changes
// nothing for the tasks still queued.
#pragma once

#include <filesystem>

namespace ppipe::pipeline {

// Copies this process's binary into `bin_dir` (once per content) and
// returns the copy. A file of that name with other content (or a link) is
// replaced; the copy is written under a temporary name first.
std::filesystem::path pin_worker_binary(const std::filesystem::path& bin_dir);

}  // namespace ppipe::pipeline
