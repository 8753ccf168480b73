#include "stages/lammps/driver_loop.h"

#include <fmt/format.h>
#include <lammps/library.h>
#include <mpi.h>
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "stages/lammps/checkpoint_files.h"
#include "stages/lammps/contact_classes.h"
#include "stages/lammps/driver_control.h"
#include "stages/lammps/driver_outcome.h"
#include "stages/lammps/lammps_input.h"
#include "stages/lammps/lammps_snapshot.h"
#include "stages/lammps/neighbor_skin_rule.h"
#include "stages/lammps/project_styles.h"
#include "stages/lammps/run_artifact.h"
#include "stages/lammps/run_checks.h"
#include "stages/physics/contact_mechanics.h"
#include "stages/physics/equilibrium_criteria.h"

namespace ppipe::lammps {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

bool process_alive(int pid) { return ::kill(pid, 0) == 0 || errno != ESRCH; }

// Whether a halt fix would have stopped the run at this state: the same
// limits, checked once more at the end of a chunk, because a halt that
// fires on a chunk's last step leaves the run complete (done == chunk).
bool past_halt_limits(const LammpsSnapshot& snapshot, const PackingAnalysis& analysis,
                      const HaltLimits& limits) {
  return !snapshot.box_finite || !(snapshot.cell.volume() <= limits.volume_limit) ||
         !(analysis.kinetic_energy <= limits.kinetic_energy_limit);
}

class DriverRun {
 public:
  explicit DriverRun(DriverControl control);
  ~DriverRun();
  DriverRun(const DriverRun&) = delete;
  DriverRun& operator=(const DriverRun&) = delete;

  int run();
  int ranks() const { return ranks_; }

 private:
  void command(const std::string& block) { lammps_commands_string(handle_, block.c_str()); }
  void say(const std::string& line) const;
  // The control with the barostat at the pressure of the current stage.
  DriverControl stage_control() const;
  // Ends the first stage of a staged compression: the barostat at P.
  void end_precompression();
  void start_fresh();
  void resume(const Checkpoint& checkpoint);
  // Continues an uninterrupted run from the checkpoint it has just written,
  // exactly as a rerun after a kill would: see the comment at its call.
  void continue_from_own_checkpoint();
  // Runs up to `steps` steps; returns how many ran (fewer: fix halt).
  std::int64_t run_steps(std::int64_t steps);
  // Rank 0's answer on every rank: the branch after it is collective, and
  // on another node the pid names nothing.
  bool watched_process_gone() const;
  HaltLimits halt_limits() const;
  TimeSeriesRow record(const LammpsSnapshot& snapshot, const PackingAnalysis& analysis);
  void remember_for_next_check(const PackingAnalysis& analysis);
  void set_timestep(const PackingAnalysis& analysis);
  // The skin of the next chunk (neighbor_skin_rule.h), from the last two checks.
  void set_neighbor_skin();
  void write_progress(const TimeSeriesRow& row) const;
  void write_checkpoint();
  json summary(const TimeSeriesRow* row, const PackingAnalysis* analysis) const;
  int finish(DriverStatus status, const std::string& reason, const TimeSeriesRow* row,
             const PackingAnalysis* analysis, const ExitDecision* decision = nullptr,
             const CriterionValues* values = nullptr);

