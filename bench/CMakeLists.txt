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

# where a check's steps go and how early failures are visible (docs/physics.md).
add_executable(check_phases check_phases.cpp)
target_link_libraries(check_phases PRIVATE mog::experiments mog::io)
target_compile_definitions(check_phases PRIVATE MOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mog_warnings(check_phases)

# the reference verdicts under other physics options: agreement and cost (docs/physics.md).
add_executable(physics_whatif physics_whatif.cpp)
target_link_libraries(physics_whatif PRIVATE mog::experiments mog::io)
mog_warnings(physics_whatif)

# perception's accuracy on ray-cast frames of paper tables (docs/perception.md); needs the
# tests' frame source.
if(TARGET mog_synthetic_frames)
  add_executable(perception_accuracy perception_accuracy.cpp)
  target_link_libraries(perception_accuracy PRIVATE mog::perception mog::physics mog::experiments mog::io mog_synthetic_frames)
  mog_warnings(perception_accuracy)
  add_executable(bench_perception perception_bench.cpp)
  target_link_libraries(bench_perception PRIVATE mog::perception mog::experiments mog::io mog_synthetic_frames benchmark::benchmark)
  mog_warnings(bench_perception)
endif()
# the cell's camera: time per frame in software OpenGL (docs/perception.md).
add_executable(bench_camera camera_bench.cpp)
target_link_libraries(bench_camera PRIVATE mog::physics mog::io benchmark::benchmark)
mog_warnings(bench_camera)
# the landing risk's cost per candidate, and planning per attempt with it (docs/design.md).
add_executable(bench_landing_risk landing_risk_bench.cpp)
target_link_libraries(bench_landing_risk PRIVATE mog::pick mog::io mog::experiments benchmark::benchmark)
mog_warnings(bench_landing_risk)
