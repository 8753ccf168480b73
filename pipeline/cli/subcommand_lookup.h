// The first word of a ppipe command line, before CLI11 parses it: `ppipe
// help X` prints X's help as `ppipe X --help` does, and a word that names no
// subcommand gets one line with the nearest name instead of CLI11's
// generic complaint.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ppipe::cli {

// The command line to parse: `args` itself, or for `help X` the same with
// `X --help` (`help` alone: `--help`). Returns an exit code instead when it
// has answered the command line itself (an unknown subcommand: exit 2).
struct FirstWord {
  std::vector<std::string> args;  // argv[0] first
  std::optional<int> exit_code;
};
FirstWord read_first_word(const CLI::App& app, std::vector<std::string> args);

}  // namespace ppipe::cli
