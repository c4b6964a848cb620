# Finds what the Python module (python/, docs/python.md) needs, before the libraries are added: the
# module is a shared object, so when it is built every library is compiled as position-independent
# code. Sets FLYTHROUGH_PYTHON_FOUND. Under scikit-build-core (`pip install .`) Python and nanobind
# come from the build environment; in the plain CMake build from the venv that
# scripts/install-python-deps.sh makes at build-venv/ (or -DPython_EXECUTABLE=... with nanobind in it).
# Without them the build goes on without the module and its tests, saying so in one STATUS line.
set(FLYTHROUGH_PYTHON_FOUND OFF)
if(NOT FLYTHROUGH_PYTHON)
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND NOT SKBUILD AND EXISTS ${PROJECT_SOURCE_DIR}/build-venv/bin/python)
  set(Python_EXECUTABLE ${PROJECT_SOURCE_DIR}/build-venv/bin/python)
endif()
find_package(Python 3.11 QUIET COMPONENTS Interpreter Development.Module)
if(NOT Python_FOUND)
  message(STATUS "Python module: left out (no Python 3.11+ interpreter with headers; docs/python.md)")
  return()
endif()
execute_process(COMMAND ${Python_EXECUTABLE} -m nanobind --cmake_dir OUTPUT_VARIABLE nanobind_cmake_dir
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE nanobind_missing)
if(nanobind_missing)
  message(STATUS "Python module: left out (no nanobind for ${Python_EXECUTABLE}: "
                 "bash scripts/install-python-deps.sh; docs/python.md)")
  return()
endif()
list(APPEND CMAKE_PREFIX_PATH ${nanobind_cmake_dir})
find_package(nanobind CONFIG QUIET)
if(NOT nanobind_FOUND)
  message(STATUS "Python module: left out (nanobind's CMake files at ${nanobind_cmake_dir} did not load)")
  return()
endif()
message(STATUS "Python module: built with ${Python_EXECUTABLE} (Python ${Python_VERSION}, nanobind ${nanobind_VERSION})")
set(FLYTHROUGH_PYTHON_FOUND ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
