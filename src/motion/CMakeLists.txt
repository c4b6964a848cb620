# The motion core: curves, arc length, easing, camera frames. GLM and the standard library only; no GL.
file(GLOB motion_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_motion STATIC ${motion_sources})
target_include_directories(flythrough_motion PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(flythrough_motion PUBLIC glm::glm)
target_compile_definitions(flythrough_motion PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
