#!/usr/bin/env python3
"""The layer check must fail on the violations it exists for (so it is not a test that cannot fail)."""
import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).parent))
import check_layers  # noqa: E402


def problems_for(layer: str, text: str, name: str = "file.cpp") -> list[str]:
    with tempfile.TemporaryDirectory() as tmp:
        folder = pathlib.Path(tmp) / layer
        folder.mkdir()
        (folder / name).write_text(text)
        return check_layers.check(pathlib.Path(tmp))


class LayerRules(unittest.TestCase):
    def test_motion_includes_only_motion_base_glm_and_std(self):
        self.assertEqual(problems_for("motion", '#include "motion/a.h"\n#include <glm/vec3.hpp>\n#include <vector>\n'), [])
        self.assertEqual(problems_for("motion", '#include "base/error.h"\n'), [])  # the one error shape
        self.assertEqual(len(problems_for("motion", '#include "pathfile/path_file.h"\n')), 1)
        self.assertEqual(len(problems_for("motion", "#include <tl/expected.hpp>\n")), 2)

    def test_libraries_never_reach_app(self):
        for layer in ["base", "motion", "pathfile", "image", "video", "scene", "render", "viewer"]:
            self.assertEqual(len(problems_for(layer, '#include "app/cli.h"\n')), 1, layer)

    def test_render_has_no_window(self):
        self.assertEqual(len(problems_for("render", "#include <GLFW/glfw3.h>\n")), 1)
        self.assertEqual(problems_for("viewer", "#include <GLFW/glfw3.h>\n"), [])

    def test_gl_only_in_render(self):
        self.assertEqual(len(problems_for("scene", "#include <glad/gl.h>\n")), 1)
        self.assertEqual(problems_for("render", "#include <glad/gl.h>\n"), [])

    def test_video_has_no_gl_and_keeps_ffmpeg(self):
        self.assertEqual(problems_for("video", '#include "image/image.h"\n#include <libavcodec/avcodec.h>\n'), [])
        self.assertEqual(len(problems_for("video", '#include "render/render_target.h"\n')), 1)
        self.assertEqual(len(problems_for("video", "#include <GL/gl.h>\n")), 1)
        self.assertEqual(len(problems_for("app", "#include <libavformat/avformat.h>\n")), 1)

    def test_base_does_io_only_in_file_uri(self):
        self.assertEqual(problems_for("base", "#include <filesystem>\n", "file_uri.cpp"), [])
        self.assertEqual(problems_for("base", "#include <cstdio>\n", "error.h"), [])
        self.assertEqual(len(problems_for("base", "#include <fstream>\n", "error.h")), 1)
        self.assertEqual(len(problems_for("base", "#include <filesystem>\n")), 1)
        self.assertEqual(problems_for("scene", "#include <filesystem>\n"), [])

    def test_unknown_layer_and_unprefixed_quotes(self):
        self.assertEqual(len(problems_for("newlayer", "")), 1)
        self.assertEqual(len(problems_for("scene", '#include "helper.h"\n')), 1)

    def test_python_module_is_above_app_and_keeps_nanobind(self):
        with tempfile.TemporaryDirectory() as tmp:
            src, python_src = pathlib.Path(tmp) / "src", pathlib.Path(tmp) / "python" / "src"
            (src / "app").mkdir(parents=True)
            python_src.mkdir(parents=True)
            (src / "app" / "a.cpp").write_text("#include <nanobind/nanobind.h>\n")
            (python_src / "bindings.h").write_text("")
            (python_src / "m.cpp").write_text('#include "bindings.h"\n#include "app/cli.h"\n'
                                              "#include <nanobind/nanobind.h>\n")
            self.assertEqual(len(check_layers.check(src, python_src)), 1)  # only app's nanobind
            (src / "app" / "a.cpp").write_text('#include "python/bindings.h"\n')
            self.assertEqual(len(check_layers.check(src, python_src)), 1)  # nothing includes the module


if __name__ == "__main__":
    unittest.main()
