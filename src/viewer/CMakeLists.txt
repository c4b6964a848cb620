# The interactive viewer (`flythrough view`): a GLFW window that is one more GlContext, drawing
# frames with the same SceneRenderer and RenderTarget as `render`, plus the overlay, HUD, free
# camera, path editing and file watching. The editing model, playback clock, free camera, overlay
# geometry and script parser are GL-free and unit-tested without a display. GLFW from Debian
# libglfw3-dev; the HUD font is stb_easy_font from libstb-dev (header only).
find_package(glfw3 3.3 REQUIRED)
find_path(FLYTHROUGH_STB_EASY_FONT_DIR stb/stb_easy_font.h REQUIRED)

file(GLOB viewer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(flythrough_viewer STATIC ${viewer_sources})
target_include_directories(flythrough_viewer PRIVATE ${FLYTHROUGH_STB_EASY_FONT_DIR})
target_link_libraries(flythrough_viewer PUBLIC flythrough_motion flythrough_pathfile flythrough_render
                      flythrough_image flythrough_base PRIVATE glfw)
