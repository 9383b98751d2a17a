find_package(benchmark REQUIRED)
add_executable(driftlab_bench mechanization_bench.cpp)
target_link_libraries(driftlab_bench PRIVATE driftlab::core benchmark::benchmark)
