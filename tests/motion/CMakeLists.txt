file(GLOB motion_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_motion ${motion_test_sources})
target_link_libraries(test_motion PRIVATE flythrough_motion GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_motion PROPERTIES LABELS "motion" DISCOVERY_TIMEOUT 60)
