#include "render/gl_objects.h"

#include <cstdio>
#include <string>
#include <utility>

namespace flythrough {

namespace {

template <GlObjectType type>
GLuint generate(const GladGLContext& gl) {
  GLuint id = 0;
  if constexpr (type == GlObjectType::Buffer) gl.GenBuffers(1, &id);
  if constexpr (type == GlObjectType::VertexArray) gl.GenVertexArrays(1, &id);
  if constexpr (type == GlObjectType::Texture) gl.GenTextures(1, &id);
  if constexpr (type == GlObjectType::Sampler) gl.GenSamplers(1, &id);
  if constexpr (type == GlObjectType::Framebuffer) gl.GenFramebuffers(1, &id);
  if constexpr (type == GlObjectType::Renderbuffer) gl.GenRenderbuffers(1, &id);
  return id;
}

template <GlObjectType type>
void destroy(const GladGLContext& gl, GLuint id) {
  if constexpr (type == GlObjectType::Buffer) gl.DeleteBuffers(1, &id);
  if constexpr (type == GlObjectType::VertexArray) gl.DeleteVertexArrays(1, &id);
  if constexpr (type == GlObjectType::Texture) gl.DeleteTextures(1, &id);
  if constexpr (type == GlObjectType::Sampler) gl.DeleteSamplers(1, &id);
  if constexpr (type == GlObjectType::Framebuffer) gl.DeleteFramebuffers(1, &id);
  if constexpr (type == GlObjectType::Renderbuffer) gl.DeleteRenderbuffers(1, &id);
}

const char* stage_name(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex shader";
    case GL_FRAGMENT_SHADER: return "fragment shader";
    case GL_GEOMETRY_SHADER: return "geometry shader";
    default: return "shader";
  }
}

// A driver log as one line: trailing blanks and NULs dropped, line breaks replaced by " | ".
std::string join_log_lines(std::string log) {
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n' || log.back() == '\r' || log.back() == ' ')) {
    log.pop_back();
  }
  std::string out;
  for (char c : log) {
    if (c == '\r') continue;
    if (c == '\n') {
      out += " | ";
    } else {
      out += c;
    }
  }
  return out.empty() ? "(the driver gave no log)" : out;
}

std::string shader_log(const GladGLContext& gl, GLuint shader) {
  GLint length = 0;
  gl.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetShaderInfoLog(shader, length, nullptr, log.data());
  return join_log_lines(std::move(log));
}

std::string program_log(const GladGLContext& gl, GLuint program) {
  GLint length = 0;
  gl.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) gl.GetProgramInfoLog(program, length, nullptr, log.data());
  return join_log_lines(std::move(log));
}

}  // namespace

template <GlObjectType type>
GlObject<type>::GlObject(GlContext& context) : context_(&context) {
  if (context.make_current()) id_ = generate<type>(context.gl());
}

template <GlObjectType type>
GlObject<type>::GlObject(GlObject&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), id_(std::exchange(other.id_, 0)) {}

template <GlObjectType type>
GlObject<type>& GlObject<type>::operator=(GlObject&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

template <GlObjectType type>
GlObject<type>::~GlObject() {
  reset();
}

template <GlObjectType type>
void GlObject<type>::reset() {
  // Names belong to one context: delete only with it current, else the call would hit another one.
  if (id_ != 0 && context_ != nullptr && context_->make_current()) destroy<type>(context_->gl(), id_);
  id_ = 0;
}

template class GlObject<GlObjectType::Buffer>;
template class GlObject<GlObjectType::VertexArray>;
template class GlObject<GlObjectType::Texture>;
template class GlObject<GlObjectType::Sampler>;
template class GlObject<GlObjectType::Framebuffer>;
template class GlObject<GlObjectType::Renderbuffer>;

GlProgram::GlProgram(GlProgram&& other) noexcept
    : context_(std::exchange(other.context_, nullptr)), id_(std::exchange(other.id_, 0)) {}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
  if (this != &other) {
    reset();
    context_ = std::exchange(other.context_, nullptr);
    id_ = std::exchange(other.id_, 0);
  }
  return *this;
}

GlProgram::~GlProgram() { reset(); }

void GlProgram::reset() {
  if (id_ != 0 && context_ != nullptr && context_->make_current()) context_->gl().DeleteProgram(id_);
  id_ = 0;
}

GLint GlProgram::uniform_location(const char* name) const {
  if (id_ == 0 || !context_->make_current()) return -1;
  return context_->gl().GetUniformLocation(id_, name);
}

GLint GlProgram::attrib_location(const char* name) const {
  if (id_ == 0 || !context_->make_current()) return -1;
  return context_->gl().GetAttribLocation(id_, name);
}

Result<GlProgram> build_program(GlContext& context, std::string_view name, std::span<const ShaderStage> stages) {
  const std::string label = "program \"" + std::string(name) + "\"";
  if (Status current = context.make_current(); !current) return fail("", "", label + ": " + current.error().message());
  if (stages.empty()) return fail("", "", label + ": no shader stages");
  const GladGLContext& gl = context.gl();

  GlProgram program(context, gl.CreateProgram());
  if (program.id() == 0) return fail("", "", label + ": glCreateProgram failed");
  for (const ShaderStage& stage : stages) {
    const GLuint shader = gl.CreateShader(stage.type);
    if (shader == 0) {
      return fail(
          "", "",
          label + ": " + stage_name(stage.type) + ": glCreateShader failed (" + gl_error_name(gl.GetError()) + ")");
    }
    const GLchar* text = stage.source.data();
    const auto length = static_cast<GLint>(stage.source.size());
    gl.ShaderSource(shader, 1, &text, &length);
    gl.CompileShader(shader);
    GLint compiled = GL_FALSE;
    gl.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
    if (compiled != GL_TRUE) {
      std::string log = shader_log(gl, shader);
      gl.DeleteShader(shader);
      return fail("", "", label + ": " + stage_name(stage.type) + ": compile failed: " + log);
    }
    gl.AttachShader(program.id(), shader);
    gl.DeleteShader(shader);  // flagged; freed with the program
  }
  gl.LinkProgram(program.id());
  GLint linked = GL_FALSE;
  gl.GetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) return fail("", "", label + ": link failed: " + program_log(gl, program.id()));
  return program;
}

GLint gl_get_integer(const GladGLContext& gl, GLenum name) {
  GLint value = 0;
  gl.GetIntegerv(name, &value);
  return value;
}

void drain_gl_errors(const GladGLContext& gl, int max_errors) {
  for (int i = 0; i < max_errors && gl.GetError() != GL_NO_ERROR; ++i) {}
}

std::string gl_error_name(GLenum code) {
  switch (code) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "GL error 0x%04X", static_cast<unsigned>(code));
      return buffer;
    }
  }
}

}  // namespace flythrough
