# Robustness of the whole program on untrusted input and over long renders.
add_executable(test_robustness robustness_test.cpp)
target_link_libraries(test_robustness PRIVATE flythrough_image nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(test_robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/app)
target_compile_definitions(test_robustness PRIVATE
  FLYTHROUGH_EXE="$<TARGET_FILE:flythrough>"
  FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_robustness flythrough)
gtest_discover_tests(test_robustness PROPERTIES LABELS "robustness" DISCOVERY_TIMEOUT 60)
