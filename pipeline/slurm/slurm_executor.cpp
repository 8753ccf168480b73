#include "pipeline/slurm/slurm_executor.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <thread>

#include "pipeline/slurm/slurm_outcome.h"
#include "pipeline/slurm/slurm_submission.h"

namespace ppipe::pipeline {

namespace {

// The tasks squeue listed, by array and index.
using TaskIndex = std::map<std::pair<std::string, int>, const SlurmTaskState*>;

TaskIndex index_tasks(const std::vector<SlurmTaskState>& tasks) {
  TaskIndex index;
  for (const auto& t : tasks) index[{t.array_job_id, t.task}] = &t;
  return index;
}

// The task whose command is this job script (squeue shows the script
// followed by its arguments): how a task is found while sbatch's answer,
// its id, is not known.
const SlurmTaskState* find_by_script(const std::vector<SlurmTaskState>& tasks,
                                     const std::filesystem::path& script, int task) {
  const std::string prefix = script.string();
  for (const auto& t : tasks) {
    if (t.task != task || t.command.rfind(prefix, 0) != 0) continue;
    if (t.command.size() == prefix.size() || t.command[prefix.size()] == ' ') return &t;
  }
  return nullptr;
}

std::string describe_request(const ResourceRequest& r) {
  const std::string cores = r.tasks > 1 ? fmt::format("{} tasks", r.tasks)
                                        : fmt::format("{} cpu{}", r.cpus, r.cpus == 1 ? "" : "s");
  return fmt::format("{}, {} MB, {} min", cores, r.memory_mb, r.time_minutes);
}

}  // namespace

SlurmExecutor::SlurmExecutor(SlurmClient& client, SlurmExecutorConfig config)
    : client_(client),
      config_(std::move(config)),
      poll_delay_(config_.settings.poll_seconds),
      next_poll_(Clock::now()),
      next_submission_(Clock::now()) {
  if (config_.settings.max_jobs_in_flight == 0) config_.settings.max_jobs_in_flight = 1;
}

void SlurmExecutor::say(const std::string& line) const {
  if (config_.report) config_.report(line);
}

void SlurmExecutor::start(const Job& job) { waiting_.push_back(job); }

bool SlurmExecutor::adopt(const Job& job) {
  const auto record = read_slurm_record(job.job_dir);
  if (!record) return false;
  in_flight_[job.key] = {job, *record, Clock::now()};
  // Ask soon: what happened while no one was watching decides what is next.
  next_poll_ = std::min(next_poll_, Clock::now());
  return true;
}

std::optional<JobOutcome> SlurmExecutor::wait_for_one(std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (!finished_.empty()) {
      JobOutcome outcome = std::move(finished_.front());
      finished_.pop_front();
      return outcome;
    }
    // Only once every outcome of the last poll has been handed out, so that
    // the jobs they made ready go out together, in one round.
    if (!waiting_.empty() && Clock::now() >= next_submission_) submit_waiting();
    if (!in_flight_.empty() && Clock::now() >= next_poll_) poll();
    if (!finished_.empty()) continue;
    const auto now = Clock::now();
    if (now >= deadline) return std::nullopt;
    auto wake = std::min(deadline, next_poll_);
    if (!waiting_.empty()) wake = std::min(wake, next_submission_);
    if (in_flight_.empty() && waiting_.empty()) wake = deadline;
    std::this_thread::sleep_for(std::max(std::chrono::duration_cast<std::chrono::milliseconds>(wake - now),
                                         std::chrono::milliseconds(1)));
  }
}

void SlurmExecutor::submit_waiting() {
  std::map<ResourceRequest, std::vector<Job>> groups;
  for (const Job& job : waiting_) {
    ResourceRequest request = config_.resources ? config_.resources(job) : ResourceRequest{};
    const auto escalated = escalation_.find(job.key);
    if (escalated != escalation_.end()) {
      request.time_minutes *= escalated->second.time_factor;
      request.memory_mb *= escalated->second.memory_factor;
    }
    groups[request].push_back(job);
  }
  waiting_.clear();
  for (const auto& [request, jobs] : groups) {
    for (std::size_t first = 0; first < jobs.size(); first += kMaxArrayTasks) {
      const std::size_t last = std::min(jobs.size(), first + kMaxArrayTasks);
      submit_array(request, std::vector<Job>(jobs.begin() + first, jobs.begin() + last));
    }
  }
}

