#include "pipeline/orchestrator.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <deque>
#include <map>
#include <set>
#include <thread>

#include "pipeline/campaign_manifest.h"
#include "pipeline/interrupt.h"
#include "pipeline/job_ranks.h"
#include "pipeline/run_log.h"
#include "pipeline/stage_key.h"
#include "pipeline/worker.h"
#include "store/atomic_dir.h"
#include "store/file_lock.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace ppipe::pipeline {

int RunSummary::exit_code() const {
  if (interrupted) return 130;
  return failed + skipped > 0 ? 1 : 0;
}

namespace {

enum class NodeState { NotNeeded, Cached, Waiting, Ready, Running, Done, Failed, Skipped };

struct RunningJob {
  std::size_t node = 0;
  store::FileLock lock;
  std::string started_at;
  std::chrono::steady_clock::time_point began{};  // on the printer's clock
};

// A node's size for its cost: its (first) scene's sampling.target_n, 0
// when the recipe gives none.
std::int64_t size_of(const PlanNode& node, const Plan& plan) {
  const json& params = plan.scenes[node.scenes.front()].params;
  if (!params.contains("sampling")) return 0;
  const json& n = params["sampling"].value("target_n", json());
  return n.is_number_integer() ? n.get<std::int64_t>() : 0;
}

}  // namespace

struct Orchestrator::Schedule {
  std::vector<NodeState> state;
  std::vector<std::size_t> missing_inputs;
  std::vector<std::vector<std::size_t>> dependents;
  std::deque<std::size_t> ready;
  std::map<std::string, RunningJob> running;  // by key
  std::size_t finished = 0;
  std::size_t total = 0;
  bool stop_starting = false;
  std::string last_started_key;
  std::set<std::string> failed_keys;  // inputs that failed or were skipped, for group nodes
  std::map<std::size_t, std::vector<bool>> member_ok;  // group node -> which members are usable
  std::size_t skipped_groups = 0;
  std::map<std::size_t, int> retried;  // node -> times run again after a lost job
  std::vector<bool> forced;  // --force: recomputed although the store holds them
  CostEstimator costs;       // recorded wall times, for the ETA
  std::chrono::steady_clock::time_point started{};
  std::shared_ptr<spdlog::logger> log;
};

Orchestrator::Orchestrator(const Recipe& recipe, const stages::StageRegistry& registry,
                           store::ContentStore& store, ResultsDatabase& database,
                           Executor& executor, StatusPrinter& printer)
    : recipe_(recipe),
      registry_(registry),
      store_(store),
      database_(database),
      executor_(executor),
      printer_(printer) {}

std::string Orchestrator::describe(const PlanNode& node) const {
  const std::size_t first = node.scenes.front();
  std::string text = fmt::format("{} scene {} ({})", node.stage, scene_ids_[first],
                                 plan_.scenes[first].label);
  if (node.scenes.size() > 1) text += fmt::format(" +{} scenes", node.scenes.size() - 1);
  return text;
}

Job Orchestrator::job_for(const PlanNode& node) const {
  Job job{node.key, node.stage, store_.staging_dir(node.key), describe(node)};
  // A stage that runs MPI takes as many cores as it has ranks; `auto`
  // chooses them from the particles its inputs hold (settled by now).
  if (const stages::Stage* stage = registry_.find(node.stage)) {
    const stages::StageSpec& spec = stage->spec();
    if (!spec.cost.ranks_param.empty() && !node.group) {
      std::vector<fs::path> folders;
      for (const auto& [slot, key] : node.inputs) folders.push_back(store_.object_dir(key));
      const int limit =
          std::min(executor_.rank_limit(node.stage), recipe_.execution.max_mpi_ranks);
      job.cores = job_ranks(spec, node.params, particles_of_inputs(folders), limit);
    }
  }
  return job;
}

