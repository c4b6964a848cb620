# Tests of the GL layer on every offscreen backend (OSMesa and EGL in one process), label "render".
add_executable(render_tests
  context_test.cpp
  render_target_test.cpp
  program_test.cpp
  triangle_scene.cpp)
target_link_libraries(render_tests PRIVATE flythrough_render GTest::gtest_main)
# Sanitizer builds: ignore Mesa's own leak (see the file); no effect on other builds.
set(render_test_env "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan-mesa.supp")
gtest_discover_tests(render_tests TEST_PREFIX "render." PROPERTIES LABELS render ENVIRONMENT "${render_test_env}")

add_test(NAME render.no_direct_gl_calls
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DOBJDUMP=${CMAKE_OBJDUMP}
          -DLIB=$<TARGET_FILE:flythrough_render> -DEXE=$<TARGET_FILE:render_tests>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_gl_link.cmake)
set_tests_properties(render.no_direct_gl_calls PROPERTIES LABELS render)

# Not a test: prints how long PBO readback of a 1280x720 frame takes (see its header comment).
add_executable(render_readback_timing readback_timing.cpp triangle_scene.cpp)
target_link_libraries(render_readback_timing PRIVATE flythrough_render)

# The scene renderer (src/render/scene_renderer.h) through OSMesa: scenes built in memory, the
# default scene and, when ../shared/gltf-samples exists, a few Khronos sample models. Label "render".
# FLYTHROUGH_TEST_IMAGE_DIR=<dir> makes it write every frame it renders as a PNG there.
add_executable(scene_render_tests scene_render_test.cpp scene_builders.cpp triangle_scene.cpp)
target_link_libraries(scene_render_tests PRIVATE flythrough_render flythrough_scene flythrough_image GTest::gtest_main)
target_compile_definitions(scene_render_tests PRIVATE
  FLYTHROUGH_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default.glb"
  FLYTHROUGH_GLTF_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/../shared/gltf-samples")
gtest_discover_tests(scene_render_tests TEST_PREFIX "render." PROPERTIES LABELS render ENVIRONMENT "${render_test_env}")

# Not a test: prints the draw time per frame of the default scene (and a many-draws scene) at
# 1280x720 through an offscreen backend (see its header comment).
add_executable(scene_render_timing scene_render_timing.cpp scene_builders.cpp triangle_scene.cpp)
target_link_libraries(scene_render_timing PRIVATE flythrough_render flythrough_scene flythrough_image)
target_compile_definitions(scene_render_timing PRIVATE
  FLYTHROUGH_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default.glb")
