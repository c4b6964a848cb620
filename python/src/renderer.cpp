// flythrough._flythrough's Renderer (bindings.h) over app/frame_capture.h, and the CLI itself
// (ft.render is `flythrough render`). Drawing releases the GIL; each Renderer locks its own mutex,
// so one Renderer used by two threads draws one frame at a time and two Renderers draw at once.
#include "bindings.h"

#include "app/animation_option.h"
#include "app/cli.h"
#include "app/frame_capture.h"
#include "render/frame_view.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstdio>
#include <mutex>
#include <optional>

namespace flythrough::python {

namespace {

struct PyRenderer {
  PyScene scene;
  std::unique_ptr<FrameCapture> capture;
  std::mutex mutex;
};

struct Passes {
  bool color = true, linear = false, geometry = false;
};

// A vector moved onto the heap and owned by the NumPy array that shows it (no copy).
template <class T>
nb::object owned_array(std::vector<T>&& values, std::initializer_list<size_t> shape, bool as_bool = false) {
  auto* heap = new std::vector<T>(std::move(values));
  nb::capsule owner(heap, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  if (as_bool) return nb::cast(nb::ndarray<nb::numpy, bool>(heap->data(), shape, owner));
  return nb::cast(nb::ndarray<nb::numpy, T>(heap->data(), shape, owner));
}

void create(PyRenderer* self, const PyScene& scene, std::vector<std::string> options, std::string backend) {
  new (self) PyRenderer();
  self->scene = scene;
  auto arguments = parse_camera_options(options);
  if (!arguments) raise(arguments.error().error, arguments.error().exit_code);
  tl::expected<std::unique_ptr<FrameCapture>, CaptureError> capture = tl::unexpected(CaptureError{});
  {
    nb::gil_scoped_release release;
    capture = FrameCapture::create(scene.scene, *arguments, backend);
  }
  if (!capture) raise(capture.error().error, capture.error().exit_code);
  self->capture = std::move(*capture);
}

nb::dict frame_dict(CapturedFrame&& f, const FrameCapture& capture, const ViewCamera& camera) {
  const size_t h = size_t(capture.height()), w = size_t(capture.width());
  nb::dict out;
  if (!f.color.pixels.empty()) out["color"] = owned_array(std::move(f.color.pixels), {h, w, size_t(f.color.channels)});
  if (!f.linear.pixels.empty()) out["linear"] = owned_array(std::move(f.linear.pixels), {h, w, 4});
  if (!f.id.empty()) {
    std::vector<std::uint8_t> mask(f.id.size());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = f.id[i] > 0 ? 1 : 0;
    out["mask"] = owned_array(std::move(mask), {h, w}, true);
    out["id"] = owned_array(std::move(f.id), {h, w});
    out["depth"] = owned_array(std::move(f.depth.pixels), {h, w});
    out["normal"] = owned_array(std::move(f.normal.pixels), {h, w, 3});
  }
  out["position"] = std::vector<double>{camera.position.x, camera.position.y, camera.position.z};
  out["forward"] = std::vector<double>{camera.forward.x, camera.forward.y, camera.forward.z};
  out["up"] = std::vector<double>{camera.up.x, camera.up.y, camera.up.z};
  out["fov"] = camera.fov_y_deg;
  return out;
}

// Draws `camera` with the scene posed by `playing` at `time` (unposed when nothing plays).
nb::dict draw(PyRenderer& self, const ViewCamera& camera, const AnimationSelection& playing, double time,
              Passes passes) {
  CapturedFrame frame;
  Status drawn;
  {
    nb::gil_scoped_release release;
    std::lock_guard lock(self.mutex);
    ScenePose pose;
    if (!playing.empty()) evaluate_pose(*self.scene.scene, playing, time, pose);
    drawn = self.capture->draw(
        {camera, playing.empty() ? nullptr : &pose, passes.color, passes.linear, passes.geometry}, frame);
  }
  if (!drawn) raise(drawn.error(), 1);
  return frame_dict(std::move(frame), *self.capture, camera);
}

std::string fps_text(double fps) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", fps);
  return text;
}

// Frame `frame` of `path` (time frame / fps), as `render` draws it: camera, and the animation the
// path file and the scene's animation option choose.
nb::dict render_path(PyRenderer& self, const PyPath& path, int frame, bool color, bool linear, bool geometry) {
  if (frame < 0 || frame >= path.frame_count)
    raise({path.name, "frame",
           std::to_string(frame) + " is not a frame of this path (0.." + std::to_string(path.frame_count - 1) + " at " +
               fps_text(path.fps) + " fps)"},
          2);
  auto playing = animations_for_path(*self.scene.scene, self.scene.name, self.scene.animations,
                                     path.path->spec().animation, path.name);
  if (!playing) raise(playing.error(), 2);
  const double t = frame / path.fps;  // as app/frame_loop: camera and scene share the frame's time
  return draw(self, frame_view(path.path->at(t)), *playing, t, {color, linear, geometry});
}

nb::dict render_camera(PyRenderer& self, std::vector<double> position, std::vector<double> forward,
                       std::vector<double> up, double fov_deg, double time, bool color, bool linear, bool geometry) {
  if (position.size() != 3 || forward.size() != 3 || up.size() != 3)
    raise({"", "pose", "expected three numbers for position, forward and up"}, 2);
  auto playing = choose_animations(*self.scene.scene, self.scene.name, self.scene.animations, {});
  if (!playing) raise(playing.error(), 2);
  const ViewCamera camera{
      {position[0], position[1], position[2]}, {forward[0], forward[1], forward[2]}, {up[0], up[1], up[2]}, fov_deg};
  return draw(self, camera, *playing, time, {color, linear, geometry});
}

int run_cli_released(std::vector<std::string> args) {
  args.insert(args.begin(), "flythrough");
  nb::gil_scoped_release release;
  return run_cli(args);
}

}  // namespace

void bind_renderer(nb::module_& m) {
  nb::class_<PyRenderer>(m, "_Renderer")
      .def("__init__", &create, nb::arg("scene"), nb::arg("options"), nb::arg("backend"))
      .def_prop_ro("width", [](const PyRenderer& r) { return r.capture->width(); })
      .def_prop_ro("height", [](const PyRenderer& r) { return r.capture->height(); })
      .def_prop_ro("samples", [](const PyRenderer& r) { return r.capture->samples(); })
      .def_prop_ro("transparent", [](const PyRenderer& r) { return r.capture->transparent(); })
      .def_prop_ro("device",
                   [](PyRenderer& r) {
                     std::lock_guard lock(r.mutex);
                     return r.capture->renderer_string();
                   })
      .def("render_path", &render_path, nb::arg("path"), nb::arg("frame"), nb::arg("color"), nb::arg("linear"),
           nb::arg("geometry"))
      .def("render_camera", &render_camera, nb::arg("position"), nb::arg("forward"), nb::arg("up"), nb::arg("fov"),
           nb::arg("time"), nb::arg("color"), nb::arg("linear"), nb::arg("geometry"));
  m.def("_run_cli", &run_cli_released, nb::arg("args"),
        "Runs the flythrough command line in this process (GIL released); returns its exit code.");
  m.def("_camera_options_help", &camera_options_help);
}

}  // namespace flythrough::python
