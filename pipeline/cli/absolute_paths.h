// Paths from the command line are made absolute once, before a command
// does anything: stages run in their own folders and start programs there
// (the pinned LAMMPS driver in STORE/bin), so a path relative to where
// ppipe was started would name something else, or nothing, later.
#pragma once

#include <string>

namespace ppipe::cli {

// Makes `path` absolute against the current folder. Leaves "" (not given)
// and "-" (standard output) as they are.
void make_absolute(std::string& path);

}  // namespace ppipe::cli
