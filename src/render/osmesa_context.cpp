// The OSMesa backend: a core-profile context from libOSMesa.so.8, opened with dlopen.
#include "render/offscreen_backends.h"
#include "render/shared_library.h"

#include <glad/gl.h>
// After glad: glad's header stands in for GL/gl.h, which osmesa.h would otherwise include. Only
// the types and constants are used; the functions come from dlsym, never from linking.
#include <GL/osmesa.h>

#include <array>
#include <cstdint>
#include <string>
#include <utility>

namespace flythrough {

namespace {

constexpr const char* kDefaultLibrary = "libOSMesa.so.8";

struct OsMesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

class OsMesaContext final : public GlContext {
 public:
  OsMesaContext(SharedLibrary library, OsMesaApi api, OSMesaContext context)
      : library_(std::move(library)), api_(api), context_(context) {}

  ~OsMesaContext() override {
    destroy_released([this] { api_.destroy_context(context_); });
  }

  Status init() {
    // OSMESAproc and GLADapiproc are both `void (*)(void)` taking a name: the same signature.
    return load(reinterpret_cast<GLADloadfunc>(api_.get_proc_address));
  }

  std::string_view backend() const override { return "osmesa"; }
  std::string description() const override { return "osmesa (" + library_.file_name() + ", core profile)"; }

 protected:
  Status bind_current() override {
    // The context must be bound to some color buffer; 1x1 is enough since every frame is drawn
    // into a RenderTarget's framebuffer object, exactly as with the other backends.
    if (api_.make_current(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE) return {};
    return fail("", "", "osmesa: OSMesaMakeCurrent failed");
  }
  void unbind_current() override { api_.make_current(nullptr, nullptr, 0, 0, 0); }

 private:
  SharedLibrary library_;
  OsMesaApi api_;
  OSMesaContext context_;
  std::array<std::uint8_t, 4> pixel_{};  // the 1x1 RGBA default framebuffer
};

}  // namespace

Result<std::unique_ptr<GlContext>> create_osmesa_context(const OffscreenContextOptions& options) {
  const std::string file = options.osmesa_library.empty() ? kDefaultLibrary : options.osmesa_library;
  Result<SharedLibrary> library = SharedLibrary::open(file);
  if (!library) return fail("", "", "osmesa: " + library.error().message() + " (Debian package libosmesa6)");

  OsMesaApi api;
  api.create_context_attribs = library->symbol<decltype(api.create_context_attribs)>("OSMesaCreateContextAttribs");
  api.destroy_context = library->symbol<decltype(api.destroy_context)>("OSMesaDestroyContext");
  api.make_current = library->symbol<decltype(api.make_current)>("OSMesaMakeCurrent");
  api.get_proc_address = library->symbol<decltype(api.get_proc_address)>("OSMesaGetProcAddress");
  if (api.create_context_attribs == nullptr || api.destroy_context == nullptr || api.make_current == nullptr ||
      api.get_proc_address == nullptr) {
    return fail("", "",
                "osmesa: " + file +
                    " lacks OSMesaCreateContextAttribs/OSMesaMakeCurrent/OSMesaGetProcAddress "
                    "(need Mesa 12 or newer)");
  }

  // No depth or stencil in the 1x1 default buffer: RenderTarget attachments carry them. Asking for
  // 3.3 core gives the newest core version the driver has (Mesa llvmpipe: 4.5).
  const std::array<int, 13> attribs{OSMESA_FORMAT,
                                    OSMESA_RGBA,
                                    OSMESA_DEPTH_BITS,
                                    0,
                                    OSMESA_STENCIL_BITS,
                                    0,
                                    OSMESA_PROFILE,
                                    OSMESA_CORE_PROFILE,
                                    OSMESA_CONTEXT_MAJOR_VERSION,
                                    kMinGlVersion.major,
                                    OSMESA_CONTEXT_MINOR_VERSION,
                                    kMinGlVersion.minor,
                                    0};
  OSMesaContext raw = api.create_context_attribs(attribs.data(), nullptr);
  if (raw == nullptr) {
    return fail("", "",
                "osmesa: OSMesaCreateContextAttribs refused an OpenGL " + std::to_string(kMinGlVersion.major) + "." +
                    std::to_string(kMinGlVersion.minor) + " core-profile context");
  }
  auto context = std::make_unique<OsMesaContext>(std::move(*library), api, raw);
  if (Status loaded = context->init(); !loaded) {
    const std::string error = loaded.error().message();
    return fail("", "", error.rfind("osmesa:", 0) == 0 ? error : "osmesa: " + error);
  }
  return context;
}

}  // namespace flythrough
