// RenderTarget: the framebuffer every backend draws into (W x H, RGBA8 color, 24-bit or 32F depth,
// optional MSAA resolved into a single-sample color texture) and the readback of finished frames
// into tightly packed, top-row-first RGBA8 bytes through pixel-pack buffers (PBOs).
//
// Readback can overlap drawing: start_readback() resolves, queues glReadPixels into the next free
// PBO with a fence and returns; finish_readback() maps the oldest pending one and copies it out. With
// the default two slots the offscreen loop draws frame N+1 while frame N's copy completes:
//
//   auto r = flythrough::RenderTarget::create(ctx, {.width = 1280, .height = 720, .samples = 4});
//   if (!r) { std::cerr << "flythrough: " << r.error().message() << "\n"; return 1; }
//   flythrough::RenderTarget target = std::move(*r);
//   std::vector<std::uint8_t> rgba(target.frame_bytes());
//   for (int frame = 0; frame < frames; ++frame) {
//     target.bind();
//     draw(frame);
//     (void)target.start_readback();                        // frame N queued
//     if (target.pending_readbacks() == target.readback_slots()) {
//       if (!target.finish_readback(rgba)) return fail();   // frame N-1 (slots - 1 frames back)
//       write_png(rgba);
//     }
//   }
//   while (target.pending_readbacks() > 0) {
//     if (!target.finish_readback(rgba)) return fail();
//     write_png(rgba);
//   }
//
// Or simply: Result<std::vector<std::uint8_t>> image = target.read_rgba8();
//
// Every member makes the target's context current first. Bindings it leaves: GL_FRAMEBUFFER (draw
// and read) = framebuffer(), GL_PIXEL_PACK_BUFFER = 0, and after create() also GL_RENDERBUFFER = 0
// and GL_TEXTURE_2D = 0 on the active texture unit.
#pragma once

#include "base/error.h"
#include "render/gl_context.h"
#include "render/gl_objects.h"

#include <glad/gl.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace flythrough {

// The frame `render` and `view` draw unless told otherwise (--size, --samples): said once.
inline constexpr int kDefaultFrameWidth = 1280, kDefaultFrameHeight = 720;
inline constexpr int kDefaultSamples = 4;  // 4x MSAA

enum class DepthFormat {
  Depth24,   // GL_DEPTH_COMPONENT24: fixed point, what every driver has
  Depth32F,  // GL_DEPTH_COMPONENT32F: float, for reversed-Z (GL_ARB_clip_control) on large scenes
};

// A zero field means the documented default.
struct RenderTargetDesc {
  int width = 0;    // pixels, >= 1 and at most the context's GL_MAX_RENDERBUFFER_SIZE / texture size
  int height = 0;   // pixels, likewise
  int samples = 0;  // MSAA samples per pixel; 0 or 1: none. At most the context's GL_MAX_SAMPLES
  DepthFormat depth = DepthFormat::Depth24;
  int readback_slots = 0;  // PBOs, i.e. readbacks that may be pending at once; 0: 2; at most 8
};

class RenderTarget {
 public:
  // Validates `desc` against the context's limits and builds the framebuffers; the error names
  // the offending field and the limit, or the GL error / incomplete-framebuffer status.
  static Result<RenderTarget> create(GlContext& context, const RenderTargetDesc& desc);

  RenderTarget(RenderTarget&& other) noexcept;
  RenderTarget& operator=(RenderTarget&& other) noexcept;
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;
  ~RenderTarget();

  int width() const { return width_; }
  int height() const { return height_; }
  // The sample count the driver gave (it may round a request up); 1 without MSAA.
  int samples() const { return samples_; }
  DepthFormat depth() const { return depth_; }
  std::size_t frame_bytes() const { return static_cast<std::size_t>(width_) * height_ * 4; }
  GlContext& context() const { return *context_; }

  // Binds framebuffer() to GL_FRAMEBUFFER and sets the viewport to the whole target.
  void bind();
  // What to draw into: multisampled when samples() > 1, else the resolved one itself.
  GLuint framebuffer() const;
  // Single-sample framebuffer whose color attachment is color_texture().
  GLuint resolved_framebuffer() const { return resolved_fbo_.id(); }
  // The resolved RGBA8 color (e.g. for the viewer to blit); current after resolve().
  GLuint color_texture() const { return color_texture_.id(); }

  // Resolves MSAA into color_texture() (a blit; nothing to do without MSAA).
  void resolve();

  // Resolves and queues a copy of the image into the next free PBO, then returns without waiting.
  // False (and nothing queued) when all readback_slots() are pending: finish one first.
  [[nodiscard]] bool start_readback();
  int pending_readbacks() const { return pending_; }
  int readback_slots() const { return static_cast<int>(slots_.size()); }
  // True if the oldest pending readback has completed, so finish_readback() will not wait.
  bool readback_ready() const;
  // Waits for the oldest pending readback and writes it to `rgba` (exactly frame_bytes() long) as
  // rows top to bottom, 4 bytes R, G, B, A per pixel. False when none is pending, `rgba` has the
  // wrong size (nothing is consumed then), or the driver fails to map the buffer (the slot is freed).
  [[nodiscard]] bool finish_readback(std::span<std::uint8_t> rgba);
  // start_readback + finish_readback of the current image; fails if readbacks are pending.
  Result<std::vector<std::uint8_t>> read_rgba8();

 private:
  struct Slot {
    GlBuffer pbo;
    GLsync fence = nullptr;
  };

  RenderTarget(GlContext& context, const RenderTargetDesc& desc, int slots);
  // The steps of create(), in order: storage and framebuffers, their completeness, the PBOs.
  void create_color_and_depth(int samples);
  Status check_complete() const;
  void create_readback_buffers();
  void delete_fences();

  GlContext* context_ = nullptr;
  int width_ = 0, height_ = 0, samples_ = 1;
  DepthFormat depth_ = DepthFormat::Depth24;
  GlFramebuffer msaa_fbo_;  // 0 without MSAA
  GlRenderbuffer msaa_color_;
  GlRenderbuffer depth_rb_;  // on msaa_fbo_ with MSAA, else on resolved_fbo_
  GlFramebuffer resolved_fbo_;
  GlTexture color_texture_;
  std::vector<Slot> slots_;
  int first_pending_ = 0;  // index into slots_ of the oldest pending readback
  int pending_ = 0;
};

}  // namespace flythrough
