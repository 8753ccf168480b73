// The subcommands of `ppipe`, one file each in pipeline/cli/. Each adds
// itself to the application; when chosen, it runs and sets exit_code.
//
// Exit codes (docs/cli.md): 0 ok, 1 a stage failed, 2 bad input (recipe,
// arguments, SQL), 3 ppipe could not do its own work (store, database,
// disk), 130 interrupted.
#pragma once

#include <CLI/CLI.hpp>

namespace ppipe::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitStageFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternal = 3;
inline constexpr int kExitInterrupted = 130;

void add_run_command(CLI::App& app, int& exit_code);
void add_status_command(CLI::App& app, int& exit_code);
void add_query_command(CLI::App& app, int& exit_code);
void add_explain_command(CLI::App& app, int& exit_code);
void add_export_command(CLI::App& app, int& exit_code);
void add_gc_command(CLI::App& app, int& exit_code);
void add_worker_command(CLI::App& app, int& exit_code);
void add_schema_command(CLI::App& app, int& exit_code);
void add_report_command(CLI::App& app, int& exit_code);
void add_recipe_command(CLI::App& app, int& exit_code);

// Runs `body`, turning the project's exceptions into one line on stderr and
// the matching exit code.
int guarded(const char* command, const std::function<int()>& body);

}  // namespace ppipe::cli
