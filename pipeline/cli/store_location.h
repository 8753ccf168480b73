// Which store a command uses. One rule for every subcommand (docs/cli.md,
// "Finding the store"):
//   1. --store DIR, if given;
//   2. else $PPIPE_STORE, if set and not empty;
//   3. else .ppipe/ beside the recipe, for a command given a recipe;
//   4. else the nearest .ppipe/ in the current folder or a folder above it
//      (as git finds .git).
// A command that only looks (status, explain, query, report, run --dry-run,
// gc --dry-run) must not create a store, so it asks for an existing one and
// gets an error naming where it looked instead of an empty store.
#pragma once

#include <filesystem>
#include <string>

namespace ppipe::cli {

enum class StoreNeed {
  MayCreate,  // `ppipe run`: a new campaign's store is created by the run
  Existing,   // every other command: no store is an error, exit 2
};

// The store folder (absolute) by the rule above. `store_option` is --store
// as given (already absolute, or empty); `recipe_file` is empty for the
// commands that take no recipe. Unless --store named it, one line on
// stderr says which store was chosen (stdout stays the command's own, so
// `query --csv` output is never mixed with it). Throws
// std::invalid_argument when `need` is Existing and there is no store.
std::filesystem::path locate_store(const std::string& store_option,
                                   const std::string& recipe_file, StoreNeed need);

// The nearest `.ppipe` folder in `start` or a folder above it; empty if
// there is none. Exposed for tests.
std::filesystem::path nearest_store_above(const std::filesystem::path& start);

}  // namespace ppipe::cli