void Orchestrator::make_ready(std::size_t n, Schedule& schedule) {
  PlanNode& node = plan_.nodes[n];
  if (node.group) {
    // Now that every member is settled, the key says which ones failed.
    std::vector<bool> member_ok;
    bool any_ok = false;
    for (const auto& member : node.members) {
      bool ok = true;
      for (const auto& [slot, key] : member.inputs) ok = ok && !schedule.failed_keys.count(key);
      member_ok.push_back(ok);
      any_ok = any_ok || ok;
    }
    if (!any_ok) {
      schedule.state[n] = NodeState::Skipped;
      ++schedule.finished;
      ++schedule.skipped_groups;
      database_.record_failure(node, scene_ids_, RunStatus::Skipped, "every member scene failed", {});
      return;
    }
    if (std::find(member_ok.begin(), member_ok.end(), false) != member_ok.end()) {
      plan_.node_by_key.erase(node.key);
      node.key_text = group_key_text_with_failures(node, member_ok);
      node.key = key_from_text(node.key_text);
      plan_.node_by_key[node.key] = n;
    }
    schedule.member_ok[n] = member_ok;
  }
  schedule.state[n] = NodeState::Ready;
  schedule.ready.push_back(n);
}

void Orchestrator::start_job(std::size_t n, Schedule& schedule) {
  const PlanNode& node = plan_.nodes[n];
  const Job job = job_for(node);
  if (executor_.adopt(job)) {
    // An earlier run's job still computes this key (or finished since):
    // its folder is left as it is, and nothing is submitted twice.
    schedule.state[n] = NodeState::Running;
    schedule.last_started_key = node.key;
    schedule.log->info("re-attached to {} key {}", describe(node), node.key);
    return;
  }
  const fs::path out = store_.prepare_output(node.key);
  json inputs = json::object();
  json members = json::array();
  if (node.group) {
    const auto& ok = schedule.member_ok.at(n);
    for (std::size_t m = 0; m < node.members.size(); ++m) {
      const auto& member = node.members[m];
      const Scene& scene = plan_.scenes[member.scene];
      json point = json::object();
      for (const auto& [path, value] : scene.point) point[path] = value;
      json member_inputs = json::object();
      if (ok[m]) {
        for (const auto& [slot, key] : member.inputs) {
          member_inputs[slot] = store_.object_dir(key).string();
        }
      }
      members.push_back({{"point", point},
                         {"replicate", scene.replicate},
                         {"params", scene.params},
                         {"inputs", member_inputs},
                         {"ok", static_cast<bool>(ok[m])}});
    }
  } else {
    for (const auto& [slot, key] : node.inputs) inputs[slot] = store_.object_dir(key).string();
  }
  // The ranks chosen for `auto` reach the stage as its parameter (they
  // are not in the key).
  const stages::Stage* stage = registry_.find(node.stage);
  const json params = stage ? params_with_ranks(stage->spec(), node.params, job.cores) : node.params;
  write_job_file(store_.staging_dir(node.key),
                 {{"stage", node.stage},
                  {"stage_version", node.stage_version},
                  {"key", node.key},
                  {"params", params},
                  {"inputs", inputs},
                  {"members", members},
                  {"seed", node.seed.value_or(0)},
                  {"output_dir", out.string()},
                  {"checkpoint_dir", store_.checkpoint_dir(node.key).string()}});
  std::error_code ec;
  fs::remove(store_.staging_dir(node.key) / "failure.json", ec);
  fs::remove(store_.staging_dir(node.key) / "progress.txt", ec);
  fs::remove(store_.staging_dir(node.key) / "usage.json", ec);
  executor_.start(job);
  schedule.state[n] = NodeState::Running;
  schedule.last_started_key = node.key;
  schedule.log->info("start {} key {}", describe(node), node.key);
}

void Orchestrator::skip_dependents(std::size_t n, const std::string& reason, Schedule& schedule,
                                   RunSummary& summary) {
  schedule.failed_keys.insert(plan_.nodes[n].key);
  for (std::size_t d : schedule.dependents[n]) {
    if (schedule.state[d] != NodeState::Waiting) continue;
    if (plan_.nodes[d].group) {
      // A group stage runs without its failed members, and says so.
      if (--schedule.missing_inputs[d] == 0) make_ready(d, schedule);
      continue;
    }
    schedule.state[d] = NodeState::Skipped;
    ++summary.skipped;
    ++schedule.finished;
    database_.record_failure(plan_.nodes[d], scene_ids_, RunStatus::Skipped, reason, {});
    schedule.log->warn("skip {}: {}", describe(plan_.nodes[d]), reason);
    skip_dependents(d, reason, schedule, summary);
  }
}

