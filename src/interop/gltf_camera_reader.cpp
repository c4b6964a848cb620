#include "interop/gltf_camera_reader.h"

#include "base/read_failure.h"
#include "pathfile/json_reads.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>

namespace flythrough {
namespace {

using Json = GltfJson;

using json_reads::at_key;
using json_reads::check_object;
using json_reads::child;
using json_reads::count_at;
using json_reads::find;
using json_reads::got;
using json_reads::number_at;
using json_reads::string_at;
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

// Key counts, offsets and lengths in a glTF are at most this (2^53: exact in a double, and far
// past any buffer kMaxGltfFileBytes allows); the bounds checks below are done in uint64 on top.
constexpr std::uint64_t kMaxGltfCount = std::uint64_t{1} << 53;

// An index into a top-level array, as the schema's glTF id: an integer >= 0 (checked, not cast).
int index_at(const Json& value, const std::string& pointer) {
  return int(count_at(value, pointer, std::numeric_limits<int>::max()));
}

// `object[key]` as a glTF id when present, else `fallback` (-1: "none").
int optional_index(const Json& object, const char* key, const std::string& pointer, int fallback = -1) {
  const Json* value = find(object, key);
  return value ? index_at(*value, child(pointer, key)) : fallback;
}

std::string optional_string(const Json& object, const char* key, const std::string& pointer, std::string fallback) {
  const Json* value = find(object, key);
  return value ? string_at(*value, child(pointer, key)) : fallback;
}

std::uint64_t optional_count(const Json& object, const char* key, const std::string& pointer, std::uint64_t fallback) {
  const Json* value = find(object, key);
  return value ? count_at(*value, child(pointer, key), kMaxGltfCount) : fallback;
}

// The elements of doc[key] when it is an array (else none): the reader's lenient walks.
const Json& array_or_empty(const Json& doc, const char* key) {
  static const Json kEmpty = Json::array();
  const Json* value = find(doc, key);
  return value && value->is_array() ? *value : kEmpty;
}

class Reader {
 public:
  explicit Reader(const GltfFile& file) : file_(file), doc_(file.doc) {
    nodes_ = &array_or_empty(doc_, "nodes");
    find_parents_and_animated();
  }

  CameraTrack read(const std::string& selector) {
    const int node = pick_node(selector);
    const std::string node_at = "/nodes/" + std::to_string(node);
    const Json& n = at(doc_, "nodes", node);
    const int camera = index_at(at_key(n, "camera", node_at), node_at + "/camera");
    const std::string camera_at = "/cameras/" + std::to_string(camera);
    const Json& cam = at(doc_, "cameras", camera);
    const std::string type = optional_string(cam, "type", camera_at, "");
    if (type != "perspective" || !find(cam, "perspective"))
      fail_at(camera_at,
              "only perspective cameras become paths (this one is " + (type.empty() ? "untyped" : type) + ")");
    const Json& perspective = at_key(cam, "perspective", camera_at);
    check_object(perspective, camera_at + "/perspective");
    const double yfov =
        number_at(at_key(perspective, "yfov", camera_at + "/perspective"), camera_at + "/perspective/yfov");
    const glm::dmat4 parent = parent_matrix(node);
    const Channels channels = node_channels(node, camera);
    std::set<float> times;
    for (const auto* s : {&channels.translation, &channels.rotation, &channels.scale, &channels.yfov})
      if (*s) times.insert((*s)->input.begin(), (*s)->input.end());
    if (times.empty()) times.insert(0.0f);
    const NodeTransform rest = node_transform(n, node_at);
    CameraTrack track;
    for (const float t : times) track.keys.push_back(key_at(t, rest, parent, channels, yfov));
    return track;
  }

 private:
  // A node's own transform as written: TRS, or the matrix when it has one.
  struct NodeTransform {
    dvec3 translation{0};
    glm::dvec4 rotation{0, 0, 0, 1};
    dvec3 scale{1};
    std::optional<glm::dmat4> matrix;
  };

  static const Json& at(const Json& doc, const char* array, int index) {
    const std::string where = std::string("/") + array + "/" + std::to_string(index);
    const Json* values = find(doc, array);
    if (!values || !values->is_array() || index < 0 || size_t(index) >= values->size())
      fail_at(where, "does not exist");
    const Json& value = (*values)[size_t(index)];
    check_object(value, where);
    return value;
  }

