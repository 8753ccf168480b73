# libFuzzer target: arbitrary bytes as a recipe file. Built only with
# -DPPIPE_FUZZ=ON and clang (tools/bench/fuzz_recipe.sh); a crash it finds
# becomes a case in tests/unit/recipe_fuzz_regression_test.cpp.
add_executable(recipe_fuzzer recipe_fuzzer.cpp)
target_link_libraries(recipe_fuzzer PRIVATE ppipe_pipeline)
target_link_options(recipe_fuzzer PRIVATE -fsanitize=fuzzer)
