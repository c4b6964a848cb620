# Replays every fuzz seed and saved fuzz finding (tests/data/fuzz-regressions) through the fuzzers'
# own entry points (fuzz/fuzz_entry.cpp, compiled here too) in the normal build.
if(NOT TARGET flythrough_scene)
  return()
endif()
add_executable(fuzzregress_tests fuzzregress_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry.cpp
                                 ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry_interop.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_entry_frames.cpp)
target_include_directories(fuzzregress_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzzregress_tests PRIVATE flythrough_scene flythrough_pathfile flythrough_motion flythrough_interop
                      flythrough_image flythrough_app GTest::gtest_main)
target_compile_definitions(fuzzregress_tests PRIVATE FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fuzzregress_tests PROPERTIES LABELS robustness DISCOVERY_TIMEOUT 60)
