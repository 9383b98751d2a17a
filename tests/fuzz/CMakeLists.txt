# libFuzzer targets (clang only): configure a separate build with
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DDRIFTLAB_FUZZ=ON
# and run e.g. build-fuzz/tests/fuzz/csv_fuzzer tests/fuzz/corpus/csv -max_total_time=60
foreach(target csv_fuzzer flight_yaml_fuzzer simulate_fuzzer output_dir_fuzzer)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE driftlab::core)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_compile_definitions(flight_yaml_fuzzer PRIVATE
  DRIFTLAB_FUZZ_GOOD_FLIGHT="${CMAKE_SOURCE_DIR}/tests/data/bad_input/good")