void SlurmExecutor::submit_array(const ResourceRequest& resources, const std::vector<Job>& jobs) {
  std::vector<std::filesystem::path> job_dirs;
  for (const Job& job : jobs) job_dirs.push_back(job.job_dir);
  SubmissionFiles files;
  try {
    files = write_submission(config_.submissions_dir, job_dirs);
  } catch (const std::exception& e) {
    for (const Job& job : jobs) {
      JobOutcome outcome;
      outcome.key = job.key;
      outcome.message = std::string("could not write the Slurm submission: ") + e.what();
      finished_.push_back(outcome);
    }
    return;
  }
  // Recorded before sbatch runs: if this process dies while sbatch works,
  // the next run finds these tasks by their script in squeue's listing
  // and takes them over instead of submitting them again.
  std::vector<SlurmJobRecord> records;
  for (std::size_t t = 0; t < jobs.size(); ++t) {
    SlurmJobRecord record{files.dir, files.script, static_cast<int>(t), "", files.task_log(static_cast<int>(t))};
    write_slurm_record(jobs[t].job_dir, record);
    records.push_back(record);
  }
  ArraySubmission submission;
  submission.script = files.script;
  submission.script_arguments = {config_.worker_binary.string(), "worker", "--task-list",
                                 files.task_list.string()};
  submission.job_name = config_.job_name;
  submission.log_pattern = files.log_pattern;
  submission.tasks = jobs.size();
  submission.resources = resources;
  submission.partition = config_.settings.partition;
  submission.account = config_.settings.account;
  submission.qos = config_.settings.qos;
  submission.extra_options = config_.settings.sbatch_options;

  std::string array_job_id;
  try {
    array_job_id = client_.submit(submission);
  } catch (const SlurmError& e) {
    ++refused_submissions_;
    if (refused_submissions_ >= kMaxSubmissionAttempts) {
      for (const Job& job : jobs) {
        remove_slurm_record(job.job_dir);
        JobOutcome outcome;
        outcome.key = job.key;
        outcome.message = fmt::format("Slurm refused the job {} times; last: {}",
                                      refused_submissions_, e.what());
        finished_.push_back(outcome);
      }
      return;
    }
    // It may still have reached the controller (sbatch timed out after it
    // was accepted): the next listing says. Those not in it go out again.
    for (std::size_t t = 0; t < jobs.size(); ++t) {
      in_flight_[jobs[t].key] = {jobs[t], records[t], Clock::now()};
    }
    back_off(e.what());
    next_submission_ = next_poll_;
    return;
  }
  refused_submissions_ = 0;
  try {
    write_array_job_id(files.dir, array_job_id);
  } catch (const std::exception&) {
    // The records without the id still find the tasks by their script.
  }
  std::map<std::string, int> stages;
  for (std::size_t t = 0; t < jobs.size(); ++t) {
    records[t].array_job_id = array_job_id;
    in_flight_[jobs[t].key] = {jobs[t], records[t], Clock::now()};
    ++stages[jobs[t].stage];
  }
  std::string what;
  for (const auto& [stage, count] : stages) {
    what += fmt::format("{}{} {}", what.empty() ? "" : ", ", count, stage);
  }
  say(fmt::format("submitted Slurm array {}: {} job{} ({}; {}); logs in {}", array_job_id,
                  jobs.size(), jobs.size() == 1 ? "" : "s", what, describe_request(resources),
                  files.dir.string()));
  next_poll_ = std::max(next_poll_, Clock::now() + std::chrono::duration_cast<Clock::duration>(poll_delay_));
}

void SlurmExecutor::back_off(const std::string& what) {
  const std::chrono::duration<double> longest(16.0 * config_.settings.poll_seconds);
  poll_delay_ = std::min(std::max(poll_delay_ * 2.0, std::chrono::duration<double>(config_.settings.poll_seconds)),
                         longest);
  next_poll_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(poll_delay_);
  say(fmt::format("{}; asking Slurm again in {:.0f} s", what, poll_delay_.count()));
}

