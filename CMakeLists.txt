cmake_minimum_required(VERSION 3.25)
project(mog VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Multi-object push-grasp planning for convex extruded objects in the plane")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOG_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(MOG_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(MOG_WERROR "Treat warnings in mog's own code as errors" ON)
option(MOG_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOG_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
# A sanitized extension cannot be loaded by an uninstrumented interpreter.
if(MOG_SANITIZE OR MOG_FUZZ)
  set(_mog_python_default OFF)
else()
  set(_mog_python_default ON)
endif()
option(MOG_PYTHON "Build the Python module mog (pybind11, numpy)" ${_mog_python_default})
# Debian's interpreter is the one that sees Debian's numpy, pytest and matplotlib.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module and the tests")
endif()

# repeated builds (a second clone, the next CI run, the fresh-machine check) reuse
# compiled objects. Paths under the checkout count relative to it (CCACHE_BASEDIR), and
# builds with debug information hash their folder relative to it too (the prefix map),
# so a clone anywhere else hits the same cache entries.
find_program(MOG_CCACHE ccache)
if(MOG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${MOG_CCACHE})
  add_compile_options(-fdebug-prefix-map=${PROJECT_SOURCE_DIR}=.)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(MogOptions)
include(MogEmbed)

find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(mujoco 2.2 REQUIRED)
include(MogMujocoTarget)
# Debian's per-module OpenCV packages carry no CMake package: cmake/FindOpenCV.cmake.
# (imgcodecs: only the PNG codec's tests use it, as an independent encoder and decoder.)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(PNG 1.6 REQUIRED)
find_package(Threads REQUIRED)

# the Python module and any installed consumer link these static libraries into shared
# objects.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(MOG_BUILD_TESTS)
  enable_testing()  # before python/, which adds its pytest tests
endif()
add_subdirectory(src)
add_subdirectory(apps)
if(MOG_PYTHON)
  add_subdirectory(python)
endif()

# the body of the fuzz target, also replayed on every saved input by the tests.
add_library(mog_fuzz_body STATIC fuzz/scene_fuzz_body.cpp)
target_include_directories(mog_fuzz_body PUBLIC ${PROJECT_SOURCE_DIR}/fuzz)
target_link_libraries(mog_fuzz_body PUBLIC mog::io mog::grasp)
mog_warnings(mog_fuzz_body)

if(MOG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(MOG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOG_FUZZ)
  add_subdirectory(fuzz)
endif()

include(MogInstall)
