// ppipe: packings of polydisperse multi-component sphere blends, and the
// bulk numbers that come out of them, as one workflow tool.
#include <CLI/CLI.hpp>

#include "pipeline/cli/commands.h"
#include "pipeline/cli/lmpm_command.h"
#include "pipeline/cli/subcommand_lookup.h"

int main(int argc, char** argv) {
  CLI::App app{"ppipe: in-silico packings of polydisperse powder blends"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ppipe 0.1.0");
  int exit_code = ppipe::cli::kExitOk;
  ppipe::cli::add_run_command(app, exit_code);
  ppipe::cli::add_status_command(app, exit_code);
  ppipe::cli::add_query_command(app, exit_code);
  ppipe::cli::add_explain_command(app, exit_code);
  ppipe::cli::add_export_command(app, exit_code);
  ppipe::cli::add_gc_command(app, exit_code);
  ppipe::cli::add_lmpm_command(app, exit_code);
  ppipe::cli::add_report_command(app, exit_code);
  ppipe::cli::add_recipe_command(app, exit_code);
  ppipe::cli::add_schema_command(app, exit_code);
  ppipe::cli::add_worker_command(app, exit_code);
  const auto first = ppipe::cli::read_first_word(app, std::vector<std::string>(argv, argv + argc));
  if (first.exit_code) return *first.exit_code;
  std::vector<char*> words;
  for (const auto& arg : first.args) words.push_back(const_cast<char*>(arg.c_str()));
  try {
    app.parse(static_cast<int>(words.size()), words.data());
  } catch (const CLI::ParseError& error) {
    const int code = app.exit(error);
    // CLI11 uses 0 for --help and --version, non-zero for usage errors.
    return code == 0 ? 0 : ppipe::cli::kExitBadInput;
  }
  return exit_code;
}
