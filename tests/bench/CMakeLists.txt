# Benchmarks: programs for people, not tests (ctest does not run them).
# tools/bench/analysis_bench.sh builds and runs them and prints the numbers
# that docs/performance.md records.
add_executable(voronoi_bench voronoi_bench.cpp)
target_link_libraries(voronoi_bench PRIVATE ppipe_geometry ppipe_physics)

add_executable(analysis_bench analysis_bench.cpp)
target_link_libraries(analysis_bench PRIVATE ppipe_stages)

add_executable(lmpm_bench lmpm_bench.cpp)
target_link_libraries(lmpm_bench PRIVATE ppipe_physics)

# tools/bench/protocol_bench.sh: run time against error of the LAMMPS
# protocols, from the benchmark store's database.
add_executable(protocol_table protocol_table.cpp)
target_link_libraries(protocol_table PRIVATE ppipe_pipeline ppipe_physics)

# Adhesion under neighbor multi and bin (tools/bench/adhesion_neighbor_bench.sh);
# the test scenes' header wants the ppipe path, which it does not use here.
add_executable(adhesion_bench adhesion_bench.cpp)
target_link_libraries(adhesion_bench PRIVATE ppipe_stages)
target_compile_definitions(adhesion_bench PRIVATE PPIPE_BINARY="$<TARGET_FILE:ppipe>")

# The LMPM of a sample's size bins against the bin rule and count
# (docs/packing-models.md, "Bins of the sample").
add_executable(lmpm_binning_bench lmpm_binning_bench.cpp)
target_link_libraries(lmpm_binning_bench PRIVATE ppipe_pipeline ppipe_stages)

# tools/bench/stress/run.sh: classifies every run of the numerical stress
# suite and checks the invariants of the finished ones (docs/stability.md).
add_executable(stress_check stress_check.cpp)
target_link_libraries(stress_check PRIVATE ppipe_pipeline)
