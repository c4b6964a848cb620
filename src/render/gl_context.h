// GlContext: one OpenGL 3.3+ core context as an object, with its own table of GL function pointers.
// No code in flythrough calls a gl* symbol: every call goes through `context.gl()`, a GladGLContext
// filled from the backend's get-proc-address (OSMesaGetProcAddress, eglGetProcAddress, and later
// glfwGetProcAddress for the viewer). The offscreen backends open their libraries at run time with
// dlopen, so nothing links libGL, libOSMesa or libEGL, and several backends live in one process.
//
//   flythrough::OffscreenContextOptions opts;
//   opts.backend = "egl";  // or "osmesa", the default
//   auto r = flythrough::create_offscreen_context(opts);
//   if (!r) { std::cerr << "flythrough: " << r.error().message() << "\n"; return 1; }
//   std::unique_ptr<flythrough::GlContext> ctx = std::move(*r);  // current on this thread
//   const GladGLContext& gl = ctx->gl();
//   gl.ClearColor(0, 0, 0, 1);
//   std::cout << ctx->renderer_string() << "\n";  // "llvmpipe (LLVM 15.0.6, 256 bits)"
//
// Current context. GL calls act on the context current on the calling thread, and the function
// pointers of every Mesa backend dispatch through that one current context, so `gl()` of a context
// that is not current would draw into another one. Switch only through make_current(): it first
// releases whichever GlContext is current on the thread, because two libraries (OSMesa, EGL) must not
// see each other's context as current. Creating and destroying a context likewise happen with no
// context current and then leave current the one that was before (creating: the new one instead).
// GL objects and RenderTargets must be destroyed before their context; their destructors and
// members make it current themselves.
#pragma once

#include "base/error.h"

#include <glad/gl.h>

#include <functional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

namespace flythrough {

struct GlVersion {
  int major = 0;
  int minor = 0;
  friend bool operator==(const GlVersion&, const GlVersion&) = default;
  friend auto operator<=>(const GlVersion&, const GlVersion&) = default;
};

// The oldest OpenGL the renderer is written against (core profile); load_gl refuses older ones.
inline constexpr GlVersion kMinGlVersion{3, 3};

// Fills `gl` through `get_proc_address` for the context current on this thread, for any backend.
// Returns the context's version, or an error if nothing loads or the version is below kMinGlVersion.
Result<GlVersion> load_gl(GladGLContext& gl, GLADloadfunc get_proc_address);

class GlContext {
 public:
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext();

  // Function pointers for this context; valid for calls while it is current (see the header comment).
  const GladGLContext& gl() const { return gl_; }
  GlVersion version() const { return version_; }

  // The backend's name ("osmesa", "egl", ...) and a one-line description of how it was made, e.g.
  // "egl (EGL_MESA_platform_surfaceless, EGL 1.5, Mesa Project)".
  virtual std::string_view backend() const = 0;
  virtual std::string description() const = 0;

  // glGetString(GL_RENDERER / GL_VERSION / GL_VENDOR); makes this context current first.
  std::string renderer_string();
  std::string version_string();
  std::string vendor_string();

  // Makes this the calling thread's current context, releasing the GlContext current there before.
  // Cheap when it already is. Fails (the Error's what says why) when the backend refuses.
  [[nodiscard]] Status make_current();
  // Leaves the calling thread with no current context if this one is current; otherwise no-op.
  void release_current();
  bool is_current() const;

 protected:
  GlContext() = default;
  // For backends: makes this context current and fills gl() and version() through `get_proc_address`.
  [[nodiscard]] Status load(GLADloadfunc get_proc_address);
  // For backends: bind and unbind the backend's context on the calling thread.
  virtual Status bind_current() = 0;
  virtual void unbind_current() = 0;
  // For backend destructors: runs `destroy` (which frees the backend's context) with no context
  // current on the thread, since destroying makes a Mesa library touch the current one, which may
  // belong to another library; then makes current again the other context that was current before.
  void destroy_released(const std::function<void()>& destroy);

 private:
  GladGLContext gl_{};
  GlVersion version_{};
};

// How an EGL context finds a display without a window system. Auto: the first GPU device (EGL
// device enumeration) that gives a context, else EGL_MESA_platform_surfaceless, else any device
// (Mesa lists llvmpipe as a software device).
enum class EglPlatform { Auto, Device, Surfaceless };

// A zero or empty field means the documented default.
struct OffscreenContextOptions {
  std::string backend;                           // "osmesa" | "egl"; empty: "osmesa"
  EglPlatform egl_platform = EglPlatform::Auto;  // egl only
  std::string osmesa_library;                    // empty: "libOSMesa.so.8" (Debian: libosmesa6)
  std::string egl_library;                       // empty: "libEGL.so.1" (Debian: libegl1)
};

// The names create_offscreen_context accepts, in the order of the usage text.
std::span<const std::string_view> offscreen_backend_names();

// Creates a windowless OpenGL 3.3+ core context of the chosen backend and makes it current on the
// calling thread (on failure, the context current before stays current). Draw into a RenderTarget
// (render_target.h): the backends have no usable default framebuffer. Errors name the backend and
// what failed, e.g.
//   unknown GL backend "vulkan" (expected one of: osmesa, egl)
//   osmesa: cannot load libOSMesa.so.8: ...: cannot open shared object file (Debian package libosmesa6)
Result<std::unique_ptr<GlContext>> create_offscreen_context(const OffscreenContextOptions& options);

}  // namespace flythrough
