#include "fuzz/fuzz_entry.h"

#include "motion/camera_path.h"
#include "pathfile/path_file.h"
#include "scene/animate.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string_view>
#include <variant>
#include <vector>

namespace flythrough::fuzz {
namespace {

constexpr const char* kPathName = "fuzz-input.json";
constexpr const char* kSceneName = "fuzz-input";

bool one_line(const std::string& s) { return s.find_first_of("\r\n") == std::string::npos; }

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

template <int N>
bool finite(const glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    if (!finite(m[c])) return false;
  return true;
}

// Unit length within `tol` (single precision: the loader normalizes in double, then rounds).
bool unit(const glm::vec3& v, float tol) { return finite(v) && std::abs(glm::length(v) - 1.0f) <= tol; }

std::string str(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string str(const dvec3& v) {
  return std::string(1, '(').append(str(v.x)).append(", ").append(str(v.y)).append(", ").append(str(v.z)).append(")");
}

// The first broken invariant of one camera sample, or "".
std::string check_sample(const CameraPath& path, const CameraSample& c, double tol) {
  const double duration = path.duration();
  const double length = path.length();
  const CameraFrame& f = c.frame;
  const dvec3 right = f.right();
  if (!std::isfinite(c.t) || !std::isfinite(c.s) || !std::isfinite(c.param) || !finite(c.position) ||
      !finite(f.forward) || !finite(f.up) || !finite(right) || !std::isfinite(c.fov_deg)) {
    return "non-finite sample: s " + str(c.s) + " param " + str(c.param) + " position " + str(c.position) +
           " forward " + str(f.forward) + " up " + str(f.up) + " fov " + str(c.fov_deg);
  }
  if (c.t < 0 || c.t > duration) return "t " + str(c.t) + " not clamped into [0, " + str(duration) + "]";
  // s and param come from clamped lookups; the slack covers ease(1) rounding to 1 + ulp.
  if (c.s < -tol * length || c.s > length * (1 + tol)) {
    return "s " + str(c.s) + " outside [0, L = " + str(length) + "]";
  }
  if (c.param < 0 || c.param > path.curve().param_end()) {
    return "param " + str(c.param) + " outside [0, " + str(path.curve().param_end()) + "]";
  }
  if (std::abs(glm::length(f.forward) - 1) > tol || std::abs(glm::length(f.up) - 1) > tol ||
      std::abs(glm::dot(f.forward, f.up)) > tol) {
    return "frame not orthonormal: forward " + str(f.forward) + " up " + str(f.up);
  }
  if (!(c.fov_deg > 0 && c.fov_deg < 180)) return "fov " + str(c.fov_deg) + " outside (0, 180)";
  return "";
}

}  // namespace

std::string check_path_spec(const PathSpec& spec, const PathCheckSettings& settings) {
  // The writer promises a text the parser reads back to an equal spec: compare the re-written text.
  const std::string written = write_path_json(spec);
  Result<ParsedPath> again = parse_path(written, "round-trip.json");
  if (const Error* e = again ? nullptr : &again.error()) {
    return "write_path_json output does not parse back: " + e->message();
  }
  if (write_path_json(again->spec) != written) {
    return "write_path_json -> parse_path -> write_path_json changed the text";
  }

  const Result<CameraPath> built = CameraPath::build(spec);
  if (!built) return "CameraPath::build refused a parsed spec: " + built.error().what;
  const CameraPath& path = *built;
  if (!(path.length() > 0) || !std::isfinite(path.length())) return "path length " + str(path.length());
  const double tol = settings.orthonormal_tolerance;
  std::vector<double> times = step_times(path.duration(), std::max(1, settings.samples - 1));
  times.insert(times.begin(), -1.0);
  times.push_back(path.duration() + 1.0);
  double previous_s = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const CameraSample c = path.at(times[k]);
    std::string problem = check_sample(path, c, tol);
    if (!problem.empty()) return "at t = " + str(times[k]) + ": " + problem;
    // Eases and knot times are monotone: the camera never moves backwards along the path.
    if (k > 0 && c.s < previous_s - tol * path.length()) {
      return "at t = " + str(times[k]) + ": s " + str(c.s) + " went back from " + str(previous_s);
    }
    previous_s = c.s;
    const double s = path.s_at_time(times[k]);
    if (!std::isfinite(s)) return "s_at_time(" + str(times[k]) + ") = " + str(s);
  }
  return "";
}

namespace {

template <typename T>
bool index_ok(int i, const std::vector<T>& v) {
  return i >= 0 && static_cast<std::size_t>(i) < v.size();
}

template <typename T>
bool size_ok(const std::vector<T>& attribute, std::size_t n) {
  return attribute.empty() || attribute.size() == n;
}

std::string check_primitive(const Scene& scene, std::size_t k) {
  const Primitive& p = scene.primitives[k];
  const std::string where = "primitives[" + std::to_string(k) + "] '" + p.name + "': ";
  const std::size_t n = p.positions.size();
  if (n == 0) return where + "no positions";
  if (!index_ok(p.material, scene.materials)) return where + "material " + std::to_string(p.material) + " out of range";
  if (!index_ok(p.mesh, scene.meshes)) return where + "mesh " + std::to_string(p.mesh) + " out of range";
  if (p.normals.size() != n || !size_ok(p.tangents, n) || !size_ok(p.texcoords0, n) || !size_ok(p.texcoords1, n) ||
      !size_ok(p.colors0, n)) {
    return where + "attribute array lengths differ from the vertex count " + std::to_string(n);
  }
  if (p.indices.empty() || p.indices.size() % 3 != 0) {
    return where + std::to_string(p.indices.size()) + " indices, not a positive multiple of 3";
  }
  for (std::uint32_t i : p.indices)
    if (i >= n) return where + "index " + std::to_string(i) + " >= vertex count " + std::to_string(n);
  for (const glm::vec3& v : p.positions)
    if (!finite(v)) return where + "non-finite position";
  // Values copied from the file may be anything; what the loader computes itself must be finite.
  if (p.normals_generated)
    for (const glm::vec3& v : p.normals)
      if (!finite(v)) return where + "generated normal is not finite";
  if (p.tangents_generated)
    for (const glm::vec4& v : p.tangents)
      if (!finite(v)) return where + "generated tangent is not finite";
  if (!p.bounds.empty() && (!finite(p.bounds.min) || !finite(p.bounds.max))) return where + "bounds not finite";
  return "";
}

std::string check_slot(const Scene& scene, const TextureSlot& slot, const std::string& where) {
  if (!slot.present()) return "";
  if (!index_ok(slot.texture, scene.textures))
    return where + " texture " + std::to_string(slot.texture) + " out of range";
  if (slot.texcoord != 0 && slot.texcoord != 1) return where + " texcoord " + std::to_string(slot.texcoord);
  return "";
}

std::string check_scene(const Scene& scene) {
  for (std::size_t k = 0; k < scene.primitives.size(); ++k) {
    std::string problem = check_primitive(scene, k);
    if (!problem.empty()) return problem;
  }
  for (std::size_t m = 0; m < scene.meshes.size(); ++m)
    for (int p : scene.meshes[m].primitives)
      if (!index_ok(p, scene.primitives)) return "meshes[" + std::to_string(m) + "] primitive out of range";
  for (std::size_t m = 0; m < scene.materials.size(); ++m) {
    const Material& mat = scene.materials[m];
    const std::string where = "materials[" + std::to_string(m) + "]";
    for (const TextureSlot* slot : {&mat.base_color_texture, &mat.metallic_roughness_texture, &mat.normal_texture,
                                    &mat.occlusion_texture, &mat.emissive_texture}) {
      std::string problem = check_slot(scene, *slot, where);
      if (!problem.empty()) return problem;
    }
  }
  for (std::size_t t = 0; t < scene.textures.size(); ++t)
    if (!index_ok(scene.textures[t].image, scene.images))
      return "textures[" + std::to_string(t) + "] image out of range";
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& im = scene.images[i];
    if (im.width <= 0 || im.height <= 0 || im.rgba8.size() != std::size_t(im.width) * std::size_t(im.height) * 4) {
      return "images[" + std::to_string(i) + "] " + std::to_string(im.width) + "x" + std::to_string(im.height) +
             " with " + std::to_string(im.rgba8.size()) + " bytes";
    }
  }
  for (std::size_t d = 0; d < scene.draws.size(); ++d) {
    const DrawInstance& draw = scene.draws[d];
    if (!index_ok(draw.primitive, scene.primitives)) return "draws[" + std::to_string(d) + "] primitive out of range";
    if (!finite(draw.world)) return "draws[" + std::to_string(d) + "] world matrix not finite";
  }
  // Directions are normalized in double precision and rounded to float: 1e-5 is ~100 float ulps.
  constexpr float kUnitTolerance = 1e-5f;
  for (std::size_t c = 0; c < scene.cameras.size(); ++c) {
    const SceneCamera& cam = scene.cameras[c];
    if (!finite(cam.world) || !finite(cam.position) || !unit(cam.forward, kUnitTolerance) ||
        !unit(cam.up, kUnitTolerance)) {
      return "cameras[" + std::to_string(c) + "] transform not finite or axes not unit";
    }
  }
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    const Light& light = scene.lights[l];
    if (!finite(light.position) || !unit(light.direction, kUnitTolerance)) {
      return "lights[" + std::to_string(l) + "] position not finite or direction not unit";
    }
  }
  if (!scene.bounds.empty() && (!finite(scene.bounds.min) || !finite(scene.bounds.max))) {
    return "scene bounds not finite";
  }
  return "";
}

}  // namespace

