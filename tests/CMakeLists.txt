find_package(GTest REQUIRED)
find_package(Boost 1.74 REQUIRED)   # Boost.Geometry: independent oracle for the geometry core
find_package(LibXml2 REQUIRED)      # independent XML parser for the SVG output
include(GoogleTest)

# mog_test(<name> <source> DEPS ...): one GoogleTest executable per source file.
function(mog_test name source)
  cmake_parse_arguments(T "" "" "DEPS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE MOG_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                             MOG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  mog_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

mog_test(geom_convex_polygon_test geom/convex_polygon_test.cpp DEPS mog::geom Boost::headers)
mog_test(geom_polygon_ops_test geom/polygon_ops_test.cpp DEPS mog::geom Boost::headers)
mog_test(geom_antipodal_test geom/antipodal_test.cpp DEPS mog::geom Boost::headers)
mog_test(model_scene_test model/scene_test.cpp DEPS mog::model)
mog_test(model_color_test model/color_test.cpp DEPS mog::model)
mog_test(model_observation_test model/observation_test.cpp DEPS mog::model)
mog_test(model_pose_noise_test model/pose_noise_test.cpp DEPS mog::model)
mog_test(model_camera_test model/camera_test.cpp DEPS mog::model)
mog_test(model_rng_test model/rng_test.cpp DEPS mog::model)
mog_test(io_json_read_test io/json_read_test.cpp DEPS mog::io)
mog_test(io_library_json_test io/library_json_test.cpp DEPS mog::io)
mog_test(io_scene_json_test io/scene_json_test.cpp DEPS mog::io)
mog_test(io_file_io_test io/file_io_test.cpp DEPS mog::io)
mog_test(io_robot_json_test io/robot_json_test.cpp DEPS mog::io)
mog_test(io_picker_json_test io/picker_json_test.cpp DEPS mog::io)
mog_test(io_parse_text_test io/parse_text_test.cpp DEPS mog::io)
mog_test(viz_scene_render_test viz/scene_render_test.cpp DEPS mog::viz LibXml2::LibXml2)
mog_test(grasp_grasp_test grasp/grasp_test.cpp DEPS mog::grasp)
mog_test(apps_cli_test apps/cli_test.cpp DEPS mog_cli_lib LibXml2::LibXml2)
mog_test(grasp_conditions_test grasp/conditions_test.cpp DEPS mog::grasp Boost::headers)
mog_test(grasp_candidates_test grasp/candidates_test.cpp DEPS mog::grasp mog::io)
mog_test(grasp_robustness_test grasp/robustness_test.cpp DEPS mog::grasp)
mog_test(grasp_features_test grasp/features_test.cpp DEPS mog::grasp)
mog_test(grasp_success_model_test grasp/success_model_test.cpp DEPS mog::grasp)
mog_test(grasp_ranking_test grasp/ranking_test.cpp DEPS mog::grasp mog::io)
mog_test(experiments_protocol_test experiments/protocol_test.cpp DEPS mog::experiments mog::io)
mog_test(physics_mujoco_simulator_test physics/mujoco_simulator_test.cpp DEPS mog::physics mog::io mujoco::mujoco)
target_include_directories(physics_mujoco_simulator_test PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)
mog_test(plan_grasp_planner_test plan/grasp_planner_test.cpp DEPS mog::plan mog::io)
mog_test(apps_hostile_input_test apps/hostile_input_test.cpp DEPS mog_cli_lib)
mog_test(apps_cmd_next_test apps/cmd_next_test.cpp DEPS mog_cli_lib)
mog_test(determinism_test determinism/determinism_test.cpp DEPS mog::plan mog::io)
mog_test(fuzz_scene_regression_test fuzz/scene_fuzz_regression_test.cpp DEPS mog_fuzz_body)
mog_test(experiments_test experiments/experiments_test.cpp DEPS mog::experiments mog::io)
mog_test(experiments_observation_test experiments/observation_test.cpp DEPS mog::experiments mog::io)
mog_test(experiments_verdict_reference_test experiments/verdict_reference_test.cpp DEPS mog::experiments mog::io)
mog_test(experiments_ranking_fit_test experiments/ranking_fit_test.cpp DEPS mog::experiments)
mog_test(experiments_robustness_experiment_test experiments/robustness_experiment_test.cpp DEPS mog::experiments mog::io)
mog_test(viz_bar_chart_test viz/bar_chart_test.cpp DEPS mog::viz LibXml2::LibXml2)
mog_test(pick_object_groups_test pick/object_groups_test.cpp DEPS mog::pick mog::io)
mog_test(pick_picking_test pick/picking_test.cpp DEPS mog::pick mog::io)
mog_test(pick_robot_test pick/robot_test.cpp DEPS mog::pick)
mog_test(pick_picker_test pick/picker_test.cpp DEPS mog::pick mog::io)
mog_test(physics_picking_cell_test physics/picking_cell_test.cpp DEPS mog::physics mog::io mujoco::mujoco)
target_include_directories(physics_picking_cell_test PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)
mog_test(physics_model_cache_test physics/model_cache_test.cpp DEPS mog::physics mog::io mujoco::mujoco)
target_include_directories(physics_model_cache_test PRIVATE ${PROJECT_SOURCE_DIR}/src/physics)
mog_test(viz_replay_page_test viz/replay_page_test.cpp DEPS mog::viz)
mog_test(viz_picking_replay_test viz/picking_replay_test.cpp DEPS mog::viz)

# Tests outside GoogleTest, run with Debian's interpreter (Python3_EXECUTABLE).
find_package(Python3 3.9 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # the replay page in headless Chromium: screenshots and the page's own error report.
  add_test(NAME viz_replay_page_browser_test
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                   MOG_CLI=$<TARGET_FILE:mog_cli> MOG_PYTHON=${MOG_PYTHON}
                   ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/viz/replay_page_browser_test.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(viz_replay_page_browser_test PROPERTIES LABELS browser TIMEOUT 300)
endif()

# cmake --install into a temporary prefix, then build and run examples/cpp against it (and
# import the installed Python module). A sanitized build cannot be linked by a plain consumer.
if(NOT MOG_SANITIZE AND NOT MOG_FUZZ)
  add_test(NAME install_consumer_test
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                   "${Python3_EXECUTABLE}" "$<$<BOOL:${MOG_PYTHON}>:${MOG_PYTHON_INSTALL_DIR}>")
  set_tests_properties(install_consumer_test PROPERTIES LABELS install TIMEOUT 600)
endif()
mog_test(experiments_picking_experiment_test experiments/picking_experiment_test.cpp DEPS mog::experiments mog::io)
mog_test(io_json_lines_test io/json_lines_test.cpp DEPS mog::io)
mog_test(io_results_folder_test io/results_folder_test.cpp DEPS mog::io)
mog_test(io_options_json_test io/options_json_test.cpp DEPS mog::io)
mog_test(experiments_scene_runner_test experiments/scene_runner_test.cpp DEPS mog::experiments)
mog_test(experiments_registry_test experiments/registry_test.cpp DEPS mog::experiments mog::io)
mog_test(experiments_records_test experiments/records_test.cpp DEPS mog::experiments mog::io)
mog_test(apps_cmd_experiment_test apps/cmd_experiment_test.cpp DEPS mog_cli_lib)
target_compile_definitions(apps_cmd_experiment_test PRIVATE MOG_CLI_BINARY="$<TARGET_FILE:mog_cli>")
add_dependencies(apps_cmd_experiment_test mog_cli)

# The scripts, end to end with the built binary (label "scripts"). slurm_smoke starts a
# one-node Slurm cluster as root (scripts/slurm-smoke.sh) and is skipped (exit code 77)
# for other users.
add_test(NAME scripts_parallel_experiment COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/parallel_experiment_test.sh $<TARGET_FILE:mog_cli>)
add_test(NAME scripts_figures COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts/figures_test.sh $<TARGET_FILE:mog_cli>)
add_test(NAME slurm_smoke COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm-smoke.sh $<TARGET_FILE:mog_cli>)
set_tests_properties(scripts_parallel_experiment scripts_figures PROPERTIES LABELS scripts TIMEOUT 300)
set_tests_properties(slurm_smoke PROPERTIES LABELS "scripts;slurm" TIMEOUT 600 SKIP_RETURN_CODE 77)
