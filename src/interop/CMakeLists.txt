# The interop layer: camera moves to and from other tools' formats (glTF camera animation,
# nerfstudio camera_path.json, COLMAP text models, transforms.json), GL-free and file-I/O-free
# except for reading a glTF's buffers; docs/interop.md.
file(GLOB interop_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_interop STATIC ${interop_sources})
target_link_libraries(flythrough_interop PUBLIC flythrough_motion flythrough_pathfile flythrough_base flythrough_base_files
                      nlohmann_json::nlohmann_json)