  // Every node's parent (the first that lists it) and the nodes some animation channel targets, found
  // once: the walks below are then linear in the file, not quadratic.
  void find_parents_and_animated() {
    parents_.assign(nodes_->size(), -1);
    for (size_t i = 0; i < nodes_->size(); ++i) {
      const Json& children = array_or_empty((*nodes_)[i], "children");
      for (const Json& c : children) {
        const std::optional<std::uint64_t> child_node = json_reads::as_count(c);
        if (child_node && *child_node < parents_.size() && parents_[size_t(*child_node)] < 0)
          parents_[size_t(*child_node)] = int(i);
      }
    }
    for (const Json& animation : array_or_empty(doc_, "animations")) {
      for (const Json& channel : array_or_empty(animation, "channels")) {
        const Json* target = find(channel, "target");
        const Json* node = target ? find(*target, "node") : nullptr;
        if (const auto index = node ? json_reads::as_count(*node) : std::nullopt) animated_.insert(*index);
      }
    }
  }

  bool animated(int node) const { return animated_.count(std::uint64_t(node)) > 0; }

  // The camera index of nodes[i] when it holds one (else -1), checked.
  int camera_of(size_t i) const {
    const Json& n = (*nodes_)[i];
    return n.is_object() ? optional_index(n, "camera", "/nodes/" + std::to_string(i)) : -1;
  }

  bool named(const Json& object, const std::string& name, const std::string& where) const {
    return object.is_object() && find(object, "name") && optional_string(object, "name", where, "") == name;
  }

  int pick_node(const std::string& selector) const {
    std::vector<int> camera_nodes;
    for (size_t i = 0; i < nodes_->size(); ++i)
      if (camera_of(i) >= 0) camera_nodes.push_back(int(i));
    if (camera_nodes.empty()) fail_at("/nodes", "no node holds a camera");
    if (selector.empty()) {
      for (const int node : camera_nodes)
        if (animated(node)) return node;
      return camera_nodes.front();
    }
    int index = -1;
    const auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), index);
    const bool numeric = ec == std::errc() && end == selector.data() + selector.size();
    const Json& cameras = array_or_empty(doc_, "cameras");
    for (const int node : camera_nodes) {
      const int camera = camera_of(size_t(node));
      if (numeric && camera == index) return node;
      if (!numeric && (named((*nodes_)[size_t(node)], selector, "/nodes/" + std::to_string(node)) ||
                       (size_t(camera) < cameras.size() &&
                        named(cameras[size_t(camera)], selector, "/cameras/" + std::to_string(camera)))))
        return node;
    }
    fail_at("--camera " + selector,
            numeric ? "no node holds camera " + selector : "no camera node or camera is named " + quoted(selector));
  }

  static NodeTransform node_transform(const Json& n, const std::string& where) {
    NodeTransform out;
    if (const Json* m = find(n, "matrix")) {
      const std::string at = where + "/matrix";
      if (!m->is_array() || m->size() != 16) fail_at(at, "expected an array of 16 numbers, " + got(*m));
      glm::dmat4 matrix;
      for (int i = 0; i < 16; ++i) glm::value_ptr(matrix)[i] = number_at((*m)[size_t(i)], child(at, size_t(i)));
      out.matrix = matrix;  // both column-major
    }
    out.translation = dvec3(numbers(n, "translation", 3, glm::dvec4(0), where));
    out.rotation = numbers(n, "rotation", 4, {0, 0, 0, 1}, where);
    out.scale = dvec3(numbers(n, "scale", 3, glm::dvec4(1), where));
    return out;
  }

  static glm::dmat4 trs(const dvec3& translation, const dquat& rotation, const dvec3& scale) {
    return glm::translate(glm::dmat4(1), translation) * glm::mat4_cast(rotation) * glm::scale(glm::dmat4(1), scale);
  }

  // A parent's matrix: its rotation is taken as written (the camera node's own is normalized).
  static glm::dmat4 local_matrix(const NodeTransform& t) {
    return t.matrix ? *t.matrix : trs(t.translation, quat(t.rotation), t.scale);
  }

