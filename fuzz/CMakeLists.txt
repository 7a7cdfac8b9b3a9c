# libFuzzer needs clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOG_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
endif()
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE mog_fuzz_body)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
