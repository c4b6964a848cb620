# End-to-end tests of the flythrough command: they run the built binary as a user would.
file(GLOB app_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_app ${app_test_sources})
target_link_libraries(test_app PRIVATE flythrough_app flythrough_image nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(test_app PRIVATE
  FLYTHROUGH_EXE="$<TARGET_FILE:flythrough>"
  FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(test_app flythrough)
gtest_discover_tests(test_app PROPERTIES LABELS "app" DISCOVERY_TIMEOUT 60)

# cmake --install into a temporary prefix, then render one frame with the installed binary.
add_test(NAME install_renders_one_frame
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR})
set_tests_properties(install_renders_one_frame PROPERTIES LABELS app TIMEOUT 120)
