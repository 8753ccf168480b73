// Where in a recipe file something was written, for messages.
#pragma once

#include <string>

namespace ppipe::pipeline {

struct SourceLocation {
  std::string file;
  int line = 0;    // 1-based; 0 when unknown
  int column = 0;  // 1-based
};

}  // namespace ppipe::pipeline
