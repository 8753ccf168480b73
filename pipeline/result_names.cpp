#include "pipeline/result_names.h"

namespace ppipe::pipeline {

const std::vector<ResultNameAlias>& result_name_aliases() {
  static const std::vector<ResultNameAlias> aliases = [] {
    std::vector<ResultNameAlias> list = {
        // packing version 3
        {"packing", "Z", "z"},
        {"packing", "Z_nr", "z_nr"},
        {"packing", "Z_nr_pruned", "z_nr_pruned"},
        {"packing", "Z_with_bonded", "z_with_bonded"},
        {"packing", "relative_overlap_p99", "p99_relative_overlap"},
    };
    // ensemble version 2: its headline scalars follow the packing's names.
    for (const char* quantity : {"Z", "Z_nr"}) {
      for (const char* suffix : {"_mean", "_std", "_std_ci_low", "_std_ci_high", "_mean_ci_low",
                                 "_mean_ci_high"}) {
        const std::string name = std::string(quantity) + suffix;
        std::string old = name;
        old[0] = 'z';
        list.push_back({"ensemble", name, old});
      }
    }
    return list;
  }();
  return aliases;
}

}  // namespace ppipe::pipeline
