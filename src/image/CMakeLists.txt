# Image files for the offscreen renderer: PNG encode/decode (libpng), JPEG (libjpeg-turbo), OpenEXR
# output, atomic file writes and the threaded frame writer; HDR environment images (Radiance .hdr
# by its own decoder, OpenEXR through libopenexr-dev; base/input_file.h checks every input's kind). No GL:
# the render layer hands it finished pixels.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# OpenEXR: found once, in the top-level CMakeLists.txt (it hides Debian's PyImath notices).
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
file(GLOB image_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_image STATIC ${image_sources})
target_link_libraries(flythrough_image PUBLIC flythrough_base flythrough_base_files Threads::Threads
                      PRIVATE PNG::PNG JPEG::JPEG OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::STB)
