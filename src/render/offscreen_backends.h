// The offscreen backends behind create_offscreen_context (gl_context.h); internal to src/render.
// Each opens its library, creates a 3.3+ core context, makes it current and loads its functions.
#pragma once

#include "render/gl_context.h"

#include <memory>

namespace flythrough {

// OSMesa (Mesa's llvmpipe, no window system): OSMesaCreateContextAttribs, core profile.
Result<std::unique_ptr<GlContext>> create_osmesa_context(const OffscreenContextOptions& options);
// EGL without a display: a device (EGL_EXT_platform_device) or EGL_MESA_platform_surfaceless, no
// surface (EGL_KHR_surfaceless_context).
Result<std::unique_ptr<GlContext>> create_egl_context(const OffscreenContextOptions& options);

}  // namespace flythrough
