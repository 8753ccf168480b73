#include "pipeline/stage_names_text.h"

#include <fmt/format.h>

namespace ppipe::pipeline {

std::string stage_names_markdown(const stages::StageRegistry& registry) {
  std::string text =
      "## Names: stage, recipe section, output\n\n"
      "A stage has one name: the one in `stage_runs.stage`, `results.stage`, `ppipe status` "
      "and `ppipe explain`. Its parameters are in a recipe section and `outputs:` asks for it "
      "by its output name; where those differ from the stage's name, this table is the alias "
      "list, and `--stage` of `ppipe export` and `ppipe explain` accepts either and "
      "names the stage. The section names stay as they are so that every recipe keeps working.\n\n"
      "| stage | recipe section | output | reads |\n|---|---|---|---|\n";
  bool chooses = false;
  for (const stages::Stage* stage : registry.all()) {
    const auto& spec = stage->spec();
    std::string reads;
    for (const auto& input : spec.inputs) {
      std::string item;
      if (input.choose) {
        chooses = true;
        item = fmt::format("`{}` = {}", input.slot, fmt::join(input.candidates, " or "));
      } else {
        item = "`" + input.stage + "`";
      }
      reads += (reads.empty() ? "" : ", ") + item;
    }
    const auto cell = [&](const std::string& name) {
      return name == spec.name ? "`" + name + "`" : "**`" + name + "`**";
    };
    std::string outputs;
    for (const auto& output : spec.provides) outputs += (outputs.empty() ? "" : ", ") + cell(output);
    text += fmt::format("| `{}` | {} | {} | {} |\n", spec.name,
                        spec.section.empty() ? "(none)" : cell(spec.section),
                        outputs.empty() ? "(none)" : outputs, reads.empty() ? "(nothing)" : reads);
  }
  text += "\nA name in bold differs from the stage's name.";
  if (chooses) {
    text +=
        " `role` = stages names an input *role* and the stages that can fill it. The role "
        "`packing` (`packing` = compress or adhere) is an input *role*, not the stage `packing`: "
        "the final packing, adhere's output, or compress's when `adhesion.enabled` is false. "
        "The role `contacts` is the contact list the stage `packing` writes, not the section "
        "`contacts`. The roles' names are part of every analysis stage's key, so they stay.";
  }
  text += "\n\n";
  return text;
}

}  // namespace ppipe::pipeline
