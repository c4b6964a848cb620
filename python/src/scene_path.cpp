// flythrough._flythrough's Scene and Path (bindings.h): loading as the CLI loads (render_inputs.h,
// path_loading.h, the orbit of orbit_framing.h) and sampling a path into NumPy arrays.
#include "bindings.h"

#include "app/animation_option.h"
#include "app/default_assets.h"
#include "app/orbit_framing.h"
#include "app/path_loading.h"
#include "app/render_inputs.h"

#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cmath>
#include <optional>

namespace flythrough::python {

namespace {

using Times = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

template <class T>
nb::object owned_array(std::vector<T>&& values, std::initializer_list<size_t> shape) {
  auto* heap = new std::vector<T>(std::move(values));
  nb::capsule owner(heap, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  return nb::cast(nb::ndarray<nb::numpy, T>(heap->data(), shape, owner));
}

PyScene load_scene(std::optional<std::string> file, std::optional<std::string> variant,
                   std::vector<std::string> animations, int scene_index, bool allow_outside_links, bool quiet) {
  PyScene out;
  out.file = file.value_or("");
  out.name = out.file.empty() ? kDefaultSceneName : out.file;
  out.variant = variant.value_or("");
  out.animations = std::move(animations);
  out.scene_index = scene_index;
  out.allow_outside_links = allow_outside_links;
  Result<Scene> scene = fail("", "", "");
  {
    nb::gil_scoped_release release;
    scene = load_render_scene(out.file, scene_index, quiet, allow_outside_links, out.variant);
  }
  if (!scene) raise(scene.error(), 2, true);
  // The animation names are checked now, as `render --animation` checks them before drawing.
  if (!out.animations.empty())
    if (auto chosen = choose_animations(*scene, out.name, out.animations, {}); !chosen) raise(chosen.error(), 2);
  out.scene = std::make_shared<const Scene>(std::move(*scene));
  return out;
}

void finish_path(PyPath& out, Result<CameraPath> path, std::optional<double> fps) {
  if (!path) raise(path.error(), 2, true);
  out.fps = fps.value_or(path->fps());
  if (!(out.fps > 0) || !std::isfinite(out.fps))
    raise({"", "fps", "must be a positive number of frames per second, got " + std::to_string(out.fps)}, 2);
  const Result<int> frames = checked_frame_count(*path, out.fps, out.name);
  if (!frames) raise(frames.error(), 2);
  out.frame_count = *frames;
  out.path = std::make_shared<const CameraPath>(std::move(*path));
}

PyPath load_path(std::optional<std::string> file, std::optional<double> fps) {
  PyPath out;
  out.file = file.value_or("");
  out.name = out.file.empty() ? kDefaultPathName : out.file;
  Result<CameraPath> path = fail("", "", "");
  {
    nb::gil_scoped_release release;
    path = out.file.empty() ? load_camera_path_text(default_path_json(), kDefaultPathName) : load_camera_path(out.file);
  }
  finish_path(out, std::move(path), fps);
  return out;
}

// `flythrough render SCENE` without a path: the orbit framed for `aspect` over what plays.
PyPath orbit_of(const PyScene& scene, double aspect, std::optional<double> fps) {
  if (!(aspect > 0) || !std::isfinite(aspect)) raise({"", "aspect", "must be a positive width / height"}, 2);
  auto playing = choose_animations(*scene.scene, scene.name, scene.animations, {});
  if (!playing) raise(playing.error(), 2);
  OrbitSettings settings;
  settings.aspect = aspect;
  PyPath out;
  out.name = "orbit of " + scene.name;
  out.orbit = true;
  finish_path(out, CameraPath::build(orbit_path(orbit_target(*scene.scene, *playing), settings)), fps);
  return out;
}

// The camera at each time: position, forward, up, fov (degrees, vertical) and the OpenGL
// camera-to-world matrix (columns right, up, back, position).
nb::dict sample(const PyPath& path, Times times) {
  const size_t n = times.shape(0);
  std::vector<double> position(n * 3), forward(n * 3), up(n * 3), fov(n), c2w(n * 16, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const CameraSample s = path.path->at(times(i));
    const dvec3 f = glm::normalize(s.frame.forward), r = glm::normalize(glm::cross(f, s.frame.up)),
                u = glm::cross(r, f);
    for (int c = 0; c < 3; ++c) {
      position[i * 3 + c] = s.position[c];
      forward[i * 3 + c] = s.frame.forward[c];
      up[i * 3 + c] = s.frame.up[c];
      double* m = &c2w[i * 16 + size_t(c) * 4];  // row c
      m[0] = r[c], m[1] = u[c], m[2] = -f[c], m[3] = s.position[c];
    }
    c2w[i * 16 + 15] = 1;
    fov[i] = s.fov_deg;
  }
  nb::dict out;
  out["position"] = owned_array(std::move(position), {n, 3});
  out["forward"] = owned_array(std::move(forward), {n, 3});
  out["up"] = owned_array(std::move(up), {n, 3});
  out["fov"] = owned_array(std::move(fov), {n});
  out["c2w"] = owned_array(std::move(c2w), {n, 4, 4});
  return out;
}

}  // namespace

void bind_scene_path(nb::module_& m) {
  nb::class_<PyScene>(m, "_Scene")
      .def(nb::new_(&load_scene), nb::arg("file").none(), nb::arg("variant").none(), nb::arg("animations"),
           nb::arg("scene_index"), nb::arg("allow_outside_links"), nb::arg("quiet"))
      .def_ro("file", &PyScene::file)
      .def_ro("name", &PyScene::name)
      .def_ro("variant", &PyScene::variant)
      .def_ro("animations", &PyScene::animations)
      .def_ro("scene_index", &PyScene::scene_index)
      .def_ro("allow_outside_links", &PyScene::allow_outside_links)
      .def_prop_ro("animation_names",
                   [](const PyScene& s) {
                     std::vector<std::string> names;
                     for (const Animation& a : s.scene->animations) names.push_back(a.name);
                     return names;
                   })
      .def_prop_ro("bounds", [](const PyScene& s) {
        const Aabb& b = s.scene->bounds;
        return std::vector<std::vector<double>>{{b.min.x, b.min.y, b.min.z}, {b.max.x, b.max.y, b.max.z}};
      });
  nb::class_<PyPath>(m, "_Path")
      .def(nb::new_(&load_path), nb::arg("file").none(), nb::arg("fps").none())
      .def_static("orbit", &orbit_of, nb::arg("scene"), nb::arg("aspect"), nb::arg("fps").none())
      .def_ro("file", &PyPath::file)
      .def_ro("name", &PyPath::name)
      .def_ro("fps", &PyPath::fps)
      .def_ro("frame_count", &PyPath::frame_count)
      .def_ro("is_orbit", &PyPath::orbit)
      .def_prop_ro("duration", [](const PyPath& p) { return p.path->duration(); })
      .def_prop_ro("closed", [](const PyPath& p) { return p.path->closed(); })
      .def("sample", &sample, nb::arg("times"));
}

}  // namespace flythrough::python