Verdict check_path_input(std::span<const std::uint8_t> bytes, const PathCheckSettings& settings) {
  Verdict verdict;
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  try {
    const Result<ParsedPath> result = parse_path(text, kPathName);
    if (const Error* e = result ? nullptr : &result.error()) {
      if (e->file != kPathName || e->where.empty() || e->what.empty() || !one_line(e->message())) {
        verdict.problem = "malformed error: '" + e->message() + "'";
      }
      return verdict;
    }
    verdict.accepted = true;
    const ParsedPath& parsed = *result;
    for (const Warning& warning : parsed.warnings) {
      const std::string w = warning.message();
      if (!one_line(w)) return {true, "warning is not one line: '" + w + "'"};
    }
    verdict.problem = check_path_spec(parsed.spec, settings);
  } catch (const std::exception& e) {
    verdict.problem = std::string("exception: ") + e.what();
  } catch (...) {
    verdict.problem = "exception of unknown type";
  }
  return verdict;
}

SceneLoadOptions fuzz_scene_options() {
  SceneLoadOptions options;
  options.max_bytes = std::size_t(64) << 20;
  options.max_data_uri_bytes = std::size_t(16) << 20;
  options.image_threads = 1;
  return options;
}

namespace {

// The pose at a few times (before, inside and long after the keys): one matrix per node, and the
// sampled weights of every weights channel's node as long as its sampler says.
std::string check_animations(const Scene& scene) {
  if (scene.node_world.size() != scene.nodes.size()) return "node_world has not one matrix per node";
  ScenePose pose;
  for (double t : {-1.0, 0.0, 0.37, 1e6}) {
    evaluate_pose(scene, all_animations(scene), t, pose);
    if (pose.node_world.size() != scene.nodes.size() || pose.node_weights.size() != scene.nodes.size())
      return "evaluate_pose: not one entry per node";
    for (const Animation& a : scene.animations)
      for (const AnimationChannel& c : a.channels) {
        if (c.node < 0 || std::size_t(c.node) >= scene.nodes.size()) return a.name + ": channel node out of range";
        if (!index_ok(c.sampler, a.samplers)) return a.name + ": channel sampler out of range";
      }
  }
  return {};
}

}  // namespace