void SlurmExecutor::poll() {
  const auto asked = Clock::now();
  std::vector<SlurmTaskState> tasks;
  try {
    tasks = client_.list_jobs(config_.job_name);
  } catch (const SlurmError& e) {
    back_off(e.what());
    return;
  }
  // A slow controller is asked less often: at most a tenth of the time
  // goes into asking it.
  const std::chrono::duration<double> took = Clock::now() - asked;
  poll_delay_ = std::max(std::chrono::duration<double>(config_.settings.poll_seconds), took * 10.0);
  next_poll_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(poll_delay_);

  const TaskIndex index = index_tasks(tasks);
  std::vector<std::string> keys;
  for (const auto& [key, tracked] : in_flight_) keys.push_back(key);
  for (const std::string& key : keys) {
    TrackedJob& tracked = in_flight_.at(key);
    SlurmJobRecord& record = tracked.record;
    const SlurmTaskState* task = nullptr;
    if (!record.array_job_id.empty()) {
      const auto found = index.find({record.array_job_id, record.task});
      if (found != index.end()) task = found->second;
    } else {
      task = find_by_script(tasks, record.script, record.task);
      if (task) {
        record.array_job_id = task->array_job_id;
        try {
          write_array_job_id(record.submission, record.array_job_id);
        } catch (const std::exception&) {
        }
      }
    }
    if (!task) {
      if (record.array_job_id.empty()) {
        // Never reached Slurm (sbatch refused it, or the run died first),
        // and nothing ran: it goes out in the next round.
        JobOutcome outcome = outcome_without_slurm_state(tracked.job, record);
        if (outcome.status == JobStatus::Lost) {
          remove_slurm_record(tracked.job.job_dir);
          waiting_.push_back(tracked.job);
          in_flight_.erase(key);
          continue;
        }
        finish(key, outcome, "");
        continue;
      }
      finish(key, outcome_without_slurm_state(tracked.job, record), "");
      continue;
    }
    if (classify_slurm_state(task->state) == SlurmStateKind::InFlight) continue;
    JobOutcome outcome = outcome_from_slurm_state(tracked.job, record, task->state, task->reason);
    outcome.host = task->nodes;
    finish(key, std::move(outcome), task->state);
  }
}

void SlurmExecutor::finish(const std::string& key, JobOutcome outcome, const std::string& state) {
  TrackedJob& tracked = in_flight_.at(key);
  outcome.wall_seconds = std::chrono::duration<double>(Clock::now() - tracked.started).count();
  if (state == "TIMEOUT") escalation_[key].time_factor *= 2;
  if (state == "OUT_OF_MEMORY") escalation_[key].memory_factor *= 2;
  remove_slurm_record(tracked.job.job_dir);
  finished_.push_back(std::move(outcome));
  in_flight_.erase(key);
}

void SlurmExecutor::cancel_all() {
  waiting_.clear();
  finished_.clear();
  if (in_flight_.empty()) return;
  std::vector<SlurmTaskState> tasks;
  try {
    tasks = client_.list_jobs(config_.job_name);
  } catch (const SlurmError&) {
    // Cancel what is known by id; those still without one keep their record.
  }
  std::set<std::string> arrays;
  for (auto& [key, tracked] : in_flight_) {
    if (tracked.record.array_job_id.empty()) {
      const auto* found = find_by_script(tasks, tracked.record.script, tracked.record.task);
      if (found) tracked.record.array_job_id = found->array_job_id;
    }
    if (!tracked.record.array_job_id.empty()) arrays.insert(tracked.record.array_job_id);
  }
  try {
    client_.cancel({arrays.begin(), arrays.end()});
  } catch (const SlurmError& e) {
    say(fmt::format("could not cancel this campaign's Slurm jobs ({}): the next run re-attaches "
                    "to them", e.what()));
    in_flight_.clear();
    return;
  }
  // Wait until they have left the queue (their processes ended), so that
  // nothing of this campaign still writes into a staging folder.
  const auto deadline = Clock::now() + std::chrono::seconds(30);
  while (Clock::now() < deadline) {
    bool any_left = false;
    try {
      for (const auto& t : client_.list_jobs(config_.job_name)) {
        if (arrays.count(t.array_job_id) && classify_slurm_state(t.state) == SlurmStateKind::InFlight) {
          any_left = true;
        }
      }
    } catch (const SlurmError&) {
      any_left = true;
    }
    if (!any_left) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (auto& [key, tracked] : in_flight_) {
    if (!tracked.record.array_job_id.empty()) remove_slurm_record(tracked.job.job_dir);
  }
  say(fmt::format("cancelled {} Slurm array{} of this campaign", arrays.size(),
                  arrays.size() == 1 ? "" : "s"));
  in_flight_.clear();
}

}  // namespace ppipe::pipeline
