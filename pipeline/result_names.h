// The old spellings of results that were renamed so that one quantity has
// one name in every stage (Z, Z_nr, relative_overlap_p99: the LAMMPS
// stages' spellings). The database's `results` view answers to both
// spellings for one release; docs/database.md lists the pairs.
#pragma once

#include <string>
#include <vector>

namespace ppipe::pipeline {

struct ResultNameAlias {
  std::string stage;
  std::string name;   // the spelling the stage writes now
  std::string alias;  // the spelling it wrote before
};

// Every (stage, name, old name), in the order docs/database.md lists them.
const std::vector<ResultNameAlias>& result_name_aliases();

}  // namespace ppipe::pipeline