Verdict check_scene_input(std::span<const std::uint8_t> bytes, const SceneLoadOptions& options) {
  Verdict verdict;
  try {
    std::vector<Warning> warnings;
    const Result<Scene> result = load_scene_from_memory(bytes, {}, kSceneName, options, &warnings);
    for (const Warning& w : warnings) {
      if (!one_line(w.message())) return {bool(result), "warning is not one line: '" + w.message() + "'"};
    }
    if (!result) {
      const Error& e = result.error();
      if (e.file != kSceneName || e.what.empty() || !one_line(e.message())) {
        verdict.problem = "malformed error: '" + e.message() + "'";
      }
      return verdict;
    }
    verdict.accepted = true;
    verdict.problem = check_scene(*result);
    if (verdict.problem.empty()) verdict.problem = check_animations(*result);
    if (verdict.problem.empty() && describe(*result).empty()) verdict.problem = "describe() is empty";
  } catch (const std::exception& e) {
    verdict.problem = std::string("exception: ") + e.what();
  } catch (...) {
    verdict.problem = "exception of unknown type";
  }
  return verdict;
}

HdrReadLimits fuzz_environment_limits() { return {.max_width = 64, .max_file_side = 16384}; }

namespace {

// The first broken invariant of a decoded environment map, or "".
std::string environment_problem(const HdrImage& map, const HdrReadLimits& limits) {
  if (map.width < 1 || map.height < 1 || map.width > limits.max_width || map.height > limits.max_width / 2)
    return "kept map " + std::to_string(map.width) + "x" + std::to_string(map.height) + " outside the cap";
  if (map.rgb.size() != std::size_t(map.width) * std::size_t(map.height) * 3) return "texel count does not match size";
  for (std::size_t i = 0; i < map.rgb.size(); ++i)
    if (!std::isfinite(map.rgb[i]) || map.rgb[i] < 0.0f || map.rgb[i] > kMaxEnvironmentRadiance)
      return "texel value " + str(map.rgb[i]) + " at index " + std::to_string(i);
  return "";
}

}  // namespace

Verdict check_environment_input(std::span<const std::uint8_t> bytes, bool exr, const HdrReadLimits& limits) {
  const std::string name = exr ? "fuzz-input.exr" : "fuzz-input.hdr";
  Verdict verdict;
  std::vector<Warning> warnings;
  Result<HdrImage> map = decode_hdr_image(bytes, name, &warnings, limits);
  for (const Warning& w : warnings)
    if (!one_line(w.message()) || w.file != name)
      return {false, "warning not one line naming the input: " + w.message()};
  if (!map) {
    if (!one_line(map.error().message()) || map.error().file != name)
      verdict.problem = "error not one line naming the input: " + map.error().message();
    return verdict;
  }
  verdict.accepted = true;
  verdict.problem = environment_problem(*map, limits);
  return verdict;
}

}  // namespace flythrough::fuzz
