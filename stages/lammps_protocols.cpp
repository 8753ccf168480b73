#include "stages/lammps_protocols.h"

#include <fmt/format.h>

namespace ppipe::stages {

using nlohmann::json;

std::vector<ParamPreset> compression_protocols() {
  return {
      {"thesis", "the thesis authors' scripts: every parameter at its default", json::object()},
      {"fast",
       "a staged compression, first at 10 P (precompression_pressure_factor), then at P; "
       "checks and timestep updates every 5000 steps (a run can end only at a check), 5000 "
       "initial steps, T = 5 (tools/bench/protocol_bench.sh measures it against a converged "
       "reference)",
       {{"check_interval", 5000},
        {"initial_steps", 5000},
        {"timestep_update_interval", 5000},
        {"checkpoint_interval", 50000},
        {"precompression_pressure_factor", 10.0},
        {"timestep_fraction", 5.0}}},
  };
}

std::vector<ParamPreset> adhesion_protocols() {
  return {
      {"thesis", "the thesis authors' scripts: every parameter at its default", json::object()},
      {"fast",
       "checks every 5000 steps (the thesis's 25 000 let a settled packing run on), the change "
       "criteria over 10 000 steps, T = 5 (docs/performance.md: the same results as the thesis "
       "protocol's, within what the seeds resolve, on the bimodal scenes)",
       {{"check_interval", 5000},
        {"checkpoint_interval", 50000},
        {"change_window", 10000},
        {"timestep_fraction", 5.0}}},
  };
}

ParamSpec protocol_param(const std::vector<ParamPreset>& presets) {
  ParamSpec p;
  p.name = kProtocolParam;
  p.type = ParamType::String;
  p.default_value = kDefaultProtocol;
  std::string list;
  for (const auto& preset : presets) {
    p.choices.push_back(preset.name);
    list += fmt::format("{}'{}' = {}", list.empty() ? "" : "; ", preset.name, preset.doc);
  }
  p.doc = "named protocol, resolved to the parameters it sets before the key is computed "
          "(parameters the recipe sets itself win): " + list;
  p.affects_result = false;
  return p;
}

}  // namespace ppipe::stages
