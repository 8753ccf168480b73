// Runs a campaign: plans it, finds what the store already holds, runs the
// rest through an executor in dependency order, publishes each result
// atomically, and records every outcome in the database, one transaction
// per finished stage. The only writer of the store's objects and of the
// database.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "pipeline/executor.h"
#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "pipeline/results_database.h"
#include "pipeline/run_targets.h"
#include "pipeline/status_printer.h"
#include "stages/registry.h"
#include "store/content_store.h"

namespace ppipe::pipeline {

// A dry run does not go through the orchestrator, which writes the
// database and the manifest before anything runs (pipeline/dry_run.h).
struct RunOptions {
  bool keep_going = false;  // on a failure, run everything that does not depend on it
  // How often a job the executor lost (JobStatus::Lost: a node failed, a
  // time limit struck) is run again before it counts as failed.
  int retries = 0;
  // --scene, --until, --force (pipeline/run_targets.h). The database and
  // the manifest still record the whole campaign: a partial run forgets
  // nothing that the rest of the campaign uses.
  RunTargets targets;
};

struct RunSummary {
  std::size_t stages = 0;   // distinct stage instances the outputs need
  std::size_t cached = 0;
  std::size_t forced = 0;   // of the stages to run, those --force recomputes
  std::size_t unchanged = 0;  // forced ones whose new bytes equal the stored ones
  std::size_t ran = 0;
  std::size_t failed = 0;   // errors and physically invalid results
  std::size_t skipped = 0;  // not run because an input failed
  std::size_t stopped = 0;  // running when an interrupt stopped them
  std::size_t not_started = 0;  // left when the run stopped early (failure or interrupt)
  bool interrupted = false;
  // Every stage instance is counted once:
  // ran + cached + failed + skipped + stopped + not_started == stages.
  // 0 all done, 1 a stage failed, 130 interrupted.
  int exit_code() const;
};

class Orchestrator {
 public:
  Orchestrator(const Recipe& recipe, const stages::StageRegistry& registry,
               store::ContentStore& store, ResultsDatabase& database, Executor& executor,
               StatusPrinter& printer);

  RunSummary run(const RunOptions& options);

 private:
  struct Schedule;
  std::string describe(const PlanNode& node) const;
  Job job_for(const PlanNode& node) const;
  void start_job(std::size_t node, Schedule& schedule);
  void finish_job(const JobOutcome& outcome, Schedule& schedule, RunSummary& summary,
                  const RunOptions& options);
  void skip_dependents(std::size_t node, const std::string& reason, Schedule& schedule,
                       RunSummary& summary);
  void make_ready(std::size_t node, Schedule& schedule);
  ProgressView progress_view(const Schedule& schedule) const;

  const Recipe& recipe_;
  const stages::StageRegistry& registry_;
  store::ContentStore& store_;
  ResultsDatabase& database_;
  Executor& executor_;
  StatusPrinter& printer_;
  Plan plan_;
  std::vector<std::int64_t> scene_ids_;
};

}  // namespace ppipe::pipeline
