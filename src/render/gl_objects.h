// Owning handles for GL objects (buffers, vertex arrays, textures, samplers, framebuffers,
// renderbuffers, programs) and shader compile/link with the driver's log in the error. Each handle remembers its
// GlContext; create and destroy it while that context is alive (its destructor makes it current).
//
//   flythrough::GlBuffer vbo(ctx);                     // glGenBuffers
//   ctx.gl().BindBuffer(GL_ARRAY_BUFFER, vbo.id());
//   const flythrough::ShaderStage stages[] = {{GL_VERTEX_SHADER, vs_text}, {GL_FRAGMENT_SHADER, fs_text}};
//   auto program = flythrough::build_program(ctx, "pbr", stages);
//   if (!program) { std::cerr << "flythrough: " << program.error().message() << "\n"; return 1; }
//   ctx.gl().UseProgram(program->id());
//   ctx.gl().Uniform1i(program->uniform_location("base_color"), 0);
#pragma once

#include "base/error.h"
#include "render/gl_context.h"

#include <glad/gl.h>

#include <span>
#include <string>
#include <string_view>

namespace flythrough {

enum class GlObjectType { Buffer, VertexArray, Texture, Sampler, Framebuffer, Renderbuffer };

// One GL object name of `type`, deleted with the handle. Movable, not copyable; a default-made or
// moved-from handle holds name 0 and deletes nothing.
template <GlObjectType type>
class GlObject {
 public:
  GlObject() = default;
  // glGen* on `context`, which is made current first.
  explicit GlObject(GlContext& context);
  GlObject(GlObject&& other) noexcept;
  GlObject& operator=(GlObject&& other) noexcept;
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  ~GlObject();

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  GlContext* context() const { return context_; }

 private:
  void reset();

  GlContext* context_ = nullptr;
  GLuint id_ = 0;
};

using GlBuffer = GlObject<GlObjectType::Buffer>;
using GlVertexArray = GlObject<GlObjectType::VertexArray>;
using GlTexture = GlObject<GlObjectType::Texture>;
using GlSampler = GlObject<GlObjectType::Sampler>;  // glGenSamplers: sampling state apart from a texture
using GlFramebuffer = GlObject<GlObjectType::Framebuffer>;
using GlRenderbuffer = GlObject<GlObjectType::Renderbuffer>;

extern template class GlObject<GlObjectType::Buffer>;
extern template class GlObject<GlObjectType::VertexArray>;
extern template class GlObject<GlObjectType::Texture>;
extern template class GlObject<GlObjectType::Sampler>;
extern template class GlObject<GlObjectType::Framebuffer>;
extern template class GlObject<GlObjectType::Renderbuffer>;

struct ShaderStage {
  GLenum type = GL_VERTEX_SHADER;  // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_GEOMETRY_SHADER
  std::string_view source;         // complete GLSL, starting with its #version line
};

// A linked program object; build_program makes one.
class GlProgram {
 public:
  GlProgram() = default;
  GlProgram(GlProgram&& other) noexcept;
  GlProgram& operator=(GlProgram&& other) noexcept;
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;
  ~GlProgram();

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  // glGetUniformLocation / glGetAttribLocation: -1 when the program has no active such name.
  GLint uniform_location(const char* name) const;
  GLint attrib_location(const char* name) const;

 private:
  friend Result<GlProgram> build_program(GlContext&, std::string_view, std::span<const ShaderStage>);
  GlProgram(GlContext& context, GLuint id) : context_(&context), id_(id) {}
  void reset();

  GlContext* context_ = nullptr;
  GLuint id_ = 0;
};

// Compiles every stage and links them on `context` (made current first). `name` labels errors:
//   program "pbr": fragment shader: compile failed: 0:12(3): error: `colr' undeclared
// The driver's log is kept whole, its lines joined with " | " (join_log_lines) so the message stays
// one line.
Result<GlProgram> build_program(GlContext& context, std::string_view name, std::span<const ShaderStage> stages);

// glGetIntegerv of one value.
GLint gl_get_integer(const GladGLContext& gl, GLenum name);

// Reads and drops up to `max_errors` queued glGetError codes, so a later check sees only its own
// (bounded in case of a lost context, whose queue never empties).
void drain_gl_errors(const GladGLContext& gl, int max_errors);

// The name of a glGetError code ("GL_INVALID_OPERATION"), or "GL error 0x...." for others.
std::string gl_error_name(GLenum code);

}  // namespace flythrough
