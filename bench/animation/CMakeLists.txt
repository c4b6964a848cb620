# Animation evaluation benchmark (Google Benchmark; docs/performance.md, "Animation evaluation").
add_executable(animation_bench animation_bench.cpp)
target_link_libraries(animation_bench PRIVATE flythrough_scene benchmark::benchmark)
