# Image files for the offscreen renderer: PNG encode/decode (libpng), JPEG (libjpeg-turbo), OpenEXR
# output, atomic file writes and the threaded frame writer; HDR environment images (Radiance .hdr
# through Debian's libstb, OpenEXR through libopenexr-dev). No GL: the render layer hands it
# finished pixels.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
file(GLOB image_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_image STATIC ${image_sources})
target_link_libraries(flythrough_image PUBLIC flythrough_base Threads::Threads
                      PRIVATE PNG::PNG JPEG::JPEG OpenEXR::OpenEXR OpenEXR::OpenEXRCore PkgConfig::STB)
