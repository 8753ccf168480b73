// Fuzz target of the recipe reader: any bytes given as a recipe must end in
// a parsed recipe or a RecipeError (one clear line), never a crash, a hang,
// another exception or a sanitizer finding. When a recipe parses, the plan
// is built too, since planning reads every value the schema let through.
#include <cstddef>
#include <cstdint>
#include <string>

#include "pipeline/plan.h"
#include "pipeline/recipe.h"
#include "stages/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto& registry = ppipe::stages::default_registry();
  try {
    const ppipe::pipeline::Recipe recipe =
        ppipe::pipeline::parse_recipe(text, "fuzz.yaml", registry);
    // Small sweeps only: the reader refuses huge ones arithmetically, and
    // planning a permitted million points is slow, not wrong.
    if (ppipe::pipeline::sweep_points(recipe.sweep).size() * recipe.sweep.replicates <= 64) {
      (void)ppipe::pipeline::make_plan(recipe, registry);
    }
  } catch (const ppipe::pipeline::RecipeError&) {
    // The expected answer to bad input.
  }
  return 0;
}
