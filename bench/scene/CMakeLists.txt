# Load-time benchmark for a generated ~1M-triangle GLB (not a test: it prints timings).
add_executable(scene_load_bench scene_load_bench.cpp)
target_link_libraries(scene_load_bench PRIVATE flythrough_scene nlohmann_json::nlohmann_json)
