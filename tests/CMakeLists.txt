find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# One test executable per folder; every *_test.cpp in it is part of it.
#   physics/   pure formulas against hand calculations and papers
#   unit/      keys, store, recipes, planner, executor with fake stages
#   scenario/  the real ppipe binary on tiny recipes
function(ppipe_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  set(target ppipe_${folder}_tests)
  file(GLOB support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
  if(folder STREQUAL "unit" OR folder STREQUAL "scenario")
    list(APPEND sources ${support})  # fake stages need the stage library
  endif()
  add_executable(${target} ${sources})
  target_link_libraries(${target} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${target} PRIVATE
    PPIPE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PPIPE_SOURCE_DIR="${PPIPE_ROOT}"
    PPIPE_BINARY="$<TARGET_FILE:ppipe>"
    PPIPE_TEST_FIXTURE_DIR="${CMAKE_BINARY_DIR}/test-fixtures")
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder})
endfunction()

ppipe_test_folder(physics ppipe_physics)
ppipe_test_folder(geometry ppipe_geometry)
ppipe_test_folder(lammps ppipe_lammps)
ppipe_test_folder(unit ppipe_pipeline ppipe_stages ppipe_store ppipe_physics)
# The report's tests parse the SVGs it writes (libxml2).
find_package(LibXml2 REQUIRED)
ppipe_test_folder(scenario ppipe_pipeline LibXml2::LibXml2)
# The Slurm scenarios share one local Slurm, started and stopped around
# them by the program itself (tools/local-slurm/), so they are one ctest
# test, label "slurm" (ctest -L slurm). Without root they are skipped, and
# ctest reports them as skipped, not passed.
file(GLOB slurm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/slurm/*_test.cpp)
file(GLOB slurm_support CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(ppipe_slurm_tests ${slurm_sources} ${slurm_support})
target_link_libraries(ppipe_slurm_tests PRIVATE ppipe_pipeline GTest::gtest_main)
target_compile_definitions(ppipe_slurm_tests PRIVATE
  PPIPE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PPIPE_SOURCE_DIR="${PPIPE_ROOT}"
  PPIPE_BINARY="$<TARGET_FILE:ppipe>")
add_test(NAME slurm_campaign COMMAND ppipe_slurm_tests)
set_tests_properties(slurm_campaign PROPERTIES
  LABELS slurm
  TIMEOUT 600
  SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
  RESOURCE_LOCK local_slurm)

add_subdirectory(bench)   # benchmark programs (tools/bench/ runs them); not tests
if(PPIPE_FUZZ)
  add_subdirectory(fuzz)  # the recipe reader's fuzz target (tools/bench/fuzz_recipe.sh)
endif()
