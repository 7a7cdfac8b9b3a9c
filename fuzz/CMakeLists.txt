# libFuzzer needs clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MOG_FUZZ=ON needs clang: configure with CC=clang CXX=clang++")
endif()
add_executable(fuzz_scene fuzz_scene.cpp)
target_link_libraries(fuzz_scene PRIVATE mog_fuzz_body)
target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer,address,undefined)

# a short run in the test suite (scripts/test.sh builds this with its sanitizer pass): the
# fuzz target builds with clang, replays the seed corpus and every saved regression, and
# fuzzes for a few seconds. New inputs go to the build tree's corpus, faults to artifacts/.
if(MOG_BUILD_TESTS)
  set(MOG_FUZZ_SECONDS 15 CACHE STRING "How long the test suite's fuzz run lasts, s")
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  add_test(NAME fuzz_scene_short_run
           COMMAND fuzz_scene -max_total_time=${MOG_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=2048
                   -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/
                   ${CMAKE_CURRENT_BINARY_DIR}/corpus ${PROJECT_SOURCE_DIR}/tests/data/fuzz_corpus
                   ${PROJECT_SOURCE_DIR}/tests/data/fuzz_regressions)
  set_tests_properties(fuzz_scene_short_run PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
