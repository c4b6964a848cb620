// Shader compile/link errors carry the program name, the stage and the driver's log on one line;
// GL object handles own their names.
#include "render/gl_objects.h"
#include "osmesa_fixture.h"

#include <gtest/gtest.h>

#include <memory>
#include <string>

namespace flythrough {
namespace {

constexpr const char* kVertex = R"(#version 330 core
layout(location = 0) in vec2 position;
void main() { gl_Position = vec4(position, 0.0, 1.0); }
)";

using ProgramTest = test::OsmesaContextTest;

TEST_F(ProgramTest, BuildsAndFindsUniforms) {
  const char* fragment = R"(#version 330 core
uniform vec4 tint;
out vec4 color;
void main() { color = tint; }
)";
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, fragment}};
  auto program = build_program(*context_, "tint", stages);
  ASSERT_TRUE(program) << program.error().message();
  EXPECT_NE(program->id(), 0u);
  EXPECT_GE(program->uniform_location("tint"), 0);
  EXPECT_EQ(program->uniform_location("no_such_uniform"), -1);
  EXPECT_EQ(program->attrib_location("position"), 0);
}

TEST_F(ProgramTest, CompileErrorNamesProgramStageAndLog) {
  const char* fragment = R"(#version 330 core
out vec4 color;
void main() {
  color = colr;
}
)";
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, kVertex}, {GL_FRAGMENT_SHADER, fragment}};
  auto program = build_program(*context_, "broken", stages);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message().rfind("program \"broken\": fragment shader: compile failed: ", 0), 0u)
      << program.error().message();
  EXPECT_NE(program.error().message().find("colr"), std::string::npos)
      << "the driver's log names the culprit: " << program.error().message();
  // Mesa writes "0:4(10): error: ..." (source string 0, line 4, column 10).
  EXPECT_NE(program.error().message().find(":4("), std::string::npos)
      << "and its line (4): " << program.error().message();
  EXPECT_EQ(program.error().message().find('\n'), std::string::npos) << "one line: " << program.error().message();
}

TEST_F(ProgramTest, LinkErrorIsReported) {
  // Compiles alone, but a vertex stage without main() cannot link.
  const char* vertex = R"(#version 330 core
void helper() {}
)";
  const char* fragment = R"(#version 330 core
out vec4 color;
void main() { color = vec4(1.0); }
)";
  const ShaderStage stages[] = {{GL_VERTEX_SHADER, vertex}, {GL_FRAGMENT_SHADER, fragment}};
  auto program = build_program(*context_, "no-main", stages);
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message().rfind("program \"no-main\": link failed: ", 0), 0u) << program.error().message();
  EXPECT_EQ(program.error().message().find('\n'), std::string::npos) << program.error().message();
}

TEST_F(ProgramTest, NoStagesIsAnError) {
  auto program = build_program(*context_, "empty", {});
  ASSERT_FALSE(program);
  EXPECT_EQ(program.error().message(), "program \"empty\": no shader stages");
}

TEST_F(ProgramTest, ObjectHandlesOwnTheirNames) {
  GlBuffer empty;
  EXPECT_FALSE(empty);
  GlBuffer buffer(*context_);
  ASSERT_TRUE(buffer);
  const GLuint id = buffer.id();
  EXPECT_TRUE(context_->gl().IsBuffer(id) == GL_FALSE) << "a generated name is no buffer until bound";
  context_->gl().BindBuffer(GL_ARRAY_BUFFER, id);
  context_->gl().BindBuffer(GL_ARRAY_BUFFER, 0);
  EXPECT_TRUE(context_->gl().IsBuffer(id) == GL_TRUE);
  GlBuffer moved = std::move(buffer);
  EXPECT_FALSE(buffer);
  EXPECT_EQ(moved.id(), id);
  moved = GlBuffer();
  EXPECT_TRUE(context_->gl().IsBuffer(id) == GL_FALSE) << "deleted with its handle";

  GlTexture texture(*context_);
  GlVertexArray vao(*context_);
  GlFramebuffer fbo(*context_);
  GlRenderbuffer rbo(*context_);
  EXPECT_TRUE(texture && vao && fbo && rbo);
}

}  // namespace
}  // namespace flythrough
