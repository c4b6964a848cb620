# Google Benchmark targets; built, never run as tests.
find_package(benchmark REQUIRED)
add_executable(bench_motion bench_motion.cpp)
target_link_libraries(bench_motion PRIVATE flythrough_motion benchmark::benchmark)
file(GLOB bench_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${bench_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# Accuracy and cost tables of the arc-length methods (docs/arc-length.md); a program, not a test.
add_executable(arc_length_accuracy arc_length_accuracy.cpp)
target_link_libraries(arc_length_accuracy PRIVATE flythrough_motion)
