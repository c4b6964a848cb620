// The EGL backend: a core-profile context with no window system and no surface, from libEGL.so.1
// opened with dlopen (on Debian that is glvnd, which dispatches to Mesa or a GPU vendor's driver).
#include "render/offscreen_backends.h"
#include "render/shared_library.h"

// Types, constants and PFN typedefs only: no prototypes, so nothing can call EGL without dlsym.
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace flythrough {

namespace {

constexpr const char* kDefaultLibrary = "libEGL.so.1";
constexpr EGLint kMaxDevices = 16;  // more than any machine has GPUs; the rest are ignored

struct EglApi {
  PFNEGLGETPROCADDRESSPROC get_proc_address = nullptr;
  PFNEGLGETERRORPROC get_error = nullptr;
  PFNEGLQUERYSTRINGPROC query_string = nullptr;
  PFNEGLINITIALIZEPROC initialize = nullptr;
  PFNEGLBINDAPIPROC bind_api = nullptr;
  PFNEGLCHOOSECONFIGPROC choose_config = nullptr;
  PFNEGLCREATECONTEXTPROC create_context = nullptr;
  PFNEGLDESTROYCONTEXTPROC destroy_context = nullptr;
  PFNEGLMAKECURRENTPROC make_current = nullptr;
  // Extensions, from eglGetProcAddress.
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display = nullptr;
  PFNEGLQUERYDEVICESEXTPROC query_devices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string = nullptr;
};

std::string egl_error_name(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "EGL error " + std::to_string(code);
  }
}

// True if the space-separated extension list `list` (may be null) names `name`.
bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(SharedLibrary library, const EglApi& api, EGLDisplay display, EGLContext context, std::string how)
      : library_(std::move(library)), api_(api), display_(display), context_(context), how_(std::move(how)) {}

  ~EglContext() override {
    destroy_released([this] { api_.destroy_context(display_, context_); });
    // No eglTerminate: EGL displays are per process, not per caller, so terminating would destroy
    // the contexts of every other EglContext on the same device. The display lives until exit.
  }

  Status init() {
    // eglGetProcAddress returns core GL functions too (EGL_KHR_get_all_proc_addresses, checked).
    return load(reinterpret_cast<GLADloadfunc>(api_.get_proc_address));
  }

  std::string_view backend() const override { return "egl"; }
  std::string description() const override { return "egl (" + how_ + ")"; }

 protected:
  Status bind_current() override {
    if (api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_TRUE) return {};
    return fail("", "", "egl: eglMakeCurrent failed: " + egl_error_name(api_.get_error()));
  }
  void unbind_current() override { api_.make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

 private:
  SharedLibrary library_;
  EglApi api_;
  EGLDisplay display_;
  EGLContext context_;
  std::string how_;
};

// One display to try: how to get it and how to describe it.
struct Candidate {
  EGLenum platform;
  void* native;
  std::string label;
};

// Initializes `c`'s display and creates a core context on it; on failure says why in `why`.
EGLContext create_on(const EglApi& api, const Candidate& c, EGLDisplay* display_out, std::string* how,
                     std::string* why) {
  EGLDisplay display = api.get_platform_display(c.platform, c.native, nullptr);
  if (display == EGL_NO_DISPLAY) {
    *why = c.label + ": eglGetPlatformDisplayEXT failed: " + egl_error_name(api.get_error());
    return EGL_NO_CONTEXT;
  }
  EGLint major = 0, minor = 0;
  if (api.initialize(display, &major, &minor) != EGL_TRUE) {
    *why = c.label + ": eglInitialize failed: " + egl_error_name(api.get_error());
    return EGL_NO_CONTEXT;
  }
  const char* extensions = api.query_string(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    *why = c.label + ": no EGL_KHR_surfaceless_context (needed to draw without a surface)";
    return EGL_NO_CONTEXT;
  }
  if ((major == 1 && minor < 5) && !has_extension(extensions, "EGL_KHR_create_context")) {
    *why = c.label + ": EGL " + std::to_string(major) + "." + std::to_string(minor) +
           " without EGL_KHR_create_context cannot ask for a core profile";
    return EGL_NO_CONTEXT;
  }
  if (api.bind_api(EGL_OPENGL_API) != EGL_TRUE) {
    *why = c.label + ": eglBindAPI(EGL_OPENGL_API) failed: " + egl_error_name(api.get_error());
    return EGL_NO_CONTEXT;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const std::array<EGLint, 5> config_attribs{EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE,
                                               EGL_NONE};
    EGLint count = 0;
    if (api.choose_config(display, config_attribs.data(), &config, 1, &count) != EGL_TRUE || count < 1) {
      *why = c.label + ": no EGLConfig renders OpenGL";
      return EGL_NO_CONTEXT;
    }
  }
  // Asking for 3.3 core gives the newest core version the driver has (Mesa llvmpipe: 4.5).
  const std::array<EGLint, 7> context_attribs{EGL_CONTEXT_MAJOR_VERSION,
                                              kMinGlVersion.major,
                                              EGL_CONTEXT_MINOR_VERSION,
                                              kMinGlVersion.minor,
                                              EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                              EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                              EGL_NONE};
  EGLContext context = api.create_context(display, config, EGL_NO_CONTEXT, context_attribs.data());
  if (context == EGL_NO_CONTEXT) {
    *why = c.label + ": eglCreateContext refused OpenGL " + std::to_string(kMinGlVersion.major) + "." +
           std::to_string(kMinGlVersion.minor) + " core: " + egl_error_name(api.get_error());
    return EGL_NO_CONTEXT;
  }
  const char* vendor = api.query_string(display, EGL_VENDOR);
  *how = c.label + ", EGL " + std::to_string(major) + "." + std::to_string(minor) +
         (vendor != nullptr ? std::string(", ") + vendor : std::string());
  *display_out = display;
  return context;
}

// The core EGL 1.4 entry points of `library` (named `file` in messages).
Result<EglApi> load_core_api(const SharedLibrary& library, const std::string& file) {
  EglApi api;
  api.get_proc_address = library.symbol<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress");
  api.get_error = library.symbol<PFNEGLGETERRORPROC>("eglGetError");
  api.query_string = library.symbol<PFNEGLQUERYSTRINGPROC>("eglQueryString");
  api.initialize = library.symbol<PFNEGLINITIALIZEPROC>("eglInitialize");
  api.bind_api = library.symbol<PFNEGLBINDAPIPROC>("eglBindAPI");
  api.choose_config = library.symbol<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
  api.create_context = library.symbol<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
  api.destroy_context = library.symbol<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
  api.make_current = library.symbol<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
  if (api.get_proc_address == nullptr || api.get_error == nullptr || api.query_string == nullptr ||
      api.initialize == nullptr || api.bind_api == nullptr || api.choose_config == nullptr ||
      api.create_context == nullptr || api.destroy_context == nullptr || api.make_current == nullptr) {
    return fail("", "", "egl: " + file + " lacks core EGL 1.4 functions");
  }
  return api;
}

// What the client extensions (asked of EGL_NO_DISPLAY, before any display exists) offer.
struct ClientPlatforms {
  bool surfaceless = false;  // EGL_MESA_platform_surfaceless
  bool devices = false;      // EGL device enumeration, platform and query
};

// Checks the client extensions a windowless context needs and loads the extension entry points.
Result<ClientPlatforms> load_client_extensions(EglApi& api, const std::string& file) {
  const char* client = api.query_string(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_base")) {
    return fail("", "", "egl: " + file + " has no EGL_EXT_platform_base, so no display without a window system");
  }
  if (!has_extension(client, "EGL_KHR_client_get_all_proc_addresses")) {
    return fail("", "",
                "egl: " + file +
                    " has no EGL_KHR_client_get_all_proc_addresses, so eglGetProcAddress "
                    "cannot load core OpenGL");
  }
  api.get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(api.get_proc_address("eglGetPlatformDisplayEXT"));
  ClientPlatforms platforms;
  platforms.surfaceless = has_extension(client, "EGL_MESA_platform_surfaceless");
  platforms.devices = has_extension(client, "EGL_EXT_device_enumeration") &&
                      has_extension(client, "EGL_EXT_platform_device") && has_extension(client, "EGL_EXT_device_query");
  if (platforms.devices) {
    api.query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(api.get_proc_address("eglQueryDevicesEXT"));
    api.query_device_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(api.get_proc_address("eglQueryDeviceStringEXT"));
  }
  if (api.get_platform_display == nullptr) {
    return fail("", "", "egl: " + file + " lists EGL_EXT_platform_base but has no eglGetPlatformDisplayEXT");
  }
  return platforms;
}

// The EGL devices, split into GPUs and software rasterizers (Mesa marks llvmpipe
// EGL_MESA_device_software).
struct DeviceCandidates {
  std::vector<Candidate> gpus, software;
};

DeviceCandidates enumerate_devices(const EglApi& api, bool devices) {
  DeviceCandidates out;
  if (!devices || api.query_devices == nullptr || api.query_device_string == nullptr) return out;
  std::array<EGLDeviceEXT, kMaxDevices> list{};
  EGLint count = 0;
  if (api.query_devices(kMaxDevices, list.data(), &count) != EGL_TRUE) return out;
  for (EGLint i = 0; i < count; ++i) {
    const char* ext = api.query_device_string(list[i], EGL_EXTENSIONS);
    const bool is_software = has_extension(ext, "EGL_MESA_device_software");
    const std::string label =
        std::string("EGL_EXT_platform_device ") + std::to_string(i) + (is_software ? " (software)" : "");
    (is_software ? out.software : out.gpus).push_back({EGL_PLATFORM_DEVICE_EXT, list[i], label});
  }
  return out;
}

// The displays to try, in order, for the platform the options ask for.
Result<std::vector<Candidate>> choose_candidates(EglPlatform platform, const ClientPlatforms& client,
                                                 const DeviceCandidates& found, const std::string& file) {
  std::vector<Candidate> candidates;
  const Candidate surfaceless_candidate{EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                        "EGL_MESA_platform_surfaceless"};
  switch (platform) {
    case EglPlatform::Auto:
      candidates = found.gpus;
      if (client.surfaceless) candidates.push_back(surfaceless_candidate);
      candidates.insert(candidates.end(), found.software.begin(), found.software.end());
      break;
    case EglPlatform::Device:
      candidates = found.gpus;
      candidates.insert(candidates.end(), found.software.begin(), found.software.end());
      if (candidates.empty()) {
        return fail(
            "", "",
            "egl: no EGL device (" + file +
                (client.devices ? " enumerates none)" : " lacks EGL_EXT_device_enumeration/EGL_EXT_platform_device)"));
      }
      break;
    case EglPlatform::Surfaceless:
      if (!client.surfaceless) return fail("", "", "egl: " + file + " has no EGL_MESA_platform_surfaceless");
      candidates.push_back(surfaceless_candidate);
      break;
  }
  if (candidates.empty()) {
    return fail("", "", "egl: " + file + " offers neither EGL devices nor EGL_MESA_platform_surfaceless");
  }
  return candidates;
}

}  // namespace

