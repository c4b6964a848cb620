# Video files from rendered frames through FFmpeg's libraries (Debian libavformat-dev, libavcodec-dev,
# libswscale-dev, libavutil-dev): the codec table, the encoder, and the threaded writer that puts the
# file under its final name only when it is complete. No GL: it takes finished images.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
file(GLOB video_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_video STATIC ${video_sources})
target_link_libraries(flythrough_video PUBLIC flythrough_image flythrough_base Threads::Threads PRIVATE PkgConfig::LIBAV)
