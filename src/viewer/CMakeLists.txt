# The interactive viewer (`flythrough view`): a GLFW window that is one more GlContext, drawing
# frames with the same SceneRenderer and RenderTarget as `render`, plus the overlay, HUD, free
# camera, path editing and file watching. The editing model, playback clock, free camera, overlay
# geometry and script parser are GL-free and unit-tested without a display. GLFW from Debian
# libglfw3-dev; the HUD font is stb_easy_font from libstb-dev (header only).
find_package(glfw3 3.3 REQUIRED)
find_path(FLYTHROUGH_STB_EASY_FONT_DIR stb/stb_easy_font.h REQUIRED)

add_library(flythrough_viewer STATIC
  path_editor.cpp
  playback.cpp
  free_camera.cpp
  screen_projection.cpp
  overlay_canvas.cpp
  key_chord.cpp
  view_script.cpp
  file_watch.cpp
  path_overlay.cpp
  glfw_window.cpp
  overlay_renderer.cpp
  viewer.cpp)
target_include_directories(flythrough_viewer PUBLIC ${PROJECT_SOURCE_DIR}/src
                           PRIVATE ${FLYTHROUGH_STB_EASY_FONT_DIR})
target_link_libraries(flythrough_viewer PUBLIC flythrough_motion flythrough_pathfile flythrough_render
                      flythrough_image glm::glm PRIVATE glfw)
