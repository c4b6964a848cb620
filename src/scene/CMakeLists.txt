# The scene layer: glTF 2.0 (tinygltf, header-only, compiled in detail/tinygltf_impl.cpp) into our own types.
# Links Debian's libstb for stb_image, libwebp for EXT_texture_webp and libdraco for
# KHR_draco_mesh_compression; never libtinygltf.so.
find_package(draco CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)  # EXT_texture_webp
find_package(ZLIB REQUIRED)  # detail/png_inflate.cpp measures PNG pixel streams before stb_image

file(GLOB scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(flythrough_scene STATIC ${scene_sources})
target_link_libraries(flythrough_scene
  PUBLIC flythrough_base flythrough_base_files
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB PkgConfig::WEBP ZLIB::ZLIB draco::draco Threads::Threads)
