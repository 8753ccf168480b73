// Helpers for tests that drive the real ppipe binary on tiny recipes.
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "tests/support/process.h"
#include "tests/support/temp_dir.h"

namespace ppipe::testing {

inline const std::string kPpipe = PPIPE_BINARY;

// A recipe of `scenes` scenes (sweep over the API mean x replicates), each
// with `particles` particles: sample + place only.
inline std::string small_recipe(int replicates, int particles, const std::string& phi0 = "0.05") {
  return "campaign: scenario\n"
         "seed: 11\n"
         "components:\n"
         "  - {name: small, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 5, std_um: 1}\n"
         "  - {name: large, density_kg_m3: 1000, number_fraction: 0.5, mean_um: 15, std_um: 1}\n"
         "sampling: {target_n: " + std::to_string(particles) + "}\n"
         "placement: {phi0: " + phi0 + "}\n"
         "outputs: [sample, place]\n"
         "sweep:\n"
         "  replicates: " + std::to_string(replicates) + "\n"
         "  grid:\n"
         "    components.small.mean_um: [4, 5]\n";
}

// The number of objects published in the store (0 before it has any).
inline std::size_t object_count(const std::filesystem::path& store) {
  namespace fs = std::filesystem;
  std::size_t n = 0;
  if (!fs::exists(store / "objects")) return 0;
  for (const auto& fan : fs::directory_iterator(store / "objects")) {
    n += static_cast<std::size_t>(
        std::distance(fs::directory_iterator(fan.path()), fs::directory_iterator()));
  }
  return n;
}

inline std::filesystem::path write_recipe(const TempDir& dir, const std::string& text,
                                          const std::string& name = "recipe.yaml") {
  const auto file = dir / name;
  std::ofstream(file) << text;
  return file;
}

// The binary as a user runs it (without the test's own PPIPE_STORE, see
// start_process); `setup` sets its folder, stdin and environment.
inline ProcessResult ppipe(const std::vector<std::string>& args,
                           const ProcessSetup& setup = {}) {
  std::vector<std::string> argv = {kPpipe};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, setup);
}

// "ppipe: 3 ran, 5 cached, ..." -> 3
inline int stages_ran(const std::string& out) {
  std::smatch match;
  if (std::regex_search(out, match, std::regex(R"(ppipe: (\d+) ran, (\d+) cached)"))) {
    return std::stoi(match[1]);
  }
  return -1;
}

inline std::string text_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every entry below `root`: a regular file by its bytes, a link by its
// target, a folder by its name. Equal before and after a command that
// only looks.
inline std::map<std::string, std::string> snapshot(const std::filesystem::path& root) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> entries;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(entry.path(), root).string();
    if (entry.is_symlink()) {
      entries[name] = "link " + fs::read_symlink(entry.path()).string();
    } else if (entry.is_regular_file()) {
      entries[name] = "file " + text_of(entry.path());
    } else {
      entries[name] = "folder";
    }
  }
  return entries;
}

// Every result of the store as CSV, in a fixed order.
inline std::string all_results(const std::filesystem::path& store) {
  return ppipe({"query", "--store", store.string(), "--csv",
                "SELECT scene_id, stage, name, value, unit FROM results ORDER BY scene_id, stage, name"})
      .out;
}

}  // namespace ppipe::testing
