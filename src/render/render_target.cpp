#include "render/render_target.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace flythrough {

namespace {

constexpr int kDefaultReadbackSlots = 2;  // one frame in flight while the next is drawn
constexpr int kMaxReadbackSlots = 8;
constexpr int kMaxErrorsDrained = 32;  // glGetError queues are short; bounded in case of a lost context

std::string framebuffer_status_name(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default: return gl_error_name(status);
  }
}

}  // namespace

RenderTarget::RenderTarget(GlContext& context, const RenderTargetDesc& desc, int slots)
    : context_(&context), width_(desc.width), height_(desc.height), depth_(desc.depth) {
  slots_.resize(static_cast<std::size_t>(slots));
}

namespace {

// The sample count to allocate: 0 and 1 both mean no MSAA.
int requested_samples(const RenderTargetDesc& desc) { return desc.samples <= 1 ? 1 : desc.samples; }
int requested_slots(const RenderTargetDesc& desc) {
  return desc.readback_slots == 0 ? kDefaultReadbackSlots : desc.readback_slots;
}

// `desc` against the current context's size, sample and slot limits.
Status check_limits(const GladGLContext& gl, const RenderTargetDesc& desc) {
  const GLint max_renderbuffer = gl_get_integer(gl, GL_MAX_RENDERBUFFER_SIZE);
  const GLint max_texture = gl_get_integer(gl, GL_MAX_TEXTURE_SIZE);
  GLint max_viewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  const GLint max_width = std::min({max_renderbuffer, max_texture, max_viewport[0]});
  const GLint max_height = std::min({max_renderbuffer, max_texture, max_viewport[1]});
  const GLint max_samples = gl_get_integer(gl, GL_MAX_SAMPLES);

  if (desc.width < 1 || desc.width > max_width) {
    return fail("", "",
                "render target: width " + std::to_string(desc.width) + " is outside 1.." + std::to_string(max_width) +
                    " (this context's limit)");
  }
  if (desc.height < 1 || desc.height > max_height) {
    return fail("", "",
                "render target: height " + std::to_string(desc.height) + " is outside 1.." +
                    std::to_string(max_height) + " (this context's limit)");
  }
  if (desc.samples < 0 || requested_samples(desc) > max_samples) {
    return fail("", "",
                "render target: samples " + std::to_string(desc.samples) + " is outside 0.." +
                    std::to_string(max_samples) + " (this context's GL_MAX_SAMPLES)");
  }
  const int slots = requested_slots(desc);
  if (slots < 1 || slots > kMaxReadbackSlots) {
    return fail("", "",
                "render target: readback_slots " + std::to_string(desc.readback_slots) + " is outside 1.." +
                    std::to_string(kMaxReadbackSlots) + " (0 means " + std::to_string(kDefaultReadbackSlots) + ")");
  }
  return {};
}

}  // namespace

Result<RenderTarget> RenderTarget::create(GlContext& context, const RenderTargetDesc& desc) {
  if (Status current = context.make_current(); !current)
    return fail("", "", "render target: " + current.error().message());
  const GladGLContext& gl = context.gl();
  drain_gl_errors(gl, kMaxErrorsDrained);  // so the check below sees only this function's errors
  if (Status limits = check_limits(gl, desc); !limits) return fail(limits.error());

  const int samples = requested_samples(desc);
  RenderTarget t(context, desc, requested_slots(desc));
  t.create_color_and_depth(samples);
  if (Status complete = t.check_complete(); !complete) return fail(complete.error());
  t.create_readback_buffers();

  const GLenum gl_error = gl.GetError();
  if (gl_error != GL_NO_ERROR) {
    return fail("", "",
                "render target: " + std::to_string(t.width_) + "x" + std::to_string(t.height_) + " with " +
                    std::to_string(samples) + " samples failed: " + gl_error_name(gl_error));
  }
  gl.BindFramebuffer(GL_FRAMEBUFFER, t.framebuffer());
  return t;
}

