#include "pipeline/cli/absolute_paths.h"

#include <filesystem>

namespace ppipe::cli {

void make_absolute(std::string& path) {
  if (path.empty() || path == "-") return;
  path = std::filesystem::absolute(path).string();
}

}  // namespace ppipe::cli
