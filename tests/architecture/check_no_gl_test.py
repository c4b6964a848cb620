#!/usr/bin/env python3
"""The no-GL source check must fail on the violations it exists for (so it is not a test that cannot fail)."""
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import check_no_gl  # noqa: E402


def problems_for(layer: str, text: str) -> list[str]:
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp) / layer
        folder.mkdir()
        (folder / "file.cpp").write_text(text)
        return check_no_gl.check(pathlib.Path(tmp))


class NoGlOutsideRender(unittest.TestCase):
    def test_each_kind_of_gl_use_in_the_viewer_is_caught(self):
        for code in ["int x = GL_COLOR_BUFFER_BIT;\n",
                     "GLuint id = 0;\n",
                     "const GladGLContext* table = nullptr;\n",
                     "window.gl().Clear(0);\n",
                     "window_->gl().Clear(0);\n",
                     "#include <glad/gl.h>\n",
                     "#include <GL/gl.h>\n",
                     "glClear(0);\n",
                     "void f() { glBlitFramebuffer (0, 0); }\n"]:
            self.assertEqual(len(problems_for("viewer", code)), 1, code)

    def test_it_names_the_file_and_line(self):
        [problem] = problems_for("app", "int a;\n\nglFinish();\n")
        self.assertIn("file.cpp:3: a direct gl* call (glFinish", problem)

    def test_render_may_call_gl(self):
        self.assertEqual(problems_for("render", "#include <glad/gl.h>\ngl.Clear(GL_COLOR_BUFFER_BIT);\n"), [])

    def test_glfw_and_prose_are_not_gl(self):
        code = ('#include <GLFW/glfw3.h>\n'
                'glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);\n'
                'glfwGetProcAddress("glClear");  // glTF (a scene) and glClear(0) in a comment\n'
                '/* GL_BLEND and GladGLContext in a block comment */\n'
                'const char* note = "GL_RGB glReadPixels(";\n'
                'const char* glsl = R"(gl_Position = glFoo(1);)";\n'
                'glm::vec3 v = glm::normalize(w);\n')
        self.assertEqual(problems_for("viewer", code), [])

    def test_line_numbers_survive_multiline_comments_and_raw_strings(self):
        [problem] = problems_for("viewer", '/* one\ntwo */\nconst char* s = R"(a\nb)";\nGLenum e;\n')
        self.assertIn("file.cpp:5:", problem)


if __name__ == "__main__":
    unittest.main()
