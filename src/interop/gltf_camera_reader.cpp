#include "interop/gltf_camera_reader.h"

#include "base/read_failure.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <numbers>
#include <optional>
#include <set>

namespace flythrough {
namespace {

using Json = GltfJson;

using read_detail::fail_at;
using read_detail::Failure;

// One sampler's keys: times and `components` values per key (CUBICSPLINE: in-tangent, value, out-tangent).
struct Sampler {
  std::vector<float> input, output;
  int components = 0;
  std::string interpolation = "LINEAR";
};

struct Channels {
  std::optional<Sampler> translation, rotation, scale, yfov;
};

class Reader {
 public:
  explicit Reader(const GltfFile& file) : file_(file), doc_(file.doc) {}

  CameraTrack read(const std::string& selector) {
    const int node = pick_node(selector);
    const Json& n = at(doc_, "nodes", node);
    const int camera = n["camera"].get<int>();
    const Json& cam = at(doc_, "cameras", camera);
    if (cam.value("type", "") != "perspective" || !cam.contains("perspective"))
      fail_at("/cameras/" + std::to_string(camera),
              "only perspective cameras become paths (this one is " + cam.value("type", "untyped") + ")");
    const double yfov = number(cam["perspective"], "yfov", "/cameras/" + std::to_string(camera) + "/perspective/yfov");
    const glm::dmat4 parent = parent_matrix(node);
    const Channels channels = node_channels(node, camera);
    std::set<float> times;
    for (const auto* s : {&channels.translation, &channels.rotation, &channels.scale, &channels.yfov})
      if (*s) times.insert((*s)->input.begin(), (*s)->input.end());
    if (times.empty()) times.insert(0.0f);
    CameraTrack track;
    for (const float t : times) track.keys.push_back(key_at(t, n, parent, channels, yfov));
    return track;
  }

 private:
  static const Json& at(const Json& doc, const char* array, int index) {
    const std::string where = std::string("/") + array + "/" + std::to_string(index);
    if (!doc.contains(array) || !doc[array].is_array() || index < 0 || size_t(index) >= doc[array].size())
      fail_at(where, "does not exist");
    const Json& value = doc[array][size_t(index)];
    if (!value.is_object()) fail_at(where, "expected an object");
    return value;
  }

  static double number(const Json& object, const char* key, const std::string& where) {
    if (!object.contains(key) || !object[key].is_number()) fail_at(where, "expected a number");
    const double v = object[key].get<double>();
    if (!std::isfinite(v)) fail_at(where, "must be finite");
    return v;
  }

  int pick_node(const std::string& selector) const {
    const Json empty = Json::array();
    const Json& nodes = doc_.contains("nodes") && doc_["nodes"].is_array() ? doc_["nodes"] : empty;
    std::vector<int> camera_nodes;
    for (size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].is_object() && nodes[i].contains("camera") && nodes[i]["camera"].is_number_integer())
        camera_nodes.push_back(int(i));
    if (camera_nodes.empty()) fail_at("/nodes", "no node holds a camera");
    if (selector.empty()) {
      for (const int node : camera_nodes)
        if (animated(node)) return node;
      return camera_nodes.front();
    }
    int index = -1;
    const auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
    const bool numeric = ec == std::errc() && end == selector.data() + selector.size();
    for (const int node : camera_nodes) {
      const Json& n = nodes[size_t(node)];
      const int camera = n["camera"].get<int>();
      if (numeric && camera == index) return node;
      if (!numeric &&
          (n.value("name", "") == selector ||
           (camera >= 0 && doc_.contains("cameras") && doc_["cameras"].is_array() &&
            size_t(camera) < doc_["cameras"].size() && doc_["cameras"][size_t(camera)].value("name", "") == selector)))
        return node;
    }
    fail_at("--camera " + selector,
            numeric ? "no node holds camera " + selector : "no camera node or camera is named " + quoted(selector));
  }

  bool animated(int node) const {
    if (!doc_.contains("animations") || !doc_["animations"].is_array()) return false;
    for (const Json& animation : doc_["animations"]) {
      if (!animation.is_object() || !animation.contains("channels") || !animation["channels"].is_array()) continue;
      for (const Json& channel : animation["channels"])
        if (channel.is_object() && channel.contains("target") && channel["target"].value("node", -1) == node)
          return true;
    }
    return false;
  }

