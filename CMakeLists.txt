cmake_minimum_required(VERSION 3.20)
project(ppipe VERSION 0.1.0 LANGUAGES C CXX)

# C++20: designated initializers for the parameter tables (stages/stage.h,
# ParamSpec), std::erase_if.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

# AddressSanitizer and UndefinedBehaviorSanitizer for every target
# (tools/sanitize-test.sh runs the unit, physics and geometry suites with
# them); any finding ends the test that made it.
option(PPIPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PPIPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The recipe reader's fuzz target (tests/fuzz, clang's libFuzzer):
# tools/bench/fuzz_recipe.sh configures a clang build with it.
option(PPIPE_FUZZ "Build the libFuzzer target of the recipe reader (clang)" OFF)
if(PPIPE_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Line and branch coverage with gcc (tools/coverage.sh builds with it in a
# separate build folder and prints the report).
option(PPIPE_COVERAGE "Instrument the build for gcov coverage (gcc --coverage)" OFF)
if(PPIPE_COVERAGE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "PPIPE_COVERAGE needs gcc (found ${CMAKE_CXX_COMPILER_ID})")
  endif()
  add_compile_options(--coverage -O0 -fno-inline)
  add_link_options(--coverage)
endif()

# Every dependency is a Debian 12 package; docs/building.md says which.
find_package(yaml-cpp CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(SQLite3 REQUIRED)
# Boost.Math (header-only, Debian libboost-dev): distributions, special functions.
find_package(Boost 1.74 REQUIRED)
# Eigen (header-only, Debian libeigen3-dev): the least-squares fits.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
find_package(LAMMPS CONFIG REQUIRED)
find_path(VORO_INCLUDE_DIR voro++.hh PATH_SUFFIXES voro++ REQUIRED)
find_library(VORO_LIBRARY NAMES voro++ REQUIRED)
add_library(voro::voro UNKNOWN IMPORTED)
set_target_properties(voro::voro PROPERTIES IMPORTED_LOCATION "${VORO_LIBRARY}"
                      INTERFACE_INCLUDE_DIRECTORIES "${VORO_INCLUDE_DIR}")
if(TARGET yaml-cpp::yaml-cpp)
  set(PPIPE_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(PPIPE_YAML_TARGET yaml-cpp)
endif()

# Headers are included by their path from the repository root
# ("stages/physics/lognormal.h"), so a reader always knows where a file lives.
set(PPIPE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(stages/physics)   # ppipe_physics: pure formulas, no I/O
add_subdirectory(stages/geometry)  # ppipe_geometry: periodic cells, contacts, Voronoi
add_subdirectory(stages/lammps)    # ppipe_lammps: LAMMPS inputs, contact models, driver
add_subdirectory(store)            # ppipe_store: content-addressed objects, HDF5 artifacts
add_subdirectory(stages)           # ppipe_stages: the stage classes and their registry
add_subdirectory(pipeline)         # ppipe_pipeline + the ppipe executable

enable_testing()
add_subdirectory(tests)
