# The motion core: curves, arc length, easing, camera frames. GLM and the standard library only; no GL.
file(GLOB motion_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_motion STATIC ${motion_sources})
target_link_libraries(flythrough_motion PUBLIC flythrough_src_root)