Result<std::unique_ptr<GlContext>> create_egl_context(const OffscreenContextOptions& options) {
  const std::string file = options.egl_library.empty() ? kDefaultLibrary : options.egl_library;
  Result<SharedLibrary> library = SharedLibrary::open(file);
  if (!library) return fail("", "", "egl: " + library.error().message() + " (Debian package libegl1)");
  Result<EglApi> api = load_core_api(*library, file);
  if (!api) return fail(api.error());
  Result<ClientPlatforms> client = load_client_extensions(*api, file);
  if (!client) return fail(client.error());
  Result<std::vector<Candidate>> candidates =
      choose_candidates(options.egl_platform, *client, enumerate_devices(*api, client->devices), file);
  if (!candidates) return fail(candidates.error());

  std::string reasons;
  for (const Candidate& c : *candidates) {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string how, why;
    EGLContext raw = create_on(*api, c, &display, &how, &why);
    if (raw == EGL_NO_CONTEXT) {
      reasons += (reasons.empty() ? "" : "; ") + why;
      continue;
    }
    // Each context holds its own reference to the library (dlopen counts them).
    Result<SharedLibrary> reference = SharedLibrary::open(file);
    if (!reference) {
      api->destroy_context(display, raw);
      return fail("", "", "egl: " + reference.error().message());
    }
    auto context = std::make_unique<EglContext>(std::move(*reference), *api, display, raw, how);
    Status loaded = context->init();
    if (loaded) return context;
    reasons += (reasons.empty() ? "" : "; ") + c.label + ": " + loaded.error().message();
  }
  return fail("", "", "egl: no OpenGL context: " + reasons);
}

}  // namespace flythrough
