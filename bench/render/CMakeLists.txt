# Timing programs of the GL layer (not tests, not Google Benchmark: each prints its own table; see
# their header comments). They reuse the scene builders of tests/render.
set(render_test_dir ${PROJECT_SOURCE_DIR}/tests/render)

# How long PBO readback of a 1280x720 frame takes.
add_executable(render_readback_timing readback_timing.cpp ${render_test_dir}/triangle_scene.cpp)
target_include_directories(render_readback_timing PRIVATE ${render_test_dir})
target_link_libraries(render_readback_timing PRIVATE flythrough_render)

# The draw time per frame of the default scene (and a many-draws scene) at 1280x720 through an
# offscreen backend.
add_executable(scene_render_timing scene_render_timing.cpp ${render_test_dir}/scene_builders.cpp
               ${render_test_dir}/triangle_scene.cpp)
target_include_directories(scene_render_timing PRIVATE ${render_test_dir})
target_link_libraries(scene_render_timing PRIVATE flythrough_render flythrough_scene flythrough_image)
target_compile_definitions(scene_render_timing PRIVATE
  FLYTHROUGH_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default.glb")
