// One CSV field as RFC 4180 has it: quoted when it holds a comma, a double
// quote or a line break, with its double quotes doubled. Names come from
// recipes, and a bare comma or newline in one would shift every column.
#pragma once

#include <string>

namespace ppipe::stages {

std::string csv_field(const std::string& text);

}  // namespace ppipe::stages
