# The video layer and the video outputs of the flythrough command: the codec table against a fake
# libavcodec, and end-to-end renders and encodes at 64x36 checked with ffprobe / ffmpeg (Debian
# ffmpeg, installed by scripts/install-deps.sh).
file(GLOB video_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(test_video ${video_test_sources})
target_link_libraries(test_video PRIVATE flythrough_video flythrough_image nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_include_directories(test_video PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_video PRIVATE FLYTHROUGH_EXE="$<TARGET_FILE:flythrough>"
                           FLYTHROUGH_HOOKED_EXE="$<TARGET_FILE:flythrough_hooked>")
add_dependencies(test_video flythrough flythrough_hooked)
gtest_discover_tests(test_video PROPERTIES LABELS "video" DISCOVERY_TIMEOUT 60)