  // `count` numbers at n[key] (3 or 4), or `fallback` when the key is absent.
  static glm::dvec4 numbers(const Json& n, const char* key, int count, glm::dvec4 fallback, const std::string& where) {
    const Json* v = find(n, key);
    if (!v) return fallback;
    const std::string at = child(where, key);
    if (!v->is_array() || v->size() != size_t(count))
      fail_at(at, "expected an array of " + std::to_string(count) + " numbers, " + got(*v));
    glm::dvec4 out = fallback;
    for (int i = 0; i < count; ++i) out[i] = number_at((*v)[size_t(i)], child(at, size_t(i)));
    return out;
  }

  static dquat quat(const glm::dvec4& xyzw) { return dquat(xyzw.w, xyzw.x, xyzw.y, xyzw.z); }

  glm::dmat4 parent_matrix(int node) const {
    glm::dmat4 m(1);
    std::set<int> seen{node};
    for (int parent = parents_[size_t(node)]; parent >= 0; parent = parents_[size_t(parent)]) {
      const std::string where = "/nodes/" + std::to_string(parent);
      if (!seen.insert(parent).second) fail_at(where, "the node hierarchy has a cycle");
      if (animated(parent))
        fail_at(where, "a parent of the camera node is animated (only the camera node's own animation is read)");
      m = local_matrix(node_transform(at(doc_, "nodes", parent), where)) * m;
    }
    return m;
  }

  // The channel's slot in `out` when it moves this camera (node TRS, or its yfov by pointer).
  static std::optional<Sampler>* slot_of(const Json& channel, const std::string& where, int node,
                                         const std::string& yfov_pointer, Channels& out, int& components) {
    const Json* target = find(channel, "target");
    if (!target || !target->is_object()) return nullptr;
    const std::string target_at = where + "/target";
    const std::string path = optional_string(*target, "path", target_at, "");
    components = path == "rotation" ? 4 : path == "pointer" ? 1 : 3;
    if (optional_index(*target, "node", target_at) == node) {
      return path == "translation" ? &out.translation
             : path == "rotation"  ? &out.rotation
             : path == "scale"     ? &out.scale
                                   : nullptr;
    }
    const Json* extensions = find(*target, "extensions");
    const Json* pointer = extensions ? find(*extensions, "KHR_animation_pointer") : nullptr;
    const std::string pointer_at = target_at + "/extensions/KHR_animation_pointer";
    if (path == "pointer" && pointer && optional_string(*pointer, "pointer", pointer_at, "") == yfov_pointer)
      return &out.yfov;
    return nullptr;
  }

  Channels node_channels(int node, int camera) {
    Channels out;
    const std::string yfov_pointer = "/cameras/" + std::to_string(camera) + "/perspective/yfov";
    const Json& animations = array_or_empty(doc_, "animations");
    for (size_t a = 0; a < animations.size(); ++a) {
      const Json& animation = animations[a];
      const std::string animation_at = "/animations/" + std::to_string(a);
      const Json& channels = array_or_empty(animation, "channels");
      bool used = false;
      for (size_t c = 0; c < channels.size(); ++c) {
        const std::string where = animation_at + "/channels/" + std::to_string(c);
        int components = 3;
        std::optional<Sampler>* slot = slot_of(channels[c], where, node, yfov_pointer, out, components);
        if (!slot) continue;
        *slot = sampler(animation, optional_index(channels[c], "sampler", where), components, animation_at);
        used = true;
      }
      if (used) return out;  // the first animation that moves this camera
    }
    return out;
  }

  Sampler sampler(const Json& animation, int index, int components, const std::string& where) {
    const std::string at_s = where + "/samplers/" + std::to_string(index);
    const Json& samplers = array_or_empty(animation, "samplers");
    if (index < 0 || size_t(index) >= samplers.size()) fail_at(at_s, "does not exist");
    const Json& s = samplers[size_t(index)];
    check_object(s, at_s);
    Sampler out;
    out.components = components;
    out.interpolation = optional_string(s, "interpolation", at_s, "LINEAR");
    if (out.interpolation != "LINEAR" && out.interpolation != "STEP" && out.interpolation != "CUBICSPLINE")
      fail_at(at_s + "/interpolation", "unknown interpolation " + quoted(out.interpolation));
    out.input = floats(index_at(at_key(s, "input", at_s), at_s + "/input"), 1);
    out.output = floats(index_at(at_key(s, "output", at_s), at_s + "/output"), components);
    const size_t per_key = size_t(components) * (out.interpolation == "CUBICSPLINE" ? 3 : 1);
    if (out.input.empty() || out.output.size() != out.input.size() * per_key)
      fail_at(at_s, "input and output key counts differ");
    for (size_t k = 1; k < out.input.size(); ++k)
      if (!(out.input[k] > out.input[k - 1])) fail_at(at_s + "/input", "key times must be strictly increasing");
    return out;
  }

