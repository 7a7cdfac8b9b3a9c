# One static library per module (see docs/architecture.md), each with a mog:: alias.
# mog_module(<name> [INTERNAL] DEPS ... SOURCES ...): INTERNAL modules (the research
# harness and the drawing code) serve the CLI and the Python module and are not part of
# the installed package; docs/architecture.md, "The public API".

function(mog_module name)
  cmake_parse_arguments(M "INTERNAL" "" "SOURCES;DEPS" ${ARGN})
  add_library(mog_${name} STATIC ${M_SOURCES})
  add_library(mog::${name} ALIAS mog_${name})
  target_include_directories(mog_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
  target_link_libraries(mog_${name} PUBLIC ${M_DEPS})
  target_compile_features(mog_${name} PUBLIC cxx_std_20)
  if(NOT M_INTERNAL)
    # installed and exported as mog::<name> (cmake/MogInstall.cmake).
    set_target_properties(mog_${name} PROPERTIES EXPORT_NAME ${name})
    set_property(GLOBAL APPEND PROPERTY MOG_MODULES mog_${name})
    set_property(GLOBAL APPEND PROPERTY MOG_PUBLIC_HEADER_DIRS ${name})
  endif()
  mog_warnings(mog_${name})
endfunction()

find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math's Owen's T function

mog_module(geom SOURCES
  geom/convex_polygon.cpp
  geom/polygon_ops.cpp
  geom/gaussian_mass.cpp
  geom/antipodal.cpp)
# used by sources only, so not a dependency of the installed package.
target_link_libraries(mog_geom PRIVATE $<BUILD_INTERFACE:Boost::headers>)

mog_module(model DEPS mog::geom SOURCES
  model/input_error.cpp
  model/color.cpp
  model/object_shape.cpp
  model/gripper.cpp
  model/scene.cpp
  model/pose_noise.cpp
  model/observation.cpp
  model/transform3.cpp
  model/camera.cpp)

# images, private to src/perception: OpenCV's image processing and geometry, libpng for the
# PNG codec (OpenCV's imgcodecs would load GDAL and some 130 libraries into every process:
# perception/png_codec.cpp).
mog_module(perception DEPS mog::model SOURCES
  perception/png_codec.cpp
  perception/table_plane.cpp
  perception/shape_types.cpp
  perception/footprint_search.cpp
  perception/pose_refinement.cpp
  perception/assignment.cpp
  perception/perceiver.cpp
  perception/overlay.cpp)
target_link_libraries(mog_perception PRIVATE opencv_core opencv_imgproc opencv_calib3d PNG::PNG)

mog_embed_text(${CMAKE_CURRENT_BINARY_DIR}/builtin_success_model.cpp
  ${PROJECT_SOURCE_DIR}/data/models/success_model.txt mog::grasp builtin_success_model_text)

mog_module(grasp DEPS mog::model SOURCES
  grasp/grasp.cpp
  grasp/conditions.cpp
  grasp/candidates.cpp
  grasp/robustness.cpp
  grasp/features.cpp
  grasp/flat_forest.cpp
  grasp/success_model.cpp
  grasp/ranking.cpp
  grasp/landing_risk.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_success_model.cpp)

mog_embed_text(${CMAKE_CURRENT_BINARY_DIR}/builtin_library.cpp
  ${PROJECT_SOURCE_DIR}/data/objects/paper_objects.json mog::io builtin_library_text)
mog_embed_text(${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp
  ${PROJECT_SOURCE_DIR}/data/scenes/default.json mog::io default_scene_text)
mog_embed_text(${CMAKE_CURRENT_BINARY_DIR}/default_table.cpp
  ${PROJECT_SOURCE_DIR}/data/scenes/paper_table.json mog::io default_table_text)

mog_module(io DEPS mog::model mog::grasp mog::plan mog::pick mog::perception nlohmann_json::nlohmann_json SOURCES
  io/json_read.cpp
  io/json_write.cpp
  io/library_json.cpp
  io/scene_json.cpp
  io/file_io.cpp
  io/parse_text.cpp
  io/grasp_json.cpp
  io/plan_json.cpp
  io/timing_json.cpp
  io/pick_json.cpp
  io/robot_json.cpp
  io/picker_json.cpp
  io/json_lines.cpp
  io/results_folder.cpp
  io/options_json.cpp
  io/rgbd_camera_json.cpp
  io/perception_json.cpp
  io/camera_json.cpp
  io/rgbd_files.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_library.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_scene.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/default_table.cpp)

mog_embed_text(${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp
  ${PROJECT_SOURCE_DIR}/src/viz/replay_page.html mog::viz replay_page_template)

mog_module(viz INTERNAL DEPS mog::model mog::grasp mog::physics mog::pick mog::io mog::perception SOURCES
  viz/svg.cpp
  viz/perception_overlay.cpp
  viz/scene_render.cpp
  viz/bar_chart.cpp
  viz/picking_render.cpp
  viz/replay_page.cpp
  viz/picking_replay.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_page_template.cpp)

mog_module(experiments INTERNAL DEPS mog::plan mog::pick mog::io mog::viz SOURCES
  experiments/protocol.cpp
  experiments/protocol_run.cpp
  experiments/statistics.cpp
  experiments/planning_experiment.cpp
  experiments/conditions_experiment.cpp
  experiments/verdict_reference.cpp
  experiments/report.cpp
  experiments/figures.cpp
  experiments/paper_table.cpp
  experiments/picking_experiment.cpp
  experiments/picking_records.cpp
  experiments/scene_runner.cpp
  experiments/records.cpp
  experiments/registry.cpp
  experiments/ranking_fit.cpp
  experiments/robustness_experiment.cpp
  experiments/perception_metrics.cpp
  experiments/perception_experiment.cpp)

# Debian's MuJoCo 2.2.2 package exports /usr/include/libqhull_r/, which exists only with
# libqhull-dev; MuJoCo's public headers need none of it, so drop the dangling path.
get_target_property(_mog_mujoco_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mog_mujoco_inc EXCLUDE REGEX "libqhull")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mog_mujoco_inc}")

mog_module(physics DEPS mog::grasp SOURCES
  physics/mjcf.cpp
  physics/mujoco_runtime.cpp
  physics/model_cache.cpp
  physics/mujoco_world.cpp
  physics/failure.cpp
  physics/mujoco_simulator.cpp
  physics/mujoco_cell.cpp
  physics/gl_context.cpp
  physics/camera_mjcf.cpp
  physics/camera_image.cpp
  physics/sensor_noise.cpp
  physics/camera_renderer.cpp)
# the camera's OpenGL (EGL or OSMesa) is loaded at run time: headers only, and dlopen.
target_link_libraries(mog_physics PRIVATE mujoco::mujoco Threads::Threads ${CMAKE_DL_LIBS})

mog_module(plan DEPS mog::physics SOURCES
  plan/grasp_planner.cpp
  plan/grasp_verifier.cpp)
target_link_libraries(mog_plan PRIVATE Threads::Threads)

mog_module(pick DEPS mog::plan mog::perception SOURCES
  pick/clearing_cover.cpp
  pick/object_groups.cpp
  pick/observation.cpp
  pick/cell_observer.cpp
  pick/picking.cpp
  pick/picker.cpp
  pick/push_planner.cpp
  pick/simulated_cell.cpp
  pick/robot.cpp)
target_link_libraries(mog_experiments PRIVATE Threads::Threads)

# XGBoost (Debian's libxgboost-dev) fits the predicted ranking's model; only the fitting
# command links it. Its CMake package names an executable Debian does not ship, so the
# library is found directly.
find_library(MOG_XGBOOST_LIBRARY xgboost REQUIRED)
find_path(MOG_XGBOOST_INCLUDE_DIR xgboost/c_api.h REQUIRED)
target_link_libraries(mog_experiments PRIVATE ${MOG_XGBOOST_LIBRARY})
target_include_directories(mog_experiments SYSTEM PRIVATE ${MOG_XGBOOST_INCLUDE_DIR})