  static glm::dmat4 local_matrix(const Json& n, const std::string& where) {
    if (n.contains("matrix")) {
      const Json& m = n["matrix"];
      if (!m.is_array() || m.size() != 16) fail_at(where + "/matrix", "expected 16 numbers");
      glm::dmat4 out;
      for (int i = 0; i < 16; ++i) {
        if (!m[size_t(i)].is_number()) fail_at(where + "/matrix", "expected 16 numbers");
        glm::value_ptr(out)[i] = m[size_t(i)].get<double>();  // both column-major
      }
      return out;
    }
    return glm::translate(glm::dmat4(1), vec(n, "translation", 3, {0, 0, 0, 0}, where)) *
           glm::mat4_cast(quat(vec4(n, "rotation", {0, 0, 0, 1}, where))) *
           glm::scale(glm::dmat4(1), dvec3(vec(n, "scale", 3, {1, 1, 1, 0}, where)));
  }

  static glm::dvec4 vec4(const Json& n, const char* key, glm::dvec4 fallback, const std::string& where) {
    if (!n.contains(key)) return fallback;
    const Json& v = n[key];
    if (!v.is_array() || v.size() != 4) fail_at(where + "/" + key, "expected 4 numbers");
    glm::dvec4 out;
    for (int i = 0; i < 4; ++i) {
      if (!v[size_t(i)].is_number()) fail_at(where + "/" + key, "expected numbers");
      out[i] = v[size_t(i)].get<double>();
    }
    return out;
  }

  static dvec3 vec(const Json& n, const char* key, int, glm::dvec4 fallback, const std::string& where) {
    if (!n.contains(key)) return dvec3(fallback);
    const Json& v = n[key];
    if (!v.is_array() || v.size() != 3) fail_at(where + "/" + key, "expected 3 numbers");
    dvec3 out;
    for (int i = 0; i < 3; ++i) {
      if (!v[size_t(i)].is_number()) fail_at(where + "/" + key, "expected numbers");
      out[i] = v[size_t(i)].get<double>();
    }
    return out;
  }

  static dquat quat(const glm::dvec4& xyzw) { return dquat(xyzw.w, xyzw.x, xyzw.y, xyzw.z); }

  glm::dmat4 parent_matrix(int node) const {
    glm::dmat4 m(1);
    std::set<int> seen{node};
    for (int child = node;;) {
      int parent = -1;
      const Json& nodes = doc_["nodes"];
      for (size_t i = 0; i < nodes.size() && parent < 0; ++i) {
        if (!nodes[i].is_object() || !nodes[i].contains("children") || !nodes[i]["children"].is_array()) continue;
        for (const Json& c : nodes[i]["children"])
          if (c.is_number_integer() && c.get<int>() == child) parent = int(i);
      }
      if (parent < 0) return m;
      if (!seen.insert(parent).second) fail_at("/nodes/" + std::to_string(parent), "the node hierarchy has a cycle");
      if (animated(parent))
        fail_at("/nodes/" + std::to_string(parent),
                "a parent of the camera node is animated (only the camera node's own animation is read)");
      m = local_matrix(nodes[size_t(parent)], "/nodes/" + std::to_string(parent)) * m;
      child = parent;
    }
  }

  Channels node_channels(int node, int camera) {
    Channels out;
    if (!doc_.contains("animations") || !doc_["animations"].is_array()) return out;
    const std::string yfov_pointer = "/cameras/" + std::to_string(camera) + "/perspective/yfov";
    for (size_t a = 0; a < doc_["animations"].size(); ++a) {
      const Json& animation = doc_["animations"][a];
      if (!animation.is_object() || !animation.contains("channels") || !animation["channels"].is_array()) continue;
      bool used = false;
      for (const Json& channel : animation["channels"]) {
        if (!channel.is_object() || !channel.contains("target") || !channel["target"].is_object()) continue;
        const Json& target = channel["target"];
        const std::string path = target.value("path", "");
        std::optional<Sampler>* slot = nullptr;
        if (target.value("node", -1) == node) {
          slot = path == "translation" ? &out.translation
                 : path == "rotation"  ? &out.rotation
                 : path == "scale"     ? &out.scale
                                       : nullptr;
        } else if (path == "pointer" && target.contains("extensions") &&
                   target["extensions"].value("KHR_animation_pointer", Json::object()).value("pointer", "") ==
                       yfov_pointer) {
          slot = &out.yfov;
        }
        if (!slot) continue;
        const int components = path == "rotation" ? 4 : path == "pointer" ? 1 : 3;
        *slot = sampler(animation, channel.value("sampler", -1), components, "/animations/" + std::to_string(a));
        used = true;
      }
      if (used) return out;  // the first animation that moves this camera
    }
    return out;
  }

