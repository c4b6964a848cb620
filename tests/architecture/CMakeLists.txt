# The shape of the code (docs/architecture.md): which layer may include which, no GL outside
# src/render, and no file in src/ over 500 lines or function over 80 (Universal Ctags counts a
# function from its first to last line).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.layers
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME architecture.layer_check_catches_violations
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
add_test(NAME architecture.file_and_function_length
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-function-length.sh)
# Only src/render talks to GL, also through glad's function table, which nm cannot see (check_no_gl.py).
add_test(NAME architecture.no_gl_outside_render
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_gl.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME architecture.no_gl_check_catches_violations
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_no_gl_test.py)
set_tests_properties(architecture.layers architecture.layer_check_catches_violations
  architecture.file_and_function_length architecture.no_gl_outside_render
  architecture.no_gl_check_catches_violations PROPERTIES LABELS architecture)
# Every C++ file as clang-format (Debian 12's, 14) makes it with .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  add_test(NAME architecture.format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
  set_tests_properties(architecture.format PROPERTIES LABELS architecture)
else()
  message(WARNING "clang-format not found: architecture.format is not registered (scripts/install-deps.sh installs it)")
endif()
