# The command-line tool: its commands live in a library so tests can run them in-process.
add_library(mog_cli_lib STATIC
  mog/cli.cpp
  mog/context.cpp
  mog/scene_flags.cpp
  mog/planner_flags.cpp
  mog/physics_flags.cpp
  mog/camera_flags.cpp
  mog/pick_flags.cpp
  mog/protocol_flags.cpp
  mog/run_flags.cpp
  mog/table_flags.cpp
  mog/cmd_objects.cpp
  mog/cmd_scene.cpp
  mog/cmd_scene_generate.cpp
  mog/cmd_pick.cpp
  mog/cmd_experiment_picking.cpp
  mog/cmd_experiment_perception.cpp
  mog/cmd_experiment_verdicts.cpp
  mog/cmd_render.cpp
  mog/cmd_demo.cpp
  mog/cmd_check.cpp
  mog/cmd_candidates.cpp
  mog/cmd_plan.cpp
  mog/cmd_next.cpp
  mog/cmd_experiment.cpp
  mog/cmd_camera.cpp
  mog/cmd_perceive.cpp)
target_include_directories(mog_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/mog)
target_link_libraries(mog_cli_lib PUBLIC mog::io mog::viz mog::plan mog::experiments CLI11::CLI11)
# the version has one source, project(VERSION) in the top-level CMakeLists.txt.
target_compile_definitions(mog_cli_lib PRIVATE MOG_VERSION="${PROJECT_VERSION}")
mog_warnings(mog_cli_lib)

add_executable(mog_cli mog/main.cpp)
set_target_properties(mog_cli PROPERTIES OUTPUT_NAME mog RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(mog_cli PRIVATE mog_cli_lib)
mog_warnings(mog_cli)
