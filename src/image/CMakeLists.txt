# Image files for the offscreen renderer: PNG encode/decode (libpng), JPEG (libjpeg-turbo), OpenEXR,
# atomic file writes and the threaded frame writer. No GL: the render layer hands it finished pixels.
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenEXR 3 REQUIRED CONFIG)
file(GLOB image_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_image STATIC ${image_sources})
target_link_libraries(flythrough_image PUBLIC flythrough_base Threads::Threads PRIVATE PNG::PNG JPEG::JPEG OpenEXR::OpenEXR)
