// The C++ side of the Python module (python/, docs/python.md): the extension `flythrough._flythrough`
// that python/flythrough/__init__.py wraps. Scenes and paths load through src/app as the CLI loads
// them; frames come from app/frame_capture.h; errors become Python exceptions carrying the CLI's line.
//
//   NB_MODULE(_flythrough, m) { bind_errors(m); bind_scene_path(m); bind_renderer(m); }
//   raise(error, 2);   // throws nb::python_error: flythrough.InputError("flythrough: FILE: WHERE: WHAT")
#pragma once

#include "base/error.h"
#include "motion/camera_path.h"
#include "scene/animate.h"
#include "scene/scene.h"

#include <nanobind/nanobind.h>

#include <memory>
#include <string>
#include <vector>

namespace flythrough::python {

namespace nb = nanobind;

// A loaded scene and the options it was loaded with (ft.render passes them on to the CLI).
struct PyScene {
  std::shared_ptr<const Scene> scene;
  std::string file;  // "": the embedded default scene
  std::string name;  // what messages call it: the file, or the default scene's name
  std::string variant;
  std::vector<std::string> animations;  // as given (--animation); empty: the path file's choice, else all
  int scene_index = -1;
  bool allow_outside_links = false;
};

// A camera path and its frame grid.
struct PyPath {
  std::shared_ptr<const CameraPath> path;
  std::string file;  // "": the embedded default path or an orbit
  std::string name;  // what messages call it
  double fps = 0;
  int frame_count = 0;
  bool orbit = false;  // made by Path.orbit(scene)
};

// Raises the exception of a CLI error: exit code 1 flythrough.RenderError (a RuntimeError), 2
// flythrough.InputError (a ValueError), or, for a loader's error (`loading`) naming a file that does
// not exist, flythrough.MissingFileError (a FileNotFoundError). The message is the CLI's line,
// "flythrough: " included.
[[noreturn]] void raise(const Error& error, int exit_code, bool loading = false);

void bind_errors(nb::module_& m);
void bind_scene_path(nb::module_& m);
void bind_renderer(nb::module_& m);

}  // namespace flythrough::python