void Orchestrator::finish_job(const JobOutcome& outcome, Schedule& schedule, RunSummary& summary,
                              const RunOptions& options) {
  auto it = schedule.running.find(outcome.key);
  if (it == schedule.running.end()) return;
  const std::size_t n = it->second.node;
  const PlanNode& node = plan_.nodes[n];
  RunInfo info{it->second.started_at, utc_now_iso8601(), outcome.wall_seconds, outcome.host,
               outcome.peak_rss_mb, outcome.cpu_seconds};
  const std::string description = describe(node);
  ++schedule.finished;

  JobStatus status = outcome.status;
  std::string message = outcome.message;
  if (status == JobStatus::Lost) {
    int& retried = schedule.retried[n];
    if (retried < options.retries) {
      // Checkpoints stay in staging/<key>/checkpoints: a LAMMPS stage
      // continues where the lost attempt stopped.
      ++retried;
      --schedule.finished;
      const std::string line = fmt::format("{}; running it again (retry {} of {})", message,
                                           retried, options.retries);
      schedule.log->warn("lost {}: {}", description, line);
      printer_.info(fmt::format("lost {}: {}", description, line));
      schedule.running.erase(it);  // releases the lock; start_job takes it again
      schedule.state[n] = NodeState::Ready;
      schedule.ready.push_front(n);
      return;
    }
    status = JobStatus::Failed;
    message = fmt::format("{} (after {} retr{})", message, retried, retried == 1 ? "y" : "ies");
  }
  json result;
  if (status == JobStatus::Succeeded) {
    try {
      const fs::path out = store_.staging_dir(node.key) / "out";
      result = json::parse(store::read_file(out / "result.json"));
      if (schedule.forced[n]) {
        using Republished = store::ContentStore::Republished;
        const Republished how =
            store_.republish(node.key, node.key_text, node.stage, node.stage_version);
        if (how == Republished::Unchanged) ++summary.unchanged;
        schedule.log->info("{} {}: {}", how == Republished::Replaced ? "replaced" : "kept",
                           description, how == Republished::Replaced
                                            ? "the recomputed result differs from the stored one"
                                            : "the recomputed result is the stored one, byte for byte");
      } else {
        store_.publish(node.key, node.key_text, node.stage, node.stage_version);
      }
    } catch (const std::exception& e) {
      status = JobStatus::Failed;
      message = std::string("could not publish the result: ") + e.what();
    }
  }
  if (status == JobStatus::Succeeded) {
    database_.record_success(node, scene_ids_, result,
                             plan_.scenes[node.scenes.front()].params["components"], info, false,
                             schedule.forced[n]);
    schedule.state[n] = NodeState::Done;
    ++summary.ran;
    schedule.log->info("done {} in {:.2f} s", description, outcome.wall_seconds);
    schedule.costs.add({node.stage, size_of(node, plan_), outcome.wall_seconds});
    printer_.finished(schedule.finished, schedule.total, description, outcome.wall_seconds);
    for (std::size_t d : schedule.dependents[n]) {
      if (schedule.state[d] == NodeState::Waiting && --schedule.missing_inputs[d] == 0) {
        make_ready(d, schedule);
      }
    }
  } else {
    const bool invalid = status == JobStatus::PhysicallyInvalid;
    const std::string shown = invalid ? "physically invalid: " + message : message;
    database_.record_failure(node, scene_ids_, invalid ? RunStatus::Invalid : RunStatus::Failed,
                             shown, info);
    schedule.state[n] = NodeState::Failed;
    ++summary.failed;
    schedule.log->error("FAILED {}: {}", description, shown);
    printer_.failure(description, shown);
    skip_dependents(n, fmt::format("input {} of scene {} failed", node.stage,
                                   scene_ids_[node.scenes.front()]),
                    schedule, summary);
    if (!options.keep_going) schedule.stop_starting = true;
  }
  schedule.running.erase(it);  // releases the lock, after publishing
}