  DriverControl control_;
  ContactForceModel model_;
  void* handle_ = nullptr;
  int rank_ = 0;
  int ranks_ = 1;
  DriverState state_;
  std::int64_t initial_atoms_ = 0;
  double total_mass_ = 0.0;
  double initial_volume_ = 0.0;  // of the stage's start state
  ParticleClasses classes_;      // size class and component of each atom
  double skin_in_force_ = 0.0;   // the neighbour skin LAMMPS has now
  std::int64_t steps_this_attempt_ = 0;
  // Where this attempt's wall time goes: LAMMPS's own runs, the driver's
  // checks (gathering the atoms, the contact analysis, the criteria, the
  // progress line) and its checkpoints (write, commit, read back). The rest
  // is the start (the data file, the first analysis).
  double loop_seconds_ = 0.0;
  double check_seconds_ = 0.0;
  double checkpoint_seconds_ = 0.0;
  std::optional<Clock::time_point> check_started_;  // a check in progress
  Clock::time_point started_ = Clock::now();
  std::optional<LammpsSnapshot> last_snapshot_;
};

DriverRun::DriverRun(DriverControl control)
    : control_(std::move(control)), model_(control_.contact) {
  // No log.lammps or log.cite in the working folder; the screen (stdout of
  // rank 0) is the log, which the stage captures.
  std::vector<std::string> words = {"ppipe-lammps", "-log", "none", "-nocite", "-echo", "screen"};
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  handle_ = lammps_open_no_mpi(static_cast<int>(argv.size()), argv.data(), nullptr);
  register_project_styles(handle_);
  rank_ = lammps_extract_setting(handle_, "world_rank");
  ranks_ = lammps_extract_setting(handle_, "world_size");
}

DriverRun::~DriverRun() {
  lammps_close(handle_);
  lammps_mpi_finalize();
}

void DriverRun::say(const std::string& line) const {
  if (rank_ != 0) return;
  std::printf("ppipe-lammps: %s\n", line.c_str());
  std::fflush(stdout);
}

DriverControl DriverRun::stage_control() const {
  DriverControl c = control_;
  if (state_.precompressing) c.barostat.pressure *= c.barostat.precompression_factor;
  return c;
}

void DriverRun::end_precompression() {
  state_.precompressing = false;
  state_.precompression_end_step = state_.step;
  // The criteria must hold anew at P.
  state_.satisfied.clear();
  // A fix defined again under its ID replaces the old one; the new
  // barostat starts at rest from the current cell.
  command(integrator_command(stage_control().barostat));
  say(fmt::format("precompression at {} x P ended at step {}; on at P",
                  control_.barostat.precompression_factor, state_.step));
}

void DriverRun::start_fresh() {
  state_.precompressing =
      control_.barostat.enabled && control_.barostat.precompression_factor > 1.0;
  command(fresh_setup_commands(control_));
  skin_in_force_ = control_.neighbor.skin;
  command(model_commands(stage_control()));
  command("run 0 post no\n");  // forces and pressure of the start state
}

void DriverRun::resume(const Checkpoint& checkpoint) {
  state_ = checkpoint.state;
  command(resume_setup_commands(checkpoint.restart_file));
  skin_in_force_ = control_.neighbor.skin;
  command(model_commands(stage_control()));
  command(timestep_command(checkpoint.state.timestep));
  state_.resumed_from_step = checkpoint.step;
  if (checkpoint.state.mpi_ranks != ranks_) state_.rank_count_changed = true;
  state_.mpi_ranks = ranks_;
}

void DriverRun::continue_from_own_checkpoint() {
  // Rank 0 committed the checkpoint's files; the others read them next.
  if (ranks_ > 1) MPI_Barrier(MPI_Comm_f2c(lammps_get_mpi_comm(handle_)));
  const std::optional<Checkpoint> written =
      newest_checkpoint(control_.run_dir, control_.run_identity);
  if (!written || written->step != state_.step) {
    throw std::runtime_error(
        fmt::format("the checkpoint of step {} cannot be read back", state_.step));
  }
  // `clear` rebuilds LAMMPS's style tables: the project's styles again.
  command("clear\n");
  register_project_styles(handle_);
  // What this attempt has spent stays its own; the physical state is the
  // one read back, as a rerun would read it.
  const DriverState spent = state_;
  resume(*written);
  state_.wall_seconds_before = spent.wall_seconds_before;
  state_.loop_seconds_before = spent.loop_seconds_before;
  state_.check_seconds_before = spent.check_seconds_before;
  state_.checkpoint_seconds_before = spent.checkpoint_seconds_before;
  state_.steps_run_before = spent.steps_run_before;
  state_.attempts_before = spent.attempts_before;
  state_.resumed_from_step = spent.resumed_from_step;
  state_.rank_count_changed = spent.rank_count_changed;
}

// The halt limits of the next chunk: the exploding kinetic energy
// (run_checks.h; measured: a too large timestep takes 200 particles from
// 1e-3 to 5e2 within 100 steps), and for a compression twice the cell it
// started in (it starts at phi0 and the barostat pushes inwards; a cell
// that grows beyond that has blown up). Without the barostat the cell is
// fixed.
HaltLimits DriverRun::halt_limits() const {
  HaltLimits limits;
  limits.initial_volume = initial_volume_;
  limits.volume_limit =
      control_.barostat.enabled ? 2.0 * initial_volume_ : std::numeric_limits<double>::max();
  limits.kinetic_energy_limit =
      exploding_kinetic_energy(total_mass_, control_.timestep.smallest_diameter,
                               model_.effective_modulus(), control_.unstable_relative_overlap);
  limits.unstable_relative_overlap = control_.unstable_relative_overlap;
  return limits;
}

std::int64_t DriverRun::run_steps(std::int64_t steps) {
  const HaltLimits limits = halt_limits();
  command(halt_limit_commands(limits.kinetic_energy_limit, limits.volume_limit));
  const std::int64_t first = current_step(handle_);
  const auto start = Clock::now();
  command(fmt::format("run {} pre yes post no\n", steps));
  loop_seconds_ += seconds_since(start);
  const std::int64_t done = current_step(handle_) - first;
  steps_this_attempt_ += done;
  state_.time += static_cast<double>(done) * state_.timestep;
  state_.step += done;
  return done;
}

bool DriverRun::watched_process_gone() const {
  int gone = rank_ == 0 && !process_alive(control_.watch_pid) ? 1 : 0;
  if (ranks_ > 1) MPI_Bcast(&gone, 1, MPI_INT, 0, MPI_Comm_f2c(lammps_get_mpi_comm(handle_)));
  return gone != 0;
}

TimeSeriesRow DriverRun::record(const LammpsSnapshot& s, const PackingAnalysis& a) {
  TimeSeriesRow row = time_series_row(state_, a, s.pressure, box_matrix(s.cell));
  ContactClassCounts counts = count_contact_classes(classes_, a);
  row.contacts_small_small = counts.small_small;
  row.contacts_small_large = counts.small_large;
  row.contacts_large_large = counts.large_large;
  row.contact_numbers = std::move(counts.contact_numbers);
  row.neighbor_skin = skin_in_force_;
  state_.rows.push_back(row);
  return row;
}

void DriverRun::remember_for_next_check(const PackingAnalysis& a) {
  state_.has_previous = true;
  state_.previous_rattler_fraction = a.rattler_fraction;
  state_.previous_mean_coordination = a.mean_coordination;
}

void DriverRun::set_timestep(const PackingAnalysis& a) {
  const TimestepSchedule& s = control_.timestep;
  const double speed =
      timestep_reference_speed(s, model_.effective_modulus(), a.max_speed, a.max_relative_overlap);
  // The cell's volumes at the checks of the interval before this update
  // (the current check's row is already recorded): the rows, not LAMMPS,
  // so that a resumed run sees the same ones.
  // Without periodic updates (update_interval 0) the one update at the end
  // of the initial steps looks back over all of them.
  const std::int64_t window = s.update_interval > 0 ? s.update_interval : state_.step;
  std::vector<double> volumes;
  for (const TimeSeriesRow& row : state_.rows) {
    if (row.step >= state_.step - window) {
      volumes.push_back(cell_volume(row));
    }
  }
  const double growth_limit = timestep_growth_limit(s, relative_volume_range(volumes));
  state_.timestep = limited_timestep(
      state_.timestep, scheduled_timestep(s, model_.effective_modulus(), state_.step, speed),
      growth_limit);
  command(timestep_command(state_.timestep));
}

void DriverRun::set_neighbor_skin() {
  const NeighborSettings& n = control_.neighbor;
  double skin = n.skin;
  const auto& rows = state_.rows;
  if (control_.barostat.enabled && rows.size() >= 2) {
    const TimeSeriesRow& before = rows[rows.size() - 2];
    const TimeSeriesRow& last = rows.back();
    skin = collapse_neighbor_skin(before.box_h, last.box_h, last.step - before.step, n.skin,
                                  n.max_skin);
  }
  if (skin == skin_in_force_) return;
  // `neighbor` between runs changes the skin only; neigh_modify's settings stay.
  command(fmt::format("neighbor {:.17g} {}\n", skin,
                      n.style == NeighborStyle::Multi ? "multi" : "bin"));
  skin_in_force_ = skin;
}

void DriverRun::write_progress(const TimeSeriesRow& r) const {
  if (rank_ != 0) return;
  std::string line =
      fmt::format("step {:.3g} phi={:.4f} Z={:.2f} Z_nr={:.2f}", static_cast<double>(r.step),
                  r.packing_fraction, r.mean_coordination, r.nonrattler_coordination);
  if (control_.barostat.enabled) {
    line += fmt::format(" C={:.2e} PR={:.2e}", r.cundall, r.pressure_ratio);
  } else {
    line += fmt::format(" zero={:.3f}", r.zero_contact_fraction);
  }
  line += fmt::format(" dt={:.3g} overlap={:.2e}", r.timestep, r.max_relative_overlap);
  say(line);
  const fs::path file = control_.run_dir / kProgressFileName;
  const fs::path temporary = file.string() + ".tmp";
  if (std::FILE* f = std::fopen(temporary.c_str(), "w")) {
    std::fputs(line.c_str(), f);
    std::fclose(f);
    std::error_code ec;
    fs::rename(temporary, file, ec);
  }
}

void DriverRun::write_checkpoint() {
  const fs::path partial = checkpoint_restart_staging_path(control_.run_dir, state_.step);
  command(fmt::format("write_restart {}\n", partial.string()));
  if (rank_ != 0) return;
  DriverState saved = state_;
  saved.wall_seconds_before += seconds_since(started_);
  saved.loop_seconds_before += loop_seconds_;
  saved.check_seconds_before += check_seconds_;
  saved.checkpoint_seconds_before += checkpoint_seconds_;
  saved.steps_run_before += steps_this_attempt_;
  saved.attempts_before += 1;
  saved.resumed_from_step = -1;  // the attempt that reads it decides
  commit_checkpoint(control_.run_dir, control_.run_identity, state_.step, saved);
}

json DriverRun::summary(const TimeSeriesRow* row, const PackingAnalysis* a) const {
  const double wall = state_.wall_seconds_before + seconds_since(started_);
  const double loop = state_.loop_seconds_before + loop_seconds_;
  const double check = state_.check_seconds_before + check_seconds_ +
                       (check_started_ ? seconds_since(*check_started_) : 0.0);
  const double checkpoint = state_.checkpoint_seconds_before + checkpoint_seconds_;
  const double steps_run = static_cast<double>(state_.steps_run_before + steps_this_attempt_);
  json s = {{"steps", state_.step},
            {"time", state_.time},
            {"timestep", state_.timestep},
            {"wall_seconds", wall},
            {"loop_seconds", loop},
            {"check_seconds", check},
            {"checkpoint_seconds", checkpoint},
            {"attempt_wall_seconds", seconds_since(started_)},
            {"steps_run", steps_run},
            {"atom_steps_per_second",
             loop > 0 ? steps_run * static_cast<double>(initial_atoms_) / loop : 0.0},
            {"atoms", initial_atoms_},
            {"mpi_ranks", ranks_},
            {"attempts", state_.attempts_before + 1},
            {"resumed", state_.resumed_from_step >= 0},
            {"resumed_from_step", state_.resumed_from_step},
            {"rank_count_changed", state_.rank_count_changed},
            {"precompression_end_step", state_.precompression_end_step}};
  if (row) s["final"] = to_json(*row);
  if (a) {
    s["nonrattler_coordination_pruned"] = a->nonrattler_coordination_pruned;
    s["relative_overlap_p99"] = a->relative_overlap_p99;
  }
  return s;
}

int DriverRun::finish(DriverStatus status, const std::string& reason, const TimeSeriesRow* row,
                      const PackingAnalysis* a, const ExitDecision* decision,
                      const CriterionValues* values) {
  if (rank_ == 0) {
    DriverOutcome outcome;
    outcome.status = status;
    outcome.reason = reason;
    outcome.summary = summary(row, a);
    if (decision) {
      outcome.summary["exit_criteria"] = criteria_names(decision->fired);
      outcome.summary["exit_criteria_bits"] = criteria_bits(decision->fired);
      outcome.summary["satisfied_criteria"] = criteria_names(decision->satisfied);
    }
    if (decision && values) {
      outcome.summary["criteria"] = criteria_report(control_.exit, *decision, *values);
    }
    if (status == DriverStatus::Succeeded && a && last_snapshot_) {
      write_run_file(
          control_.run_dir / kRunFileName,
          {control_.artifact_stage, control_.artifact_stage_version, control_.run_identity},
          control_.phase, last_snapshot_->cell, last_snapshot_->atoms, *a, state_.rows);
    }
    write_driver_outcome(control_.run_dir / kOutcomeFileName, outcome);
    say(status == DriverStatus::Succeeded
            ? "finished: " + outcome.summary.value("exit_criteria", "")
            : "stopped: " + reason);
  }
  return status == DriverStatus::Succeeded ? kDriverSucceeded : kDriverPhysicallyInvalid;
}

int DriverRun::run() {
  if (rank_ == 0) fs::create_directories(control_.run_dir);
  const std::optional<Checkpoint> checkpoint =
      newest_checkpoint(control_.run_dir, control_.run_identity);
  if (rank_ == 0) {
    remove_checkpoints_after(control_.run_dir, checkpoint ? checkpoint->step : -1);
  }
  if (checkpoint) {
    say(fmt::format("resuming {} from step {}", control_.phase, checkpoint->step));
    resume(*checkpoint);
  } else {
    say(fmt::format("starting {} from {}", control_.phase, control_.start_data.string()));
    start_fresh();
    state_.mpi_ranks = ranks_;
  }
  initial_atoms_ = static_cast<std::int64_t>(lammps_get_natoms(handle_));
  {
    const LammpsSnapshot start = gather_snapshot(handle_, false);
    for (double d : start.atoms.diameters) total_mass_ += physics::sphere_mass(d, 1.0);
    initial_volume_ = start.cell.volume();
    classes_ = particle_classes(start.atoms.diameters, gather_types(handle_),
                                atom_type_count(handle_));
  }
  if (checkpoint && !state_.rows.empty()) {
    initial_volume_ = cell_volume(state_.rows.front());
  }

  if (!checkpoint) {
    // Step 0: the first timestep needs the measured speed when the schedule
    // assumes none; the row records the start state.
    LammpsSnapshot snapshot = gather_snapshot(handle_);
    const PackingAnalysis analysis =
        analyse_packing(snapshot.cell, snapshot.atoms, control_.contact, control_.min_contacts);
    if (snapshot.box_finite && analysis.finite) set_timestep(analysis);
    const TimeSeriesRow row = record(snapshot, analysis);
    last_snapshot_ = std::move(snapshot);
    if (auto problem = unstable_state(state_.step, last_snapshot_->box_finite,
                                      last_snapshot_->pressure, analysis,
                                      control_.unstable_relative_overlap)) {
      return finish(DriverStatus::PhysicallyInvalid, *problem, &row, &analysis);
    }
    remember_for_next_check(analysis);
    write_progress(row);
  }

  for (;;) {
    const std::int64_t chunk = std::min(control_.check_interval, control_.max_steps - state_.step);
    if (chunk <= 0) {
      return finish(DriverStatus::PhysicallyInvalid,
                    fmt::format("no exit within max_steps = {}", control_.max_steps), nullptr,
                    nullptr);
    }
    set_neighbor_skin();
    const std::int64_t done = run_steps(chunk);
    check_started_ = Clock::now();
    if (control_.watch_pid > 0 && watched_process_gone()) {
      say(fmt::format("process {} is gone; stopping", control_.watch_pid));
      return kDriverOrphaned;
    }
    if (done < chunk) {
      // Stopped by fix halt: no thermo output at the last step, so no
      // current pressure to read.
      const LammpsSnapshot halted = gather_snapshot(handle_, false);
      return finish(DriverStatus::PhysicallyInvalid,
                    halt_reason(state_.step, state_.timestep, halted.atoms, halted.box_finite,
                                halted.cell.volume(), halt_limits()),
                    nullptr, nullptr);
    }
    LammpsSnapshot snapshot = gather_snapshot(handle_);
    if (auto problem = lost_atoms(state_.step, snapshot.atom_count, initial_atoms_)) {
      return finish(DriverStatus::PhysicallyInvalid, *problem, nullptr, nullptr);
    }
    const PackingAnalysis analysis =
        analyse_packing(snapshot.cell, snapshot.atoms, control_.contact, control_.min_contacts);
    if (const HaltLimits limits = halt_limits(); past_halt_limits(snapshot, analysis, limits)) {
      return finish(DriverStatus::PhysicallyInvalid,
                    halt_reason(state_.step, state_.timestep, snapshot.atoms, snapshot.box_finite,
                                snapshot.cell.volume(), limits),
                    nullptr, nullptr);
    }
    const TimeSeriesRow row = record(snapshot, analysis);
    last_snapshot_ = std::move(snapshot);
    write_progress(row);
    if (auto problem = unstable_state(state_.step, last_snapshot_->box_finite,
                                      last_snapshot_->pressure, analysis,
                                      control_.unstable_relative_overlap)) {
      return finish(DriverStatus::PhysicallyInvalid, *problem, &row, &analysis);
    }
    const CriterionValues values = criterion_values(row, analysis, state_, control_.change_window);
    const ExitDecision decision = evaluate_exit(control_.exit, values, state_.satisfied);
    state_.satisfied = decision.satisfied;
    remember_for_next_check(analysis);
    if (decision.exit && state_.precompressing) {
      end_precompression();
    } else if (decision.exit) {
      // Sec. 3.1 / Appendix A.3: the packing's overlaps, not the transient
      // ones of collisions on the way, must stay below the limit.
      if (auto problem =
              final_overlap_too_large(state_.step, analysis, control_.max_relative_overlap)) {
        return finish(DriverStatus::PhysicallyInvalid, *problem, &row, &analysis, &decision,
                      &values);
      }
      return finish(DriverStatus::Succeeded, "", &row, &analysis, &decision, &values);
    }
    if (state_.step >= control_.max_steps) {
      return finish(DriverStatus::PhysicallyInvalid,
                    fmt::format("exit criteria not reached within max_steps = {} (C = {:.3g}, "
                                "PR = {:.3g}, zero-contact fraction = {:.3g})",
                                control_.max_steps, row.cundall, row.pressure_ratio,
                                row.zero_contact_fraction),
                    &row, &analysis);
    }
    if (timestep_update_due(control_.timestep, state_.step)) set_timestep(analysis);
    check_seconds_ += seconds_since(*check_started_);
    check_started_.reset();
    if (control_.checkpoint_interval > 0 && state_.step % control_.checkpoint_interval == 0) {
      const auto checkpoint_started = Clock::now();
      write_checkpoint();
      // Same key, same bytes: LAMMPS's restart files do not hold all of a
      // run's state (the neighbour lists and their last build, the atoms'
      // order in memory), so a run resumed from a checkpoint goes on along
      // a different trajectory than one that was never interrupted (the
      // quickstart's scene 1 ended at phi 0.7084 uninterrupted, 0.6897
      // resumed at step 40 000). Every run therefore passes through its
      // own checkpoint, and a resume is then the same path as no resume.
      continue_from_own_checkpoint();
      checkpoint_seconds_ += seconds_since(checkpoint_started);
    }
  }
}

}  // namespace

