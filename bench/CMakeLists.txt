find_package(benchmark REQUIRED)
# Benchmarks are a separate target, never part of ctest.
add_executable(twolink_bench bench_plan.cpp bench_optimal.cpp bench_jerk.cpp
                             bench_tasks.cpp)
target_link_libraries(twolink_bench PRIVATE twolink::twolink twolink_io benchmark::benchmark
                      benchmark::benchmark_main)
twolink_warnings(twolink_bench)
# The example files some rows plan (examples/), read from the source folder.
target_compile_definitions(twolink_bench PRIVATE TWOLINK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
