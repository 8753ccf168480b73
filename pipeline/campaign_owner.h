// Which recipe a campaign name belongs to. A campaign is identified by its
// name, and remembers the recipe file that ran it (its manifest's
// recipe_path): editing that file and running it again is the normal way
// to change a campaign, but another file under a name already used would
// silently take the campaign over (its scenes, its `results`) and, on the
// next run of the first file, hand it back. So a run of another file under
// a used name is refused, naming both files, unless the user asks for the
// takeover (`ppipe run --replace`). The rule reads the store's manifest only;
// it writes nothing.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace ppipe::pipeline {

// The recipe file the store's campaign `name` was last run from, if the
// store holds such a campaign (reads its manifest; a damaged manifest
// throws std::runtime_error naming the file).
std::optional<std::string> campaign_recipe_path(const std::filesystem::path& store_dir,
                                                const std::string& name);

// Throws std::invalid_argument (bad input: exit 2) when the store holds
// campaign `name` from a recipe file other than `recipe_path` and `replace`
// is false.
void check_campaign_owner(const std::filesystem::path& store_dir, const std::string& name,
                          const std::filesystem::path& recipe_path, bool replace);

// For a run with --replace: when the store's campaign `name` belongs to
// another recipe file, its manifest moves to campaigns/retired/ (with the
// time in its name), so that gc keeps that recipe's objects until the user
// deletes the file. Returns the retired file, or nothing when there was
// nothing to retire.
std::optional<std::filesystem::path> retire_other_owner(const std::filesystem::path& store_dir,
                                                        const std::string& name,
                                                        const std::filesystem::path& recipe_path);

}  // namespace ppipe::pipeline
