# A project that uses an installed mog: build it with
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=/usr/local   (where mog is installed)
#   cmake --build build-example && build-example/plan_grasp data/scenes/default.json
cmake_minimum_required(VERSION 3.25)
project(mog_consumer_example LANGUAGES CXX)

find_package(mog 0.1 REQUIRED)

add_executable(plan_grasp plan_grasp.cpp)
target_link_libraries(plan_grasp PRIVATE mog::mog)
