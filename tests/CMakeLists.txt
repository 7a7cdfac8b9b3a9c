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
mog_test(io_json_read_test io/json_read_test.cpp DEPS mog::io)
mog_test(io_library_json_test io/library_json_test.cpp DEPS mog::io)
mog_test(io_scene_json_test io/scene_json_test.cpp DEPS mog::io)
mog_test(io_file_io_test io/file_io_test.cpp DEPS mog::io)
mog_test(io_parse_text_test io/parse_text_test.cpp DEPS mog::io)
mog_test(io_scene_render_test io/scene_render_test.cpp DEPS mog::io LibXml2::LibXml2)
mog_test(grasp_grasp_test grasp/grasp_test.cpp DEPS mog::grasp)
mog_test(apps_cli_test apps/cli_test.cpp DEPS mog_cli_lib LibXml2::LibXml2)
mog_test(grasp_conditions_test grasp/conditions_test.cpp DEPS mog::grasp Boost::headers)
mog_test(grasp_candidates_test grasp/candidates_test.cpp DEPS mog::grasp mog::io)
mog_test(experiments_protocol_test experiments/protocol_test.cpp DEPS mog::experiments mog::io)
