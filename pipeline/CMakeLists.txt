# Planning and running campaigns: recipes, keys, the plan, executors, the
# orchestrator, the database, and the command line.
add_library(ppipe_pipeline STATIC
  recipe.cpp
  recipe_values.cpp
  recipe_file.cpp
  recipe_yaml.cpp
  execution_settings.cpp
  sweep_size.cpp
  scene_checks.cpp
  utf8.cpp
  recipe_schema_text.cpp
  stage_names_text.cpp
  stage_tables_text.cpp
  stage_key.cpp
  plan.cpp
  sqlite_connection.cpp
  results_database.cpp
  result_names.cpp
  database_views.cpp
  campaign_manifest.cpp
  campaign_owner.cpp
  worker.cpp
  job_outcome.cpp
  job_ranks.cpp
  local_executor.cpp
  slurm/command_runner.cpp
  slurm/slurm_client.cpp
  slurm/slurm_command_client.cpp
  slurm/slurm_job_record.cpp
  slurm/slurm_submission.cpp
  slurm/slurm_outcome.cpp
  slurm/stage_resources.cpp
  slurm/worker_binary.cpp
  slurm/slurm_executor.cpp
  in_process_executor.cpp
  interrupt.cpp
  status_printer.cpp
  orchestrator.cpp
  workspace.cpp
  read_only_database.cpp
  campaign_state.cpp
  run_log.cpp
  dry_run.cpp
)
# Subcommands, one file each.
file(GLOB PPIPE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
target_sources(ppipe_pipeline PRIVATE ${PPIPE_CLI_SOURCES})
# The report: figures from the database and the stored artifacts (docs/report.md).
file(GLOB PPIPE_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
target_sources(ppipe_pipeline PRIVATE ${PPIPE_REPORT_SOURCES})
target_include_directories(ppipe_pipeline PUBLIC ${PPIPE_ROOT})
target_link_libraries(ppipe_pipeline PUBLIC ppipe_stages ppipe_store ppipe_physics
  ${PPIPE_YAML_TARGET} SQLite::SQLite3 spdlog::spdlog fmt::fmt CLI11::CLI11
  nlohmann_json::nlohmann_json)

add_executable(ppipe main.cpp)
target_link_libraries(ppipe PRIVATE ppipe_pipeline)
install(TARGETS ppipe)
set_target_properties(ppipe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