ProgressView Orchestrator::progress_view(const Schedule& schedule) const {
  const auto now = printer_.now();
  const auto seconds_since = [&](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(now - t).count();
  };
  ProgressView view;
  view.finished = schedule.finished;
  view.total = schedule.total;
  view.elapsed_seconds = seconds_since(schedule.started);
  std::vector<RemainingStage> remaining;
  for (const auto& [key, job] : schedule.running) {
    const PlanNode& node = plan_.nodes[job.node];
    std::string progress;
    try {
      progress = store::read_file(store_.staging_dir(key) / "progress.txt");
    } catch (...) {
      // not written yet, or between two atomic replacements
    }
    while (!progress.empty() && (progress.back() == '\n' || progress.back() == '\r')) {
      progress.pop_back();
    }
    view.running.push_back(describe(node) + (progress.empty() ? "" : " " + progress));
    remaining.push_back({schedule.costs.estimate(node.stage, size_of(node, plan_)),
                         seconds_since(job.began)});
  }
  for (std::size_t n = 0; n < plan_.nodes.size(); ++n) {
    const NodeState state = schedule.state[n];
    if (state != NodeState::Waiting && state != NodeState::Ready) continue;
    remaining.push_back({schedule.costs.estimate(plan_.nodes[n].stage, size_of(plan_.nodes[n], plan_)),
                         0.0});
  }
  view.eta_seconds = eta_seconds(remaining, executor_.capacity());
  return view;
}

