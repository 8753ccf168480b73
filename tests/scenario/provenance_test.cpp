// Every campaign records where its results came from (docs/database.md,
// campaigns): the build, the libraries, the host, the command line and the
// recipe; `ppipe status` shows it and `ppipe recipe` gives the recipe
// back, both without writing anything.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "tests/scenario/scenario_support.h"

namespace ppipe::testing {
namespace {

namespace fs = std::filesystem;

std::string hostname() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

TEST(Provenance, RecordedInTheDatabaseAndTheManifestAndShownByStatus) {
  TempDir dir;
  const auto recipe = write_recipe(dir, small_recipe(1, 100));
  const fs::path store = dir / ".ppipe";
  const auto run = ppipe({"run", recipe.string(), "-j", "1", "--set", "placement.max_attempts=5000"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto row = ppipe({"query", "--store", store.string(), "--json",
                          "SELECT ppipe_version, git_commit, build_type, lammps_version, "
                          "voro_version, hdf5_version, host, command_line, recipe_text, "
                          "recipe_overrides, effective_recipe FROM campaigns"});
  ASSERT_EQ(row.exit_code, 0) << row.err;
  const auto fields = nlohmann::json::parse(row.out).at(0);
  EXPECT_EQ(fields["ppipe_version"], "0.1.0");  // CMakeLists.txt's project(VERSION)
  // This build is from a git checkout: 40 hex digits, perhaps marked.
  const std::string commit = fields["git_commit"];
  EXPECT_TRUE(std::regex_match(commit, std::regex("[0-9a-f]{40}(\\+uncommitted-changes)?")))
      << commit;
  EXPECT_FALSE(std::string(fields["build_type"]).empty());
  EXPECT_EQ(fields["lammps_version"], "20210929");  // the LAMMPS CMake package's version
  EXPECT_NE(std::string(fields["voro_version"]).find("0.4.6"), std::string::npos)
      << fields["voro_version"];  // Debian's voro++-dev 0.5+revert-to-0.4.6
  EXPECT_TRUE(std::regex_match(std::string(fields["hdf5_version"]),
                               std::regex("1\\.[0-9]+\\.[0-9]+")))
      << fields["hdf5_version"];
  EXPECT_EQ(fields["host"], hostname());
  EXPECT_EQ(fields["command_line"], kPpipe + " run " + recipe.string() +
                                        " -j 1 --set placement.max_attempts=5000");
  EXPECT_EQ(fields["recipe_text"], small_recipe(1, 100));
  EXPECT_EQ(fields["recipe_overrides"], "[\"placement.max_attempts=5000\"]");
  EXPECT_NE(std::string(fields["effective_recipe"]).find("max_attempts: 5000"), std::string::npos);

  // The manifest holds the same, so a rebuilt database has it too.
  fs::remove(store / "results.sqlite");
  const auto again = ppipe({"query", "--store", store.string(), "--json",
                            "SELECT git_commit, command_line, effective_recipe FROM campaigns"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto rebuilt = nlohmann::json::parse(again.out).at(0);
  EXPECT_EQ(rebuilt["git_commit"], fields["git_commit"]);
  EXPECT_EQ(rebuilt["command_line"], fields["command_line"]);
  EXPECT_EQ(rebuilt["effective_recipe"], fields["effective_recipe"]);

  const auto before = snapshot(store);
  const auto status = ppipe({"status", recipe.string(), "--set", "placement.max_attempts=5000"});
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find(" on " + hostname() + ": " + std::string(fields["command_line"]) + "\n"),
            std::string::npos) << status.out;
  EXPECT_NE(status.out.find("  ppipe 0.1.0, commit " + commit + ", "), std::string::npos)
      << status.out;
  EXPECT_NE(status.out.find("LAMMPS 20210929, Voro++ "), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("  recipe: the file with --set placement.max_attempts=5000 "
                            "(`ppipe recipe --campaign scenario` prints it)"),
            std::string::npos) << status.out;
  const auto json = ppipe({"status", recipe.string(), "--json"});
  EXPECT_EQ(nlohmann::json::parse(json.out)["provenance"]["recipe_overrides"],
            nlohmann::json::array({"placement.max_attempts=5000"}));
  const auto printed = ppipe({"recipe", "--campaign", "scenario", "--store", store.string()});
  EXPECT_EQ(printed.out, std::string(fields["effective_recipe"]));
  const auto unknown = ppipe({"recipe", "--campaign", "scenaro", "--store", store.string()});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("no campaign 'scenaro'"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("did you mean 'scenario'?"), std::string::npos) << unknown.err;
  EXPECT_EQ(snapshot(store), before);  // status, recipe: nothing written
}

// Piped, a run prints one line per finished stage on stdout and its
// failures on stderr.
TEST(Progress, FailuresGoToStderrAndFinishedStagesToStdout) {
  TempDir dir;
  // phi0 = 0.6 is too high for the sample: both places are physically invalid.
  const auto recipe = write_recipe(dir, small_recipe(1, 100, "0.6"));
  const auto run = ppipe({"run", recipe.string(), "-k", "-j", "1"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("FAILED: place scene 1 (small.mean_um=4.0, rep 1): physically invalid: "),
            std::string::npos) << run.err;
  EXPECT_EQ(run.out.find("FAILED"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("] sample scene 1 (small.mean_um=4.0, rep 1) ("), std::string::npos) << run.out;
}

}  // namespace
}  // namespace ppipe::testing
