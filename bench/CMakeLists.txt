find_package(benchmark REQUIRED)

add_executable(bench_candidates candidates_bench.cpp)
target_link_libraries(bench_candidates PRIVATE mog::grasp mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_candidates)

add_executable(bench_simulation simulation_bench.cpp)
target_link_libraries(bench_simulation PRIVATE mog::physics mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_simulation)

add_executable(bench_planner planner_bench.cpp)
target_link_libraries(bench_planner PRIVATE mog::plan mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_planner)

# the physics module's profile driver: reads its private headers and MuJoCo directly.
add_executable(bench_setup_parts setup_parts_bench.cpp)
target_include_directories(bench_setup_parts PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)
target_link_libraries(bench_setup_parts PRIVATE mog::physics mog::io mog::experiments mujoco::mujoco benchmark::benchmark)
mog_warnings(bench_setup_parts)
