find_package(benchmark REQUIRED)

add_executable(bench_candidates candidates_bench.cpp)
target_link_libraries(bench_candidates PRIVATE mog::grasp mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_candidates)

add_executable(bench_simulation simulation_bench.cpp)
target_link_libraries(bench_simulation PRIVATE mog::physics mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_simulation)
