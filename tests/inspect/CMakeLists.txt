add_executable(test_inspect inspect_test.cpp surface_flow_test.cpp)
target_link_libraries(test_inspect PRIVATE flythrough_inspect GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_inspect PROPERTIES LABELS "inspect" DISCOVERY_TIMEOUT 60)
