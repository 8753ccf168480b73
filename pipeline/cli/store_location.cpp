#include "pipeline/cli/store_location.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ppipe::cli {

namespace {

constexpr const char* kStoreFolderName = ".ppipe";
constexpr const char* kStoreVariable = "PPIPE_STORE";

// A folder holds a store once its FORMAT file is written (ContentStore).
bool is_store(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "FORMAT", ec);
}

void require_store(const fs::path& dir, const std::string& how) {
  if (is_store(dir)) return;
  throw std::invalid_argument("no store at " + dir.string() + " (" + how +
                              "); nothing was written. `ppipe run RECIPE` creates one, "
                              "--store DIR or PPIPE_STORE names another");
}

}  // namespace

fs::path nearest_store_above(const fs::path& start) {
  std::error_code ec;
  for (fs::path dir = start; !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_directory(dir / kStoreFolderName, ec)) return dir / kStoreFolderName;
    if (dir == dir.root_path()) break;
  }
  return {};
}

fs::path locate_store(const std::string& store_option, const std::string& recipe_file,
                      StoreNeed need) {
  if (!store_option.empty()) {
    const fs::path dir = fs::absolute(store_option);
    if (need == StoreNeed::Existing) require_store(dir, "--store");
    return dir;
  }
  fs::path dir;
  std::string how;
  const char* from_environment = std::getenv(kStoreVariable);
  if (from_environment && *from_environment) {
    dir = fs::absolute(from_environment);
    how = "from PPIPE_STORE";
  } else if (!recipe_file.empty()) {
    dir = fs::absolute(recipe_file).parent_path() / kStoreFolderName;
    how = "beside the recipe";
  } else {
    const fs::path here = fs::current_path();
    dir = nearest_store_above(here);
    if (dir.empty()) {
      throw std::invalid_argument("no store found: no .ppipe folder in " + here.string() +
                                  " or any folder above it; give one with --store DIR or "
                                  "PPIPE_STORE");
    }
    how = "the nearest .ppipe above the current folder";
  }
  if (need == StoreNeed::Existing) require_store(dir, how);
  // Not chosen by --store: say which one, so a store found by the rule is
  // never a surprise.
  std::fprintf(stderr, "ppipe: store %s\n", dir.c_str());
  return dir;
}

}  // namespace ppipe::cli
