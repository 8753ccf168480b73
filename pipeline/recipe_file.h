// Reading a recipe file's bytes: only a regular file of a sane size, so
// that a directory, a device (/dev/zero) or a FIFO gets a clear error
// instead of an odd YAML message or a read that never ends.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace ppipe::pipeline {

// Far above any real recipe (the largest in recipes/ is a few KB), far
// below what would strain memory.
inline constexpr std::size_t kMaxRecipeBytes = 16u << 20;

// The file's bytes; throws RecipeError naming the file otherwise.
std::string read_recipe_text(const std::filesystem::path& file);

}  // namespace ppipe::pipeline
