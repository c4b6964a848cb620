# PNG encode speed per 720p frame for several zlib levels and filters, and frame-writer throughput.
find_package(benchmark REQUIRED)
add_executable(bench_image png_encode_bench.cpp)
target_link_libraries(bench_image PRIVATE flythrough_image benchmark::benchmark)
