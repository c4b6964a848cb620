# The path-file layer: reads and writes camera path files (format v1, docs/path-format.md) into PathSpec.
add_library(flythrough_pathfile STATIC path_file.cpp)
target_include_directories(flythrough_pathfile PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flythrough_pathfile PUBLIC flythrough_motion PRIVATE nlohmann_json::nlohmann_json)
