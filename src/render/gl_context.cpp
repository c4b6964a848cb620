#include "render/gl_context.h"

#include "render/offscreen_backends.h"

#include <array>
#include <string>

namespace flythrough {

namespace {

// The GlContext current on this thread. It mirrors the driver's own per-thread current context,
// which make_current needs to release first when switching between libraries (OSMesa <-> EGL).
thread_local GlContext* t_current = nullptr;

constexpr std::array<std::string_view, 2> kBackendNames{"osmesa", "egl"};

std::string gl_string(const GladGLContext& gl, GLenum name) {
  const auto* s = reinterpret_cast<const char*>(gl.GetString(name));
  return s != nullptr ? std::string(s) : std::string();
}

}  // namespace

Result<GlVersion> load_gl(GladGLContext& gl, GLADloadfunc get_proc_address) {
  gl = GladGLContext{};
  const int loaded = gladLoadGLContext(&gl, get_proc_address);
  if (loaded == 0 || gl.GetString == nullptr) {
    return fail("", "", "cannot load OpenGL functions (no current context, or glGetString/GL_VERSION failed)");
  }
  const GlVersion version{GLAD_VERSION_MAJOR(loaded), GLAD_VERSION_MINOR(loaded)};
  if (version < kMinGlVersion) {
    return fail("", "",
                "OpenGL " + std::to_string(version.major) + "." + std::to_string(version.minor) + " (\"" +
                    gl_string(gl, GL_VERSION) + "\") is too old: need " + std::to_string(kMinGlVersion.major) + "." +
                    std::to_string(kMinGlVersion.minor) + " core or newer");
  }
  return version;
}

GlContext::~GlContext() {
  // Backends release in their own destructor; this only keeps the mirror from dangling.
  if (t_current == this) t_current = nullptr;
}

std::string GlContext::renderer_string() { return make_current() ? gl_string(gl_, GL_RENDERER) : std::string(); }

std::string GlContext::version_string() { return make_current() ? gl_string(gl_, GL_VERSION) : std::string(); }

std::string GlContext::vendor_string() { return make_current() ? gl_string(gl_, GL_VENDOR) : std::string(); }

Status GlContext::make_current() {
  if (t_current == this) return {};
  if (t_current != nullptr) t_current->release_current();
  if (Status bound = bind_current(); !bound) return bound;
  t_current = this;
  return {};
}

void GlContext::release_current() {
  if (t_current != this) return;
  unbind_current();
  t_current = nullptr;
}

bool GlContext::is_current() const { return t_current == this; }

Status GlContext::load(GLADloadfunc get_proc_address) {
  if (Status current = make_current(); !current) return current;
  Result<GlVersion> v = load_gl(gl_, get_proc_address);
  if (!v) return fail("", "", v.error().message());
  version_ = *v;
  return {};
}

void GlContext::destroy_released(const std::function<void()>& destroy) {
  GlContext* previous = t_current == this ? nullptr : t_current;
  if (t_current != nullptr) t_current->release_current();
  destroy();
  if (previous != nullptr) (void)previous->make_current();
}

std::span<const std::string_view> offscreen_backend_names() { return kBackendNames; }

Result<std::unique_ptr<GlContext>> create_offscreen_context(const OffscreenContextOptions& options) {
  const std::string_view backend = options.backend.empty() ? kBackendNames[0] : options.backend;
  if (backend != "osmesa" && backend != "egl") {
    std::string names;
    for (std::string_view n : kBackendNames) names += (names.empty() ? "" : ", ") + std::string(n);
    return fail("", "", "unknown GL backend \"" + std::string(backend) + "\" (expected one of: " + names + ")");
  }
  // A library creating a context may look at the current one, which may belong to another library.
  GlContext* previous = t_current;
  if (previous != nullptr) previous->release_current();
  Result<std::unique_ptr<GlContext>> r =
      backend == "osmesa" ? create_osmesa_context(options) : create_egl_context(options);
  if (!r && previous != nullptr) (void)previous->make_current();
  return r;
}

}  // namespace flythrough