  Sampler sampler(const Json& animation, int index, int components, const std::string& where) {
    const std::string at_s = where + "/samplers/" + std::to_string(index);
    if (!animation.contains("samplers") || !animation["samplers"].is_array() || index < 0 ||
        size_t(index) >= animation["samplers"].size())
      fail_at(at_s, "does not exist");
    const Json& s = animation["samplers"][size_t(index)];
    Sampler out;
    out.components = components;
    out.interpolation = s.value("interpolation", "LINEAR");
    if (out.interpolation != "LINEAR" && out.interpolation != "STEP" && out.interpolation != "CUBICSPLINE")
      fail_at(at_s + "/interpolation", "unknown interpolation " + quoted(out.interpolation));
    out.input = floats(s.value("input", -1), 1);
    out.output = floats(s.value("output", -1), components);
    const size_t per_key = size_t(components) * (out.interpolation == "CUBICSPLINE" ? 3 : 1);
    if (out.input.empty() || out.output.size() != out.input.size() * per_key)
      fail_at(at_s, "input and output key counts differ");
    for (size_t k = 1; k < out.input.size(); ++k)
      if (!(out.input[k] > out.input[k - 1])) fail_at(at_s + "/input", "key times must be strictly increasing");
    return out;
  }

  const std::vector<uint8_t>& buffer(int index) {
    auto it = buffers_.find(index);
    if (it != buffers_.end()) return it->second;
    auto bytes = buffer_bytes(file_, index);
    if (!bytes) fail_at(bytes.error().where, bytes.error().what);
    return buffers_[index] = std::move(*bytes);
  }