int run_driver(const fs::path& control_file) {
  DriverControl control;
  try {
    control = read_driver_control(control_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ppipe-lammps: %s\n", e.what());
    return kDriverUsageError;
  }
  // Ends with its parent unless mpirun stands between them (then the
  // watch_pid check does it at the next check).
  if (control.watch_pid > 0 && ::getppid() == control.watch_pid) {
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
  }
  // Not destroyed on an exception: closing LAMMPS is collective, and under
  // mpirun the other ranks may be elsewhere. Leaving without MPI_Finalize
  // makes mpirun end them.
  auto* run = new DriverRun(control);
  try {
    if (control.expected_ranks > 0 && run->ranks() != control.expected_ranks) {
      throw std::runtime_error(fmt::format(
          "the launcher started a {}-rank MPI job where {} ranks were asked for (srun without an "
          "MPI plug-in starts independent copies: set SLURM_MPI_TYPE, e.g. pmix, or "
          "mpi_launcher: mpirun)",
          run->ranks(), control.expected_ranks));
    }
    const int code = run->run();
    delete run;
    return code;
  } catch (const std::exception& e) {
    // Not "ERROR:", which the stage would take for a LAMMPS error line.
    std::fprintf(stdout, "ppipe-lammps: failed: %s\n", e.what());
    std::fflush(stdout);
    std::_Exit(kDriverUsageError);
  }
}

int driver_main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s CONTROL_FILE\n", argc > 0 ? argv[0] : "ppipe-lammps");
    return kDriverUsageError;
  }
  return run_driver(argv[1]);
}

}  // namespace ppipe::lammps