RunSummary Orchestrator::run(const RunOptions& options) {
  RunSummary summary;
  plan_ = make_plan(recipe_, registry_);
  database_.register_campaign(recipe_.campaign, fs::absolute(recipe_.file).string(),
                              recipe_.text_digest, recipe_.seed, plan_.scenes, scene_ids_);

  // What is already there (verified), what the requested outputs need.
  const std::size_t count = plan_.nodes.size();
  std::vector<bool> present(count);
  for (std::size_t n = 0; n < count; ++n) {
    present[n] = store_.lookup(plan_.nodes[n].key) == store::LookupResult::Valid;
  }
  // What the whole campaign needs is recorded (plan, manifest) whatever
  // this run is asked to do: gc keeps what the other scenes use.
  const std::vector<bool> needed_by_campaign = needed_nodes(plan_, recipe_, registry_, present);
  const TargetSelection selection =
      select_targets(plan_, recipe_, registry_, present, options.targets);
  const std::vector<bool>& needed = selection.needed;
  std::vector<bool> recorded(count);
  for (std::size_t n = 0; n < count; ++n) {
    recorded[n] = needed_by_campaign[n] || needed[n] || present[n];
  }

  Plan recorded_plan;  // only the nodes worth an entry in the database
  std::vector<bool> recorded_present;
  recorded_plan.scenes = plan_.scenes;
  for (std::size_t n = 0; n < count; ++n) {
    if (!recorded[n]) continue;
    recorded_plan.nodes.push_back(plan_.nodes[n]);
    recorded_present.push_back(present[n]);
  }
  database_.record_plan(recorded_plan, scene_ids_, recorded_present);
  for (std::size_t n = 0; n < count; ++n) {
    if (present[n] && !database_.has_object(plan_.nodes[n].key)) {
      index_stored_object(store_, database_, plan_.nodes[n], scene_ids_,
                          plan_.scenes[plan_.nodes[n].scenes.front()].params["components"]);
    }
  }
  const Provenance provenance = provenance_of_this_run(recipe_);
  database_.record_provenance(recipe_.campaign, provenance);
  write_campaign_manifest(store_, recipe_.campaign,
                          campaign_manifest(recipe_, plan_, scene_ids_, recorded, &provenance));

  Schedule schedule;
  schedule.forced = selection.forced;
  schedule.state.assign(count, NodeState::NotNeeded);
  schedule.missing_inputs.assign(count, 0);
  schedule.dependents.resize(count);
  for (std::size_t n = 0; n < count; ++n) {
    if (!needed[n]) continue;
    ++summary.stages;
    if (present[n] && !selection.forced[n]) {
      schedule.state[n] = NodeState::Cached;
      ++summary.cached;
      continue;
    }
    schedule.state[n] = NodeState::Waiting;
    ++schedule.total;
    if (selection.forced[n]) ++summary.forced;
    for (const auto& [stage, key] : plan_.nodes[n].inputs) {
      const std::size_t input = plan_.node_by_key[key];
      schedule.dependents[input].push_back(n);
      if (!present[input] || selection.forced[input]) ++schedule.missing_inputs[n];
    }
  }
  for (const auto& line : selection.left_out) {
    printer_.info("not run (not all its scenes are selected): " + line);
  }
  printer_.info(fmt::format("{}: {} scenes, {} stages: {} cached, {} to run{}", recipe_.campaign,
                            plan_.scenes.size(), summary.stages, summary.cached, schedule.total,
                            summary.forced ? fmt::format(" ({} forced)", summary.forced) : ""));
  if (schedule.total == 0) return summary;

  schedule.log = open_run_log(store_.logs_dir() / "ppipe.log");
  schedule.log->flush_on(spdlog::level::info);
  schedule.log->info("campaign {}: {} stages to run", recipe_.campaign, schedule.total);
  schedule.started = printer_.now();
  for (const StageCost& cost : database_.recorded_costs()) schedule.costs.add(cost);
  for (std::size_t n = 0; n < count; ++n) {
    if (schedule.state[n] == NodeState::Waiting && schedule.missing_inputs[n] == 0) {
      make_ready(n, schedule);
    }
  }

  std::deque<std::size_t> blocked;  // locked by another process right now
  while (!schedule.ready.empty() || !schedule.running.empty() || !blocked.empty()) {
    if (interrupt_requested()) {
      executor_.cancel_all();
      summary.stopped = schedule.running.size();
      for (auto& [key, job] : schedule.running) {
        database_.record_failure(plan_.nodes[job.node], scene_ids_, RunStatus::Interrupted,
                                 "interrupted", {job.started_at, utc_now_iso8601(), 0.0, ""});
      }
      schedule.running.clear();
      summary.interrupted = true;
      schedule.log->warn("interrupted");
      break;
    }
    while (!schedule.stop_starting && executor_.running() < executor_.capacity() &&
           (!schedule.ready.empty() || !blocked.empty())) {
      const bool from_blocked = schedule.ready.empty();
      const std::size_t n = from_blocked ? blocked.front() : schedule.ready.front();
      const PlanNode& node = plan_.nodes[n];
      // A job takes its slots, or waits for them; one larger than the
      // whole capacity runs alone rather than never.
      const std::size_t slots = executor_.slots_for(job_for(node));
      if (executor_.running() > 0 && executor_.running() + slots > executor_.capacity()) break;
      (from_blocked ? blocked : schedule.ready).pop_front();
      store::FileLock lock = store::FileLock::try_acquire(store_.lock_file(node.key));
      if (!lock.locked()) {
        blocked.push_back(n);
        if (from_blocked) break;  // everything left is blocked: wait a little
        continue;
      }
      if (!schedule.forced[n] && store_.lookup(node.key) == store::LookupResult::Valid) {
        // Another run published it while we waited for the lock.
        index_stored_object(store_, database_, node, scene_ids_,
                            plan_.scenes[node.scenes.front()].params["components"]);
        schedule.state[n] = NodeState::Cached;
        ++summary.cached;
        ++schedule.finished;
        for (std::size_t d : schedule.dependents[n]) {
          if (schedule.state[d] == NodeState::Waiting && --schedule.missing_inputs[d] == 0) {
            make_ready(d, schedule);
          }
        }
        continue;
      }
      schedule.running[node.key] = {n, std::move(lock), utc_now_iso8601(), printer_.now()};
      try {
        start_job(n, schedule);
      } catch (const std::exception& e) {
        // E.g. a staging folder that is a planted link: this stage fails,
        // and says why; nothing was written through it.
        JobOutcome refused;
        refused.key = node.key;
        refused.message = std::string("could not start: ") + e.what();
        finish_job(refused, schedule, summary, options);
      }
    }
    if (schedule.running.empty()) {
      if (schedule.stop_starting || (schedule.ready.empty() && blocked.empty())) break;
      if (printer_.wants_progress()) printer_.progress(progress_view(schedule));
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      continue;
    }
    const auto outcome = executor_.wait_for_one(std::chrono::milliseconds(200));
    if (outcome) {
      finish_job(*outcome, schedule, summary, options);
    } else if (printer_.wants_progress()) {
      printer_.progress(progress_view(schedule));
    }
  }
  printer_.done();
  summary.skipped += schedule.skipped_groups;
  summary.not_started = schedule.ready.size() + blocked.size();
  for (std::size_t n = 0; n < count; ++n) {
    if (schedule.state[n] == NodeState::Waiting) ++summary.not_started;
  }
  return summary;
}

}  // namespace ppipe::pipeline
