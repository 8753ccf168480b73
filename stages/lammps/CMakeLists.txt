# Everything that talks to LAMMPS, in two libraries and one program:
#
#   ppipe_lammps_runner  what a stage needs to run LAMMPS in a child process
#                        without linking LAMMPS itself: the control file,
#                        data files, the child process, the analysis of a
#                        gathered state, checkpoints, outcomes, run.h5.
#   ppipe_lammps         the LAMMPS side: input generation, the project's own
#                        contact models registered with an instance, the
#                        in-process session for tests, the driver loop.
#   ppipe-lammps         the driver program a stage starts (driver_loop.h),
#                        built beside build/ppipe, where the stages look.
set(PPIPE_LAMMPS_RUNNER_SOURCES
  checkpoint_files.cpp
  child_process.cpp
  contact_classes.cpp
  contact_force_model.cpp
  driver_control.cpp
  driver_outcome.cpp
  driver_state.cpp
  exit_criteria.cpp
  lammps_data_file.cpp
  lammps_stage_params.cpp
  lammps_stage_results.cpp
  lammps_stage_runner.cpp
  mpi_launch.cpp
  neighbor_skin_rule.cpp
  packing_monitor.cpp
  pinned_driver.cpp
  run_artifact.cpp
  run_checks.cpp
  timestep_schedule.cpp
)
list(TRANSFORM PPIPE_LAMMPS_RUNNER_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(ppipe_lammps_runner STATIC ${PPIPE_LAMMPS_RUNNER_SOURCES})
target_include_directories(ppipe_lammps_runner PUBLIC ${PPIPE_ROOT})
target_link_libraries(ppipe_lammps_runner PUBLIC ppipe_physics ppipe_geometry ppipe_store
  nlohmann_json::nlohmann_json fmt::fmt)

file(GLOB PPIPE_LAMMPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PPIPE_LAMMPS_SOURCES ${PPIPE_LAMMPS_RUNNER_SOURCES}
  ${CMAKE_CURRENT_SOURCE_DIR}/driver_main.cpp)
add_library(ppipe_lammps STATIC ${PPIPE_LAMMPS_SOURCES})
target_include_directories(ppipe_lammps PUBLIC ${PPIPE_ROOT})
target_link_libraries(ppipe_lammps PUBLIC ppipe_lammps_runner ppipe_physics LAMMPS::lammps
  fmt::fmt)

add_executable(ppipe-lammps driver_main.cpp)
target_link_libraries(ppipe-lammps PRIVATE ppipe_lammps)
set_target_properties(ppipe-lammps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS ppipe-lammps)

# The stage library (stages/) and the ppipe program (pipeline/) are defined
# after this folder. The stages start ppipe-lammps through the runner, so the
# stage library links it, and building ppipe builds the driver beside it.
# Deferred to the end of the top-level folder, when both targets exist.
cmake_language(DEFER DIRECTORY ${PPIPE_ROOT} CALL
  target_link_libraries ppipe_stages PUBLIC ppipe_lammps_runner)
cmake_language(DEFER DIRECTORY ${PPIPE_ROOT} CALL add_dependencies ppipe ppipe-lammps)
