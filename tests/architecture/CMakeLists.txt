# The shape of the code (docs/architecture.md): which layer may include which, and no file in src/
# over 500 lines or function over 80 (Universal Ctags counts a function from its first to last line).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME architecture.layers
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py ${PROJECT_SOURCE_DIR}/src)
add_test(NAME architecture.layer_check_catches_violations
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_test.py)
add_test(NAME architecture.file_and_function_length
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-function-length.sh)
set_tests_properties(architecture.layers architecture.layer_check_catches_violations
  architecture.file_and_function_length PROPERTIES LABELS architecture)