void RenderTarget::create_color_and_depth(int samples) {
  GlContext& context = *context_;
  const GladGLContext& gl = context.gl();
  const GLenum depth_format = depth_ == DepthFormat::Depth32F ? GL_DEPTH_COMPONENT32F : GL_DEPTH_COMPONENT24;

  color_texture_ = GlTexture(context);
  gl.BindTexture(GL_TEXTURE_2D, color_texture_.id());
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width_, height_, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  // One level, no mipmaps: the texture is complete only with a non-mipmap minification filter.
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.BindTexture(GL_TEXTURE_2D, 0);

  resolved_fbo_ = GlFramebuffer(context);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolved_fbo_.id());
  gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_texture_.id(), 0);

  depth_rb_ = GlRenderbuffer(context);
  if (samples > 1) {
    msaa_color_ = GlRenderbuffer(context);
    gl.BindRenderbuffer(GL_RENDERBUFFER, msaa_color_.id());
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width_, height_);
    GLint actual = 0;
    gl.GetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &actual);
    samples_ = std::max(actual, 1);
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_rb_.id());
    gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, depth_format, width_, height_);
    msaa_fbo_ = GlFramebuffer(context);
    gl.BindFramebuffer(GL_FRAMEBUFFER, msaa_fbo_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msaa_color_.id());
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_.id());
  } else {
    gl.BindRenderbuffer(GL_RENDERBUFFER, depth_rb_.id());
    gl.RenderbufferStorage(GL_RENDERBUFFER, depth_format, width_, height_);
    gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_.id());
  }
  gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
}

Status RenderTarget::check_complete() const {
  const GladGLContext& gl = context_->gl();
  for (GLuint fbo : {msaa_fbo_.id(), resolved_fbo_.id()}) {
    if (fbo == 0) continue;
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    const GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
      gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
      const char* which = fbo == msaa_fbo_.id() ? "multisampled" : "resolved";
      return fail("", "",
                  "render target: " + std::string(which) + " framebuffer " + std::to_string(width_) + "x" +
                      std::to_string(height_) + " is incomplete: " + framebuffer_status_name(status));
    }
  }
  return {};
}

void RenderTarget::create_readback_buffers() {
  const GladGLContext& gl = context_->gl();
  for (Slot& slot : slots_) {
    slot.pbo = GlBuffer(*context_);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.pbo.id());
    gl.BufferData(GL_PIXEL_PACK_BUFFER, static_cast<GLsizeiptr>(frame_bytes()), nullptr, GL_STREAM_READ);
  }
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
}

RenderTarget::RenderTarget(RenderTarget&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)),
      width_(other.width_),
      height_(other.height_),
      samples_(other.samples_),
      depth_(other.depth_),
      msaa_fbo_(std::move(other.msaa_fbo_)),
      msaa_color_(std::move(other.msaa_color_)),
      depth_rb_(std::move(other.depth_rb_)),
      resolved_fbo_(std::move(other.resolved_fbo_)),
      color_texture_(std::move(other.color_texture_)),
      slots_(std::move(other.slots_)),
      first_pending_(std::exchange(other.first_pending_, 0)),
      pending_(std::exchange(other.pending_, 0)) {
  other.slots_.clear();
}

RenderTarget& RenderTarget::operator=(RenderTarget&& other) noexcept {
  if (this != &other) {
    delete_fences();
    context_ = std::exchange(other.context_, nullptr);
    width_ = other.width_;
    height_ = other.height_;
    samples_ = other.samples_;
    depth_ = other.depth_;
    msaa_fbo_ = std::move(other.msaa_fbo_);
    msaa_color_ = std::move(other.msaa_color_);
    depth_rb_ = std::move(other.depth_rb_);
    resolved_fbo_ = std::move(other.resolved_fbo_);
    color_texture_ = std::move(other.color_texture_);
    slots_ = std::move(other.slots_);
    other.slots_.clear();
    first_pending_ = std::exchange(other.first_pending_, 0);
    pending_ = std::exchange(other.pending_, 0);
  }
  return *this;
}

RenderTarget::~RenderTarget() { delete_fences(); }

