// `ppipe run --dry-run`: what a run would do, worked out without writing
// anything at all: no store folder is created, no database is opened, no
// manifest is written, no object is quarantined. The store is only read
// (its objects verified by their manifests), and may not exist.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "pipeline/recipe.h"
#include "pipeline/run_targets.h"
#include "stages/registry.h"

namespace ppipe::pipeline {

struct DryRunReport {
  std::size_t scenes = 0;
  std::size_t stages = 0;  // distinct stage instances the outputs need
  std::size_t cached = 0;
  // "place (phi0=0.05, rep 1)" per stage instance that would run, in
  // dependency order; "+N scenes" when several scenes share it. Scene ids
  // are not shown: a dry run registers no scenes.
  std::vector<std::string> to_run;
  std::size_t forced = 0;  // of to_run, those --force recomputes
  std::vector<std::string> left_out;  // TargetSelection::left_out
};

// `targets`: --scene, --until, --force, as a run would take them.
DryRunReport dry_run(const Recipe& recipe, const stages::StageRegistry& registry,
                     const std::filesystem::path& store_dir, const RunTargets& targets = {});

}  // namespace ppipe::pipeline
