# The path-file layer: reads and writes camera path files (format v1, docs/path-format.md) into PathSpec.
file(GLOB pathfile_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(flythrough_pathfile STATIC ${pathfile_sources})
target_link_libraries(flythrough_pathfile PUBLIC flythrough_motion flythrough_base PRIVATE flythrough_base_files nlohmann_json::nlohmann_json)
