cmake_minimum_required(VERSION 3.25)
project(flythrough VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the renderer and the arc-length tables are the hot paths.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FLYTHROUGH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLYTHROUGH_BENCHMARKS "Build the Google Benchmark targets" ON)
option(FLYTHROUGH_FUZZ "libFuzzer build (clang): only motion, pathfile, interop, image, scene and fuzz/" OFF)
option(FLYTHROUGH_PYTHON "Build the Python module (python/) when Python and nanobind are found" ON)

# Precise floating point everywhere: no -ffast-math, no FMA contraction surprises across builds.
add_compile_options(-Wall -Wextra -fno-fast-math -ffp-contract=off)
if(FLYTHROUGH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
# OpenEXR, found here once for src/image and the tests that read EXRs back. Debian 12's libimath-dev
# exports Imath::PyImath_Python3_11, whose library only python3-imath installs, and its Targets file
# then prints three "does not exist" notices that make a good install look broken. We never link
# PyImath, so STATUS notices are hidden while it is found (warnings and errors still show).
set(saved_message_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
find_package(OpenEXR 3 REQUIRED CONFIG)
set(CMAKE_MESSAGE_LOG_LEVEL "${saved_message_log_level}")

enable_testing()
if(NOT FLYTHROUGH_FUZZ AND NOT FLYTHROUGH_SANITIZE)
  # Sets FLYTHROUGH_PYTHON_FOUND, and position-independent code for the module when it is.
  include(cmake/FlythroughPython.cmake)
endif()

# One target per layer; each folder owns its CMakeLists.txt.
add_subdirectory(src/base)
add_subdirectory(src/motion)
add_subdirectory(src/pathfile)
if(FLYTHROUGH_FUZZ)
  # The fuzz build needs only the layers that read untrusted files (docs/robustness.md).
  add_subdirectory(src/interop)
  add_subdirectory(src/image)
  add_subdirectory(src/scene)
  add_subdirectory(fuzz)
  return()
endif()
foreach(layer interop image video scene render inspect viewer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/CMakeLists.txt)
    add_subdirectory(src/${layer})
  endif()
endforeach()
add_subdirectory(src/app)
if(FLYTHROUGH_PYTHON_FOUND)
  add_subdirectory(python)
endif()

# `pip install .` (scikit-build-core) builds only the module.
if(SKBUILD)
  return()
endif()
add_subdirectory(tests)
if(FLYTHROUGH_BENCHMARKS)
  add_subdirectory(bench)
endif()
