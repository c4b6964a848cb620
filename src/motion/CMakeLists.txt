# The motion core: curves, arc length, easing, camera frames. GLM, the standard library and the header-only
# base layer (the one error shape) only; no GL.
file(GLOB motion_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_motion STATIC ${motion_sources})
target_link_libraries(flythrough_motion PUBLIC flythrough_base)
