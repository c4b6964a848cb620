#include "viewer/glfw_window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cmath>

namespace flythrough {

std::string glfw_last_error() {
  const char* description = nullptr;
  const int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR || description == nullptr) return "unknown GLFW error";
  return description;
}

Result<std::unique_ptr<GlfwLibrary>> GlfwLibrary::init() {
  // Only glfwGetError reports failures: no process-wide error callback is installed.
  if (glfwInit() != GLFW_TRUE) {
    const std::string why = glfw_last_error();
    glfwTerminate();
    return fail("", "", "glfw: " + why);
  }
  return std::unique_ptr<GlfwLibrary>(new GlfwLibrary());
}

GlfwLibrary::~GlfwLibrary() { glfwTerminate(); }

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::create(GlfwLibrary&, const WindowOptions& options) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, kMinGlVersion.major);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, kMinGlVersion.minor);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // The scene is drawn into a RenderTarget and blitted: the window needs no depth, MSAA or sRGB.
  glfwWindowHint(GLFW_SAMPLES, 0);
  glfwWindowHint(GLFW_DEPTH_BITS, 0);
  glfwWindowHint(GLFW_STENCIL_BITS, 0);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_FALSE);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_COCOA_RETINA_FRAMEBUFFER, GLFW_TRUE);
  GLFWwindow* handle = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (handle == nullptr) {
    return fail("", "",
                "glfw: cannot create a window with an OpenGL " + std::to_string(kMinGlVersion.major) + "." +
                    std::to_string(kMinGlVersion.minor) + " core context: " + glfw_last_error());
  }
  std::unique_ptr<GlfwWindow> window(new GlfwWindow(handle));
  if (Status loaded = window->load(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress)); !loaded)
    return fail("", "", "glfw: " + loaded.error().message());
  glfwSwapInterval(options.vsync ? 1 : 0);
  // HiDPI: ask for the framebuffer size, not the screen-unit size.
  window->set_framebuffer_size({options.width, options.height});
  return window;
}

GlfwWindow::~GlfwWindow() {
  destroy_released([this] { glfwDestroyWindow(window_); });
}

std::string GlfwWindow::description() const { return std::string("glfw (GLFW ") + glfwGetVersionString() + ")"; }

Status GlfwWindow::bind_current() {
  glfwMakeContextCurrent(window_);
  if (glfwGetCurrentContext() == window_) return {};
  return fail("", "", "glfw: cannot make the window's context current: " + glfw_last_error());
}

void GlfwWindow::unbind_current() { glfwMakeContextCurrent(nullptr); }

PixelSize GlfwWindow::framebuffer_size() const {
  PixelSize size;
  glfwGetFramebufferSize(window_, &size.width, &size.height);
  return size;
}

PixelSize GlfwWindow::window_size() const {
  PixelSize size;
  glfwGetWindowSize(window_, &size.width, &size.height);
  return size;
}

double GlfwWindow::content_scale() const {
  const PixelSize fb = framebuffer_size(), win = window_size();
  return win.width > 0 && fb.width > 0 ? double(fb.width) / win.width : 1.0;
}

void GlfwWindow::set_framebuffer_size(PixelSize size) {
  const PixelSize fb = framebuffer_size();
  if (fb == size) return;
  const PixelSize win = window_size();
  if (fb.width <= 0 || fb.height <= 0 || win.width <= 0 || win.height <= 0) return;
  const int w = static_cast<int>(std::lround(size.width * double(win.width) / fb.width));
  const int h = static_cast<int>(std::lround(size.height * double(win.height) / fb.height));
  glfwSetWindowSize(window_, w, h);
  // The window system applies the size asynchronously; wait for it briefly.
  for (int i = 0; i < 50 && framebuffer_size() != size; ++i) glfwWaitEventsTimeout(0.01);
}

bool GlfwWindow::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void GlfwWindow::set_should_close(bool close) { glfwSetWindowShouldClose(window_, close ? GLFW_TRUE : GLFW_FALSE); }

void GlfwWindow::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void GlfwWindow::swap_buffers() { glfwSwapBuffers(window_); }

}  // namespace flythrough
