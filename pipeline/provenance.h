// Where a campaign's results came from: the build of ppipe that ran it
// (pipeline/build_info.h), the host, the command line, and the recipe as
// the file said it and as the run used it (with its --set overrides).
// Recorded in the campaign's manifest and in the database's `campaigns`
// row by every run, so that a campaign can be reproduced from its
// database alone (`ppipe recipe --campaign NAME`).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/recipe.h"

namespace ppipe::pipeline {

struct Provenance {
  std::string ppipe_version, git_commit, build_type;
  std::string lammps_version, voro_version, hdf5_version;
  std::string host;
  std::string command_line;  // shell-quoted, as it could be typed again
  std::string recipe_text;   // the file's bytes
  std::string effective_recipe;  // the file with the overrides applied
  std::vector<std::string> recipe_overrides;  // the --set arguments
  std::string recorded_at;   // UTC, ISO 8601
};

// This process's: its build, its host, its command line (/proc/self/cmdline).
Provenance provenance_of_this_run(const Recipe& recipe);

// The words of a command line, quoted for a POSIX shell where needed:
// `ppipe run 'my recipe.yaml' --set placement.phi0=0.1`.
std::string shell_command_line(const std::vector<std::string>& words);

nlohmann::json provenance_json(const Provenance& provenance);
// The inverse; absent fields (an older manifest) stay empty.
Provenance provenance_from_json(const nlohmann::json& json);

}  // namespace ppipe::pipeline
