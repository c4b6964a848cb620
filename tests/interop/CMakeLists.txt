# The interop layer (label "interop"): closed forms and write/read round trips, GL-free.
add_executable(interop_tests interop_test.cpp)
target_link_libraries(interop_tests PRIVATE flythrough_interop GTest::gtest_main)
gtest_discover_tests(interop_tests PROPERTIES LABELS interop)
