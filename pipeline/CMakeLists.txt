# Planning and running campaigns: recipes, keys, the plan, executors, the
# orchestrator, the database, and the command line.
add_library(ppipe_pipeline STATIC
  recipe.cpp
  recipe_values.cpp
  recipe_file.cpp
  recipe_yaml.cpp
  recipe_overrides.cpp
  run_targets.cpp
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
  stage_cost.cpp
  orchestrator.cpp
  workspace.cpp
  read_only_database.cpp
  campaign_state.cpp
  run_log.cpp
  dry_run.cpp
  build_info.cpp
  provenance.cpp
)
# What a campaign records of the build (pipeline/build_info.h): the
# versions known at configure time, and the git commit, looked up at every
# build (cmake/git_commit.cmake) so that a commit without a reconfigure is
# still named right.
set(PPIPE_BUILD_TYPE_TEXT "${CMAKE_BUILD_TYPE}")
if(PPIPE_BUILD_TYPE_TEXT STREQUAL "")
  set(PPIPE_BUILD_TYPE_TEXT "none")
endif()
set(PPIPE_LAMMPS_VERSION_TEXT "${LAMMPS_VERSION}")
if(PPIPE_LAMMPS_VERSION_TEXT STREQUAL "")
  set(PPIPE_LAMMPS_VERSION_TEXT "unknown")
endif()
# Voro++ has no version in its headers or a pkg-config file; Debian's
# package manager knows the one installed.
set(PPIPE_VORO_VERSION_TEXT "unknown (Voro++ declares no version)")
find_program(PPIPE_DPKG_QUERY dpkg-query)
if(PPIPE_DPKG_QUERY)
  execute_process(COMMAND ${PPIPE_DPKG_QUERY} -W -f=\${Version} voro++-dev
                  OUTPUT_VARIABLE voro_version ERROR_QUIET RESULT_VARIABLE voro_failed
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT voro_failed AND NOT voro_version STREQUAL "")
    set(PPIPE_VORO_VERSION_TEXT "${voro_version} (Debian voro++-dev)")
  endif()
endif()
set(PPIPE_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
configure_file(ppipe_build_config.h.in ${PPIPE_GENERATED_DIR}/ppipe_build_config.h @ONLY)
set(PPIPE_GIT_COMMIT "" CACHE STRING "the commit a build from a tarball was made from (else asked of git)")
add_custom_target(ppipe_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PPIPE_ROOT} -DGIVEN=${PPIPE_GIT_COMMIT}
          -DOUT=${PPIPE_GENERATED_DIR}/ppipe_git_commit.h -P ${PPIPE_ROOT}/cmake/git_commit.cmake
  BYPRODUCTS ${PPIPE_GENERATED_DIR}/ppipe_git_commit.h
  COMMENT "Recording the git commit of the build")
add_dependencies(ppipe_pipeline ppipe_git_commit)
set_source_files_properties(build_info.cpp PROPERTIES
  OBJECT_DEPENDS ${PPIPE_GENERATED_DIR}/ppipe_git_commit.h)
target_include_directories(ppipe_pipeline PRIVATE ${PPIPE_GENERATED_DIR})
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
