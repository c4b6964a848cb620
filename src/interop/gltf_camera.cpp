#include "interop/gltf_camera.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

namespace flythrough {

using Json = GltfJson;

namespace {

constexpr int kFloat = 5126;  // glTF componentType FLOAT

// Appends floats to bin (4-byte aligned), a bufferView and an accessor for them; returns the accessor.
int add_accessor(Json& doc, std::vector<uint8_t>& bin, int buffer, const std::vector<float>& values, int components,
                 const char* type, bool min_max) {
  while (bin.size() % 4) bin.push_back(0);
  const size_t offset = bin.size();
  bin.resize(offset + values.size() * sizeof(float));
  std::memcpy(bin.data() + offset, values.data(), values.size() * sizeof(float));
  Json& views = doc["bufferViews"];
  if (!views.is_array()) views = Json::array();
  views.push_back({{"buffer", buffer}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(float)}});
  Json accessor = {{"bufferView", views.size() - 1},
                   {"componentType", kFloat},
                   {"count", values.size() / size_t(components)},
                   {"type", type}};
  if (min_max) {
    // Scalars only here (the time input, which glTF requires bounds for).
    accessor["min"] = {*std::min_element(values.begin(), values.end())};
    accessor["max"] = {*std::max_element(values.begin(), values.end())};
  }
  Json& accessors = doc["accessors"];
  if (!accessors.is_array()) accessors = Json::array();
  accessors.push_back(std::move(accessor));
  return int(accessors.size() - 1);
}

Json& array_at(Json& doc, const char* key) {
  Json& value = doc[key];
  if (!value.is_array()) value = Json::array();
  return value;
}

// References into an ordered_json object die when a key is added (it is a vector): keys first.
void add_to_scene(Json& doc, int node) {
  if (!doc.contains("scenes") || !doc["scenes"].is_array() || doc["scenes"].empty()) {
    doc["scene"] = 0;
    doc["scenes"] = Json::array({Json::object({{"nodes", Json::array()}})});
  }
  Json& scenes = doc["scenes"];
  const size_t scene = doc.contains("scene") && doc["scene"].is_number_unsigned() ? doc["scene"].get<size_t>() : 0;
  Json& nodes = scenes[std::min(scene, scenes.size() - 1)]["nodes"];
  if (!nodes.is_array()) nodes = Json::array();
  nodes.push_back(node);
}

Json channel(int sampler, int node, const char* path) {
  return {{"sampler", sampler}, {"target", {{"node", node}, {"path", path}}}};
}

}  // namespace

Json new_gltf_document() {
  Json doc = Json::object();
  doc["asset"] = Json::object();
  doc["asset"]["version"] = "2.0";
  doc["asset"]["generator"] = "flythrough export";
  return doc;
}

int append_camera_animation(Json& doc, std::vector<uint8_t>& bin, int buffer, const CameraTrack& track,
                            const GltfCameraOptions& options) {
  std::vector<float> times, translations, rotations, yfovs;
  bool animated_fov = false;
  for (const CameraKey& key : track.keys) {
    times.push_back(float(key.t - track.keys.front().t));
    for (int c = 0; c < 3; ++c) translations.push_back(float(key.position[c]));
    const dquat q = glm::normalize(key.rotation);
    for (const double v : {q.x, q.y, q.z, q.w}) rotations.push_back(float(v));
    yfovs.push_back(float(key.fov_deg * std::numbers::pi / 180));
    animated_fov = animated_fov || key.fov_deg != track.keys.front().fov_deg;
  }
  Json& cameras = array_at(doc, "cameras");
  const int camera = int(cameras.size());
  cameras.push_back(
      {{"name", options.name},
       {"type", "perspective"},
       {"perspective", {{"aspectRatio", options.aspect}, {"yfov", yfovs.front()}, {"znear", options.znear}}}});
  Json& nodes = array_at(doc, "nodes");
  const int node = int(nodes.size());
  nodes.push_back({{"name", options.name},
                   {"camera", camera},
                   {"translation", {translations[0], translations[1], translations[2]}},
                   {"rotation", {rotations[0], rotations[1], rotations[2], rotations[3]}}});
  add_to_scene(doc, node);

  const int input = add_accessor(doc, bin, buffer, times, 1, "SCALAR", true);
  Json samplers = Json::array(), channels = Json::array();
  samplers.push_back({{"input", input},
                      {"interpolation", "LINEAR"},
                      {"output", add_accessor(doc, bin, buffer, translations, 3, "VEC3", false)}});
  channels.push_back(channel(0, node, "translation"));
  samplers.push_back({{"input", input},
                      {"interpolation", "LINEAR"},
                      {"output", add_accessor(doc, bin, buffer, rotations, 4, "VEC4", false)}});
  channels.push_back(channel(1, node, "rotation"));
  if (animated_fov) {
    samplers.push_back({{"input", input},
                        {"interpolation", "LINEAR"},
                        {"output", add_accessor(doc, bin, buffer, yfovs, 1, "SCALAR", false)}});
    const std::string pointer = "/cameras/" + std::to_string(camera) + "/perspective/yfov";
    channels.push_back(
        {{"sampler", 2},
         {"target", {{"path", "pointer"}, {"extensions", {{"KHR_animation_pointer", {{"pointer", pointer}}}}}}}});
    Json& used = array_at(doc, "extensionsUsed");
    if (std::find(used.begin(), used.end(), "KHR_animation_pointer") == used.end())
      used.push_back("KHR_animation_pointer");
  }
  array_at(doc, "animations").push_back({{"name", "flythrough"}, {"samplers", samplers}, {"channels", channels}});
  return node;
}

void finish_buffer(Json& doc, int buffer, const std::vector<uint8_t>& bin, bool data_uri) {
  Json& buffers = array_at(doc, "buffers");
  if (size_t(buffer) == buffers.size()) buffers.push_back(Json::object());
  Json& entry = buffers[size_t(buffer)];
  entry["byteLength"] = bin.size();
  if (data_uri) entry["uri"] = "data:application/octet-stream;base64," + base64_encode(bin);
}

std::string base64_encode(const std::vector<uint8_t>& bytes) {
  static constexpr char kDigits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 | (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += kDigits[n >> 18 & 63];
    out += kDigits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? kDigits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? kDigits[n & 63] : '=';
  }
  return out;
}

}  // namespace flythrough
