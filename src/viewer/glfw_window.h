// GlfwWindow: the viewer's window as one more GlContext (render/gl_context.h): a resizable GLFW
// window with an OpenGL 3.3 core context whose function table is loaded through glfwGetProcAddress,
// so SceneRenderer and RenderTarget draw into it exactly as into the offscreen backends. GlfwLibrary
// holds glfwInit / glfwTerminate for the windows made while it lives.
//
//   auto library = GlfwLibrary::init();
//   if (!library) { std::cerr << "flythrough: " << library.error().message() << "\n"; return 1; }  // no display
//   auto window = GlfwWindow::create(**library, {.width = 1280, .height = 720, .title = "flythrough"});
//   if (!window) { std::cerr << "flythrough: " << window.error().message() << "\n"; return 1; }
//   (*window)->framebuffer_size();   // pixels; on HiDPI larger than the window's size in screen units
//   (*window)->swap_buffers();
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "base/error.h"

#include <memory>
#include <string>

struct GLFWwindow;

namespace flythrough {

class GlfwLibrary {
 public:
  // Fails (one line, GLFW's own reason) when there is no display to connect to.
  static Result<std::unique_ptr<GlfwLibrary>> init();
  GlfwLibrary(const GlfwLibrary&) = delete;
  GlfwLibrary& operator=(const GlfwLibrary&) = delete;
  ~GlfwLibrary();

 private:
  GlfwLibrary() = default;
};

struct WindowOptions {
  int width = 1280;  // framebuffer pixels wanted (the window's size follows the content scale)
  int height = 720;
  std::string title = "flythrough";
  bool vsync = true;  // swap interval 1
};

struct PixelSize {
  int width = 0, height = 0;
  friend bool operator==(const PixelSize&, const PixelSize&) = default;
};

class GlfwWindow final : public GlContext {
 public:
  // Creates the window, makes its context current and loads GL. Errors name what failed, e.g.
  //   glfw: cannot create a window with an OpenGL 3.3 core context: GLX: Failed to create context: ...
  static Result<std::unique_ptr<GlfwWindow>> create(GlfwLibrary& library, const WindowOptions& options);
  ~GlfwWindow() override;

  std::string_view backend() const override { return "glfw"; }
  std::string description() const override;

  GLFWwindow* handle() const { return window_; }
  PixelSize framebuffer_size() const;
  PixelSize window_size() const;  // screen coordinates (cursor positions are in these)
  double content_scale() const;   // framebuffer pixels per screen unit (1 without HiDPI)
  // Resizes so the framebuffer becomes `size` pixels (as far as the window system allows).
  void set_framebuffer_size(PixelSize size);
  bool should_close() const;
  void set_should_close(bool close);
  void set_title(const std::string& title);
  void swap_buffers();

 protected:
  Status bind_current() override;
  void unbind_current() override;

 private:
  explicit GlfwWindow(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_ = nullptr;
};

// GLFW's description of its last error ("X11: The DISPLAY environment variable is missing"), or
// "unknown GLFW error".
std::string glfw_last_error();

}  // namespace flythrough
