# Path-file reader/writer tests (label "pathfile"). Inputs live in tests/data/paths/{good,bad}.
add_executable(pathfile_tests path_file_test.cpp frame_table_files_test.cpp)
target_link_libraries(pathfile_tests PRIVATE flythrough_pathfile GTest::gtest_main)
target_compile_definitions(pathfile_tests PRIVATE FLYTHROUGH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(pathfile_tests PROPERTIES LABELS pathfile)

# The JSON Schema (docs/path.schema.json) against the same corpus; skipped (exit 77) without python3-jsonschema.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME pathfile_schema
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_schema.py
                   ${PROJECT_SOURCE_DIR}/docs/path.schema.json
                   ${PROJECT_SOURCE_DIR}/tests/data/paths/good
                   ${PROJECT_SOURCE_DIR}/tests/data/paths/bad
                   ${PROJECT_SOURCE_DIR}/docs/path-format.md)
  set_tests_properties(pathfile_schema PROPERTIES LABELS pathfile SKIP_RETURN_CODE 77)
else()
  message(STATUS "python3 not found: pathfile_schema test not registered")
endif()
