#include "pipeline/recipe_file.h"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "pipeline/recipe.h"

namespace fs = std::filesystem;

namespace ppipe::pipeline {

std::string read_recipe_text(const fs::path& file) {
  const SourceLocation where{file.string(), 0, 0};
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (ec || !fs::exists(status)) throw RecipeError(where, "cannot read the recipe file");
  if (fs::is_directory(status)) {
    throw RecipeError(where, "is a directory, not a recipe file (give the YAML file in it)");
  }
  if (!fs::is_regular_file(status)) {
    throw RecipeError(where, "is not a regular file (a device, FIFO or socket); a recipe is "
                             "a YAML file");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RecipeError(where, "cannot read the recipe file");
  // Read at most one byte past the limit: the file may grow after the
  // size was looked at, so the size alone does not bound the read.
  std::string text(kMaxRecipeBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw RecipeError(where, "cannot read the recipe file");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxRecipeBytes) {
    throw RecipeError(where, fmt::format("the recipe file is larger than {} MiB; a recipe is a "
                                         "short YAML file", kMaxRecipeBytes >> 20));
  }
  return text;
}

}  // namespace ppipe::pipeline