void RenderTarget::delete_fences() {
  if (context_ == nullptr) return;
  const bool current = context_->make_current().has_value();
  for (Slot& slot : slots_) {
    if (slot.fence != nullptr && current) context_->gl().DeleteSync(slot.fence);
    slot.fence = nullptr;
  }
  pending_ = 0;
}

GLuint RenderTarget::framebuffer() const { return msaa_fbo_ ? msaa_fbo_.id() : resolved_fbo_.id(); }

void RenderTarget::bind() {
  if (!context_->make_current()) return;
  const GladGLContext& gl = context_->gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer());
  gl.Viewport(0, 0, width_, height_);
}

void RenderTarget::resolve() {
  if (!context_->make_current()) return;
  if (!msaa_fbo_) return;
  const GladGLContext& gl = context_->gl();
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, msaa_fbo_.id());
  gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_fbo_.id());
  gl.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer());
}

bool RenderTarget::start_readback() {
  if (pending_ == readback_slots() || !context_->make_current()) return false;
  resolve();
  const GladGLContext& gl = context_->gl();
  Slot& slot = slots_[static_cast<std::size_t>((first_pending_ + pending_) % readback_slots())];
  gl.BindFramebuffer(GL_READ_FRAMEBUFFER, resolved_fbo_.id());
  gl.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.pbo.id());
  // Default pack state (alignment 4) packs RGBA8 rows tightly: a row is 4 * width bytes.
  gl.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  slot.fence = gl.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  gl.Flush();  // submit now, so the copy runs while the caller draws the next frame
  gl.BindFramebuffer(GL_FRAMEBUFFER, framebuffer());
  ++pending_;
  return true;
}

bool RenderTarget::readback_ready() const {
  if (pending_ == 0 || !context_->make_current()) return false;
  const Slot& slot = slots_[static_cast<std::size_t>(first_pending_)];
  if (slot.fence == nullptr) return true;  // FenceSync failed; mapping will wait instead
  const GLenum r = context_->gl().ClientWaitSync(slot.fence, 0, 0);
  return r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED;
}

bool RenderTarget::finish_readback(std::span<std::uint8_t> rgba) {
  if (pending_ == 0 || rgba.size() != frame_bytes() || !context_->make_current()) return false;
  const GladGLContext& gl = context_->gl();
  Slot& slot = slots_[static_cast<std::size_t>(first_pending_)];
  first_pending_ = (first_pending_ + 1) % readback_slots();
  --pending_;
  if (slot.fence != nullptr) {
    gl.DeleteSync(slot.fence);  // mapping waits for the copy itself
    slot.fence = nullptr;
  }
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, slot.pbo.id());
  const void* mapped =
      gl.MapBufferRange(GL_PIXEL_PACK_BUFFER, 0, static_cast<GLsizeiptr>(frame_bytes()), GL_MAP_READ_BIT);
  bool ok = mapped != nullptr;
  if (ok) {
    // GL rows run bottom-up; ours top-down.
    const std::size_t row = static_cast<std::size_t>(width_) * 4;
    const auto* src = static_cast<const std::uint8_t*>(mapped);
    for (int y = 0; y < height_; ++y) {
      std::memcpy(rgba.data() + static_cast<std::size_t>(height_ - 1 - y) * row,
                  src + static_cast<std::size_t>(y) * row, row);
    }
    ok = gl.UnmapBuffer(GL_PIXEL_PACK_BUFFER) == GL_TRUE;  // false: contents were lost while mapped
  }
  gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  return ok;
}

Result<std::vector<std::uint8_t>> RenderTarget::read_rgba8() {
  if (pending_ != 0) {
    return fail(
        "", "",
        "render target: read_rgba8 with " + std::to_string(pending_) + " readbacks pending (finish them first)");
  }
  if (Status current = context_->make_current(); !current)
    return fail("", "", "render target: " + current.error().message());
  if (!start_readback()) return fail("", "", "render target: cannot start a readback");
  std::vector<std::uint8_t> rgba(frame_bytes());
  if (!finish_readback(rgba)) {
    return fail("", "",
                "render target: mapping the pixel-pack buffer failed: " + gl_error_name(context_->gl().GetError()));
  }
  return rgba;
}

}  // namespace flythrough