  const std::vector<uint8_t>& buffer(int index, const std::string& where) {
    auto it = buffers_.find(index);
    if (it != buffers_.end()) return it->second;
    auto bytes = buffer_bytes(file_, index);
    if (!bytes) fail_at(bytes.error().where, bytes.error().what);
    // Each buffer is read once; together they stay within the limit one file has.
    if (bytes->size() > kMaxGltfFileBytes - std::min(kMaxGltfFileBytes, buffer_bytes_read_))
      fail_at(where, "the buffers read exceed " + std::to_string(kMaxGltfFileBytes) + " bytes");
    buffer_bytes_read_ += bytes->size();
    return buffers_[index] = std::move(*bytes);
  }

  // The accessor's float data, every count, offset and stride checked against its bufferView and
  // buffer in uint64 arithmetic that cannot wrap (all are below 2^53) before anything is copied.
  std::vector<float> floats(int index, int components) {
    const std::string where = "/accessors/" + std::to_string(index);
    const Json& a = at(doc_, "accessors", index);
    static const std::map<std::string, int> kTypes{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
    const auto type = kTypes.find(optional_string(a, "type", where, ""));
    if (type == kTypes.end() || type->second != components)
      fail_at(where + "/type", "expected " + std::to_string(components) + " components");
    if (optional_count(a, "componentType", where, 0) != 5126)
      fail_at(where + "/componentType", "only float (5126) animation data is read");
    if (find(a, "sparse")) fail_at(where + "/sparse", "sparse accessors are not read");
    const int view_index = index_at(at_key(a, "bufferView", where), where + "/bufferView");
    const std::string view_at = "/bufferViews/" + std::to_string(view_index);
    const Json& view = at(doc_, "bufferViews", view_index);
    const std::uint64_t count = count_at(at_key(a, "count", where), where + "/count", kMaxGltfCount);
    const std::uint64_t element = std::uint64_t(components) * 4;
    const std::uint64_t stride = optional_count(view, "byteStride", view_at, element);
    const std::uint64_t view_offset = optional_count(view, "byteOffset", view_at, 0);
    const std::uint64_t view_length =
        count_at(at_key(view, "byteLength", view_at), view_at + "/byteLength", kMaxGltfCount);
    const std::uint64_t offset = optional_count(a, "byteOffset", where, 0);
    const std::vector<uint8_t>& bytes = buffer(index_at(at_key(view, "buffer", view_at), view_at + "/buffer"), view_at);
    if (count == 0) fail_at(where + "/count", "must be at least 1");
    if (stride < element)
      fail_at(view_at + "/byteStride", "is smaller than one element (" + std::to_string(element) + " bytes)");
    if (view_offset > bytes.size() || view_length > bytes.size() - view_offset)
      fail_at(view_at, "runs past the end of its buffer (" + std::to_string(bytes.size()) + " bytes)");
    // The last element ends at offset + (count - 1) * stride + element <= view_length, checked by division.
    if (offset > view_length || element > view_length - offset || count - 1 > (view_length - offset - element) / stride)
      fail_at(where, "its data runs past its bufferView or buffer");
    const std::uint64_t begin = view_offset + offset;
    std::vector<float> out(size_t(count) * size_t(components));
    for (size_t k = 0; k < count; ++k)
      std::memcpy(out.data() + k * size_t(components), bytes.data() + begin + k * stride, size_t(element));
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

  static CameraKey key_at(float t, const NodeTransform& rest, const glm::dmat4& parent, const Channels& ch,
                          double yfov) {
    dvec3 translation = rest.translation, scale = rest.scale;
    glm::dvec4 rotation = rest.rotation;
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
    const glm::dmat4 local = rest.matrix && !ch.translation && !ch.rotation
                                 ? *rest.matrix
                                 : trs(translation, glm::normalize(quat(rotation)), scale);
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
  const Json* nodes_ = nullptr;
  std::vector<int> parents_;
  std::set<std::uint64_t> animated_;
  std::map<int, std::vector<uint8_t>> buffers_;
  std::size_t buffer_bytes_read_ = 0;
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