  std::vector<float> floats(int index, int components) {
    const std::string where = "/accessors/" + std::to_string(index);
    const Json& a = at(doc_, "accessors", index);
    static const std::map<std::string, int> kTypes{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
    const auto type = kTypes.find(a.value("type", ""));
    if (type == kTypes.end() || type->second != components)
      fail_at(where + "/type", "expected " + std::to_string(components) + " components");
    if (a.value("componentType", 0) != 5126)
      fail_at(where + "/componentType", "only float (5126) animation data is read");
    if (a.contains("sparse")) fail_at(where + "/sparse", "sparse accessors are not read");
    const Json& view = at(doc_, "bufferViews", a.value("bufferView", -1));
    const size_t count = a.value("count", size_t(0)), element = size_t(components) * 4;
    const size_t stride = view.value("byteStride", element);
    const size_t begin = view.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
    const size_t view_end = view.value("byteOffset", size_t(0)) + view.value("byteLength", size_t(0));
    const std::vector<uint8_t>& bytes = buffer(view.value("buffer", -1));
    if (count == 0 || stride < element || begin + stride * (count - 1) + element > std::min(view_end, bytes.size()))
      fail_at(where, "its data runs past its bufferView or buffer");
    std::vector<float> out(count * size_t(components));
    for (size_t k = 0; k < count; ++k)
      std::memcpy(out.data() + k * size_t(components), bytes.data() + begin + k * stride, element);
    for (const float v : out)
      if (!std::isfinite(v)) fail_at(where, "holds a value that is not finite");
    return out;
  }

  // The sampler's value at t (clamped to its keys); rotations slerp, the rest interpolate linearly.
  static std::vector<double> eval(const Sampler& s, float t) {
    const size_t n = s.input.size(), c = size_t(s.components);
    const bool cubic = s.interpolation == "CUBICSPLINE";
    auto value = [&](size_t k, size_t part) {  // part: 0 in-tangent, 1 value, 2 out-tangent (cubic)
      std::vector<double> v(c);
      for (size_t i = 0; i < c; ++i) v[i] = s.output[cubic ? (3 * k + part) * c + i : k * c + i];
      return v;
    };
    if (t <= s.input.front()) return value(0, 1);
    if (t >= s.input.back()) return value(n - 1, 1);
    const size_t k = size_t(std::upper_bound(s.input.begin(), s.input.end(), t) - s.input.begin()) - 1;
    const double dt = double(s.input[k + 1]) - s.input[k], u = (double(t) - s.input[k]) / dt;
    if (s.interpolation == "STEP" || u == 0) return value(k, 1);
    std::vector<double> a = value(k, 1), b = value(k + 1, 1), out(c);
    if (cubic) {
      const std::vector<double> ta = value(k, 2), tb = value(k + 1, 0);
      const double u2 = u * u, u3 = u2 * u;
      for (size_t i = 0; i < c; ++i)
        out[i] = (2 * u3 - 3 * u2 + 1) * a[i] + (u3 - 2 * u2 + u) * dt * ta[i] + (-2 * u3 + 3 * u2) * b[i] +
                 (u3 - u2) * dt * tb[i];
    } else if (c == 4) {
      const dquat q = glm::slerp(dquat(a[3], a[0], a[1], a[2]), dquat(b[3], b[0], b[1], b[2]), u);
      out = {q.x, q.y, q.z, q.w};
    } else {
      for (size_t i = 0; i < c; ++i) out[i] = a[i] + (b[i] - a[i]) * u;
    }
    return out;
  }

  CameraKey key_at(float t, const Json& n, const glm::dmat4& parent, const Channels& ch, double yfov) const {
    dvec3 translation = vec(n, "translation", 3, {0, 0, 0, 0}, "/nodes");
    glm::dvec4 rotation = vec4(n, "rotation", {0, 0, 0, 1}, "/nodes");
    dvec3 scale = vec(n, "scale", 3, {1, 1, 1, 0}, "/nodes");
    if (ch.translation) {
      const auto v = eval(*ch.translation, t);
      translation = {v[0], v[1], v[2]};
    }
    if (ch.rotation) {
      const auto v = eval(*ch.rotation, t);
      rotation = {v[0], v[1], v[2], v[3]};
    }
    if (ch.scale) {
      const auto v = eval(*ch.scale, t);
      scale = {v[0], v[1], v[2]};
    }
    if (ch.yfov) yfov = eval(*ch.yfov, t)[0];
    const glm::dmat4 local = n.contains("matrix") && !ch.translation && !ch.rotation
                                 ? local_matrix(n, "/nodes")
                                 : glm::translate(glm::dmat4(1), translation) *
                                       glm::mat4_cast(glm::normalize(quat(rotation))) *
                                       glm::scale(glm::dmat4(1), scale);
    const glm::dmat4 world = parent * local;
    // Scale and shear aside: the camera turns by the world matrix's normalized columns.
    const dvec3 up = glm::normalize(dvec3(world[1])), back = glm::normalize(dvec3(world[2]));
    CameraKey key;
    key.t = t;
    key.position = dvec3(world[3]);
    key.rotation = rotation_of(CameraFrame{-back, glm::normalize(up - back * glm::dot(up, back))});
    key.fov_deg = yfov * 180 / std::numbers::pi;
    return key;
  }

  const GltfFile& file_;
  const Json& doc_;
  std::map<int, std::vector<uint8_t>> buffers_;
};

}  // namespace

Result<CameraTrack> read_gltf_camera(const GltfFile& file, const std::string& camera) {
  try {
    CameraTrack track = Reader(file).read(camera);
    const double t0 = track.keys.front().t;
    for (CameraKey& key : track.keys) key.t -= t0;  // a path starts at 0
    track.duration = track.keys.back().t;
    track.fps = track.keys.size() > 1
                    ? std::max(1e-3, std::round((track.keys.size() - 1) / track.duration * 1000) / 1000)
                    : kDefaultFps;
    snap_to_frame_grid(track);
    return track;
  } catch (const Failure& f) {
    return fail(file.name, f.where, f.what);
  } catch (const Json::exception& e) {
    return fail(file.name, "", std::string("malformed glTF: ") + e.what());
  }
}

}  // namespace flythrough
