// Skins, morph targets and EXT_mesh_gpu_instancing drawn by the renderer (OSMesa, llvmpipe),
// checked against an independent reference written here: the glTF's own JSON and buffers read with
// nlohmann-json (not our loader), the node hierarchy, CPU skinning (sum of w * world(joint) *
// inverseBind) or morphing (base + sum of w * delta), projection with glm::lookAt/perspective and
// a coverage mask rasterized at pixel centers. Our render's coverage is its alpha with a
// transparent background. Tolerance: coverage IoU >= 0.97 (the bar); rasterization rules
// differ only on pixels whose center lies on an edge, about 1% of a 240x240 silhouette's pixels at
// most. Each case also checks that the reference of a *different* pose is below the bar, so the
// comparison can fail. Needs ../shared/gltf-samples (skips without).
#include "render/camera_view.h"
#include "render/gl_context.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "scene/load_scene.h"
#include "scene/pose.h"
#include "scene/scene.h"

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace flythrough::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr int kSize = 240;
constexpr double kMinIou = 0.97;

fs::path sample(const std::string& model) {
  return fs::path(FLYTHROUGH_GLTF_SAMPLES_DIR) / model / "glTF" / (model + ".gltf");
}

// ------------------------------------------------------------------------------------------------
// The reference: a minimal glTF reader (float / unsigned byte / unsigned short accessors).

struct Gltf {
  json doc;
  std::vector<std::vector<unsigned char>> buffers;

  explicit Gltf(const fs::path& file) {
    std::ifstream in(file);
    doc = json::parse(in);
    for (const json& b : doc["buffers"]) {
      std::ifstream bin(file.parent_path() / b["uri"].get<std::string>(), std::ios::binary);
      buffers.emplace_back(std::istreambuf_iterator<char>(bin), std::istreambuf_iterator<char>());
    }
  }

  // Accessor `index` as floats, `comps` per element (normalized integers divided by their maximum).
  std::vector<float> read(int index, int comps) const {
    const json& a = doc["accessors"][index];
    const json& v = doc["bufferViews"][a["bufferView"].get<int>()];
    const int type = a["componentType"];
    const std::size_t size = type == 5126 ? 4 : type == 5123 ? 2 : 1;
    const std::size_t stride = v.value("byteStride", 0) ? v["byteStride"].get<std::size_t>() : size * comps;
    const unsigned char* base =
        buffers[v["buffer"].get<int>()].data() + v.value("byteOffset", 0) + a.value("byteOffset", 0);
    const bool normalized = a.value("normalized", false);
    std::vector<float> out;
    for (std::size_t e = 0; e < a["count"].get<std::size_t>(); ++e) {
      for (int c = 0; c < comps; ++c) {
        const unsigned char* p = base + e * stride + c * size;
        float f = 0;
        if (type == 5126) std::memcpy(&f, p, 4);
        else if (type == 5123) {
          std::uint16_t u;
          std::memcpy(&u, p, 2);
          f = normalized ? u / 65535.0f : u;
        } else f = normalized ? *p / 255.0f : *p;
        out.push_back(f);
      }
    }
    return out;
  }

  glm::mat4 local(int node) const {
    const json& n = doc["nodes"][node];
    if (n.contains("matrix")) return glm::make_mat4(n["matrix"].get<std::vector<float>>().data());
    glm::mat4 m(1.0f);
    if (n.contains("translation"))
      m = glm::translate(m, glm::make_vec3(n["translation"].get<std::vector<float>>().data()));
    if (n.contains("rotation")) {
      const auto r = n["rotation"].get<std::vector<float>>();
      m = m * glm::mat4_cast(glm::quat(r[3], r[0], r[1], r[2]));
    }
    if (n.contains("scale")) m = glm::scale(m, glm::make_vec3(n["scale"].get<std::vector<float>>().data()));
    return m;
  }

  // World matrices with `extra[i]` applied after node i's local transform.
  std::vector<glm::mat4> worlds(const std::vector<glm::mat4>& extra) const {
    const std::size_t n = doc["nodes"].size();
    std::vector<glm::mat4> world(n, glm::mat4(1.0f));
    std::vector<int> stack;
    for (int r : doc["scenes"][doc.value("scene", 0)]["nodes"]) {
      world[r] = local(r) * extra[r];
      stack.push_back(r);
    }
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      for (int c : doc["nodes"][i].value("children", std::vector<int>{})) {
        world[c] = world[i] * local(c) * extra[c];
        stack.push_back(c);
      }
    }
    return world;
  }
};

struct Triangles {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
};

// Mesh 0 primitive `p` of the first mesh node, skinned in `world` or morphed by `weights`.
Triangles reference_mesh(const Gltf& g, const std::vector<glm::mat4>& world, const std::vector<float>& weights, int p) {
  int node = 0;
  while (!g.doc["nodes"][node].contains("mesh")) ++node;
  const json& prim = g.doc["meshes"][g.doc["nodes"][node]["mesh"].get<int>()]["primitives"][p];
  Triangles t;
  const std::vector<float> pos =
      prim["attributes"].contains("POSITION") ? g.read(prim["attributes"]["POSITION"], 3) : std::vector<float>{};
  std::vector<glm::vec3> base(pos.size() / 3);
  for (std::size_t v = 0; v < base.size(); ++v) base[v] = glm::make_vec3(&pos[3 * v]);
  for (std::size_t k = 0; k < weights.size() && prim.contains("targets"); ++k) {
    const std::vector<float> d = g.read(prim["targets"][k]["POSITION"], 3);
    for (std::size_t v = 0; v < base.size(); ++v) base[v] += weights[k] * glm::make_vec3(&d[3 * v]);
  }
  const json& node_json = g.doc["nodes"][node];
  if (node_json.contains("skin")) {
    const json& skin = g.doc["skins"][node_json["skin"].get<int>()];
    const std::vector<float> ibm = g.read(skin["inverseBindMatrices"], 16);
    const std::vector<float> j = g.read(prim["attributes"]["JOINTS_0"], 4);
    const std::vector<float> w = g.read(prim["attributes"]["WEIGHTS_0"], 4);
    for (std::size_t v = 0; v < base.size(); ++v) {
      glm::mat4 m(0.0f);
      for (int c = 0; c < 4; ++c) {
        const int joint = static_cast<int>(j[4 * v + c]);
        m += w[4 * v + c] * world[skin["joints"][joint].get<int>()] * glm::make_mat4(&ibm[16 * joint]);
      }
      t.positions.push_back(glm::vec3(m * glm::vec4(base[v], 1.0f)));
    }
  } else {
    for (const glm::vec3& b : base) t.positions.push_back(glm::vec3(world[node] * glm::vec4(b, 1.0f)));
  }
  if (prim.contains("indices")) {
    for (float i : g.read(prim["indices"], 1)) t.indices.push_back(static_cast<std::uint32_t>(i));
  } else {
    for (std::uint32_t i = 0; i < t.positions.size(); ++i) t.indices.push_back(i);
  }
  return t;
}

struct View {
  glm::dvec3 eye, target;
  double fov_deg = 40;
};

// Coverage at pixel centers, rows top to bottom like read_rgba8.
std::vector<std::uint8_t> rasterize(const Triangles& t, const View& view) {
  const glm::mat4 clip = glm::perspective(glm::radians(float(view.fov_deg)), 1.0f, 0.01f, 1000.0f) *
                         glm::lookAt(glm::vec3(view.eye), glm::vec3(view.target), glm::vec3(0, 1, 0));
  std::vector<glm::vec2> s(t.positions.size());
  for (std::size_t v = 0; v < s.size(); ++v) {
    const glm::vec4 c = clip * glm::vec4(t.positions[v], 1.0f);
    s[v] = (glm::vec2(c) / c.w * 0.5f + 0.5f) * float(kSize);
  }
  std::vector<std::uint8_t> mask(kSize * kSize, 0);
  for (std::size_t k = 0; k + 2 < t.indices.size(); k += 3) {
    const glm::vec2 a = s[t.indices[k]], b = s[t.indices[k + 1]], c = s[t.indices[k + 2]];
    const auto edge = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
      return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const float area = edge(a, b, c);
    if (area == 0) continue;
    const int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x})))),
              x1 = std::min(kSize - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
    const int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y})))),
              y1 = std::min(kSize - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(x + 0.5f, y + 0.5f);
        const float e0 = edge(b, c, p) / area, e1 = edge(c, a, p) / area, e2 = edge(a, b, p) / area;
        if (e0 >= 0 && e1 >= 0 && e2 >= 0) mask[(kSize - 1 - y) * kSize + x] = 1;
      }
    }
  }
  return mask;
}

double iou(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  std::size_t both = 0, any = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a[i] && b[i];
    any += a[i] || b[i];
  }
  return any == 0 ? 0.0 : double(both) / double(any);
}

// ------------------------------------------------------------------------------------------------
// Our renderer.

class DeformTest : public ::testing::Test {
 public:
  void SetUp() override {
    auto r = create_offscreen_context({});
    ASSERT_TRUE(r) << r.error().message();
    context_ = std::move(*r);
  }

  std::vector<std::uint8_t> render(const Scene& scene, const View& view, const ScenePose* pose) {
    RendererOptions options;
    options.transparent = true;
    auto renderer = SceneRenderer::create(*context_, scene, options);
    EXPECT_TRUE(renderer) << renderer.error().message();
    if (!renderer) return {};
    if (pose) renderer->set_pose(*pose);
    auto target = RenderTarget::create(*context_, {.width = kSize, .height = kSize});
    EXPECT_TRUE(target);
    const glm::dvec3 forward = glm::normalize(view.target - view.eye);
    EXPECT_TRUE(renderer->draw(*target, ViewCamera{view.eye, forward, {0, 1, 0}, view.fov_deg}));
    auto rgba = target->read_rgba8();
    EXPECT_TRUE(rgba);
    std::vector<std::uint8_t> mask(kSize * kSize, 0);
    for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (*rgba)[4 * i + 3] > 127;
    return mask;
  }

  std::unique_ptr<GlContext> context_;
};

View framing(const Scene& scene, glm::dvec3 direction) {
  const glm::dvec3 c(scene.bounds.center());
  const double r = glm::length(glm::dvec3(scene.bounds.size())) * 0.5;
  return {c + glm::normalize(direction) * (r / std::sin(glm::radians(20.0)) * 1.1), c, 40};
}

// A sample read twice: by our loader (for the renderer) and by the reference reader, with the
// reference's rest-pose world matrices.
struct SampleCase {
  explicit SampleCase(const fs::path& file)
      : loaded(load_scene(file.string(), {})),
        gltf(file),
        nodes(gltf.doc["nodes"].size()),
        rest(gltf.worlds(std::vector<glm::mat4>(nodes, glm::mat4(1.0f)))) {}
  Result<Scene> loaded;
  Gltf gltf;
  std::size_t nodes;
  std::vector<glm::mat4> rest;
};

// Rest pose and two bent poses (a joint turned about an axis), ours vs the reference.
void check_skin(DeformTest& test, const std::string& model, const std::vector<std::pair<int, glm::vec3>>& bends,
                glm::dvec3 direction) {
  const fs::path file = sample(model);
  if (!fs::exists(file)) GTEST_SKIP() << file << " not found";
  const SampleCase c(file);
  ASSERT_TRUE(c.loaded) << c.loaded.error().message();
  const Scene& scene = *c.loaded;
  const Gltf& g = c.gltf;
  const std::size_t n = c.nodes;
  const std::vector<glm::mat4>& rest = c.rest;
  const View view = framing(scene, direction);
  const std::vector<std::uint8_t> rest_ref = rasterize(reference_mesh(g, rest, {}, 0), view);
  const double at_rest = iou(test.render(scene, view, nullptr), rest_ref);
  std::cout << model << " rest pose: IoU " << at_rest << "\n";
  EXPECT_GE(at_rest, kMinIou) << model << " rest pose";
  for (const auto& [joint, axis_angle] : bends) {
    std::vector<glm::mat4> extra(n, glm::mat4(1.0f));
    const int node = g.doc["skins"][0]["joints"][joint];
    extra[node] = glm::rotate(glm::mat4(1.0f), glm::length(axis_angle), glm::normalize(axis_angle));
    ScenePose pose;
    pose.node_world = g.worlds(extra);
    const std::vector<std::uint8_t> ref = rasterize(reference_mesh(g, pose.node_world, {}, 0), view);
    const double ours = iou(test.render(scene, view, &pose), ref);
    std::cout << model << " joint " << joint << " bent: IoU " << ours
              << " (the rest pose's against it: " << iou(rest_ref, ref) << ")\n";
    EXPECT_GE(ours, kMinIou) << model << " joint " << joint << " bent";
    EXPECT_LT(iou(rest_ref, ref), kMinIou)
        << model << ": the bend must change the silhouette for the test to mean anything";
  }
}

TEST_F(DeformTest, RiggedSimpleMatchesCpuSkinning) {
  check_skin(*this, "RiggedSimple", {{1, {1.0f, 0.0f, 0.0f}}, {1, {0.0f, 1.0f, 0.0f}}}, {1, 0.2, 0.3});
}

TEST_F(DeformTest, CesiumManMatchesCpuSkinning) {
  // Joints 3 and 12 of CesiumMan's skin are an upper arm and a thigh.
  check_skin(*this, "CesiumMan", {{3, {0.0f, 0.0f, 1.2f}}, {12, {1.0f, 0.0f, 0.0f}}}, {0.2, 0.3, 1});
}

// Default mesh weights against base + sum w * delta, and the unmorphed shape differing from it.
void check_morph(DeformTest& test, const std::string& model, glm::dvec3 direction) {
  const fs::path file = sample(model);
  if (!fs::exists(file)) GTEST_SKIP() << file << " not found";
  const SampleCase c(file);
  ASSERT_TRUE(c.loaded) << c.loaded.error().message();
  const Scene& scene = *c.loaded;
  const View view = framing(scene, direction);
  const Gltf& g = c.gltf;
  const std::vector<glm::mat4>& world = c.rest;
  const json& mesh = g.doc["meshes"][0];
  const std::vector<float> weights = mesh["weights"].get<std::vector<float>>();
  std::vector<std::uint8_t> ref(kSize * kSize, 0), flat(kSize * kSize, 0);
  for (std::size_t p = 0; p < mesh["primitives"].size(); ++p) {
    const auto a = rasterize(reference_mesh(g, world, weights, static_cast<int>(p)), view);
    const auto b = rasterize(reference_mesh(g, world, {}, static_cast<int>(p)), view);
    for (std::size_t i = 0; i < a.size(); ++i) ref[i] |= a[i], flat[i] |= b[i];
  }
  const double ours = iou(test.render(scene, view, nullptr), ref);
  std::cout << model << " default weights: IoU " << ours << " (unmorphed against it: " << iou(flat, ref) << ")\n";
  EXPECT_GE(ours, kMinIou) << model;
  EXPECT_LT(iou(flat, ref), kMinIou) << model << ": the weights must change the silhouette";
  // A pose's weights replace the defaults: all zero gives the unmorphed shape.
  ScenePose pose;
  pose.node_world = scene.node_world;
  pose.node_weights.assign(c.nodes, std::vector<float>(weights.size(), 0.0f));
  EXPECT_GE(iou(test.render(scene, view, &pose), flat), kMinIou) << model << " with weights 0";
}

TEST_F(DeformTest, SimpleMorphDefaultWeights) { check_morph(*this, "SimpleMorph", {0, 0, 1}); }
TEST_F(DeformTest, MorphPrimitivesTestDefaultWeights) { check_morph(*this, "MorphPrimitivesTest", {1, 0.05, 0}); }

// JOINTS_1 / WEIGHTS_1: the deform scene's bar with set 1 a copy of set 0 (so every weight halves
// after renormalization and the shape stays) draws the same coverage as with set 0 alone; the
// bent upper joint makes a wrong set-1 joint or weight move pixels (and set 1 ignored would halve
// every skin matrix, shrinking the bar towards the origin).
TEST_F(DeformTest, EightInfluencesDrawLikeFour) {
  std::ifstream in(std::string(FLYTHROUGH_SOURCE_DIR) + "/scenes/test/deform/deform.gltf");
  json doc = json::parse(in);
  const auto scene_of = [](const json& d) {
    const std::string text = d.dump();
    return load_scene_from_memory({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, "", "deform.gltf");
  };
  const Result<Scene> four = scene_of(doc);
  ASSERT_TRUE(four) << four.error().message();
  json& attributes = doc["meshes"][0]["primitives"][0]["attributes"];
  attributes["JOINTS_1"] = attributes["JOINTS_0"];
  attributes["WEIGHTS_1"] = attributes["WEIGHTS_0"];
  const Result<Scene> eight = scene_of(doc);
  ASSERT_TRUE(eight) << eight.error().message();
  ASSERT_FALSE(eight->primitives[0].joints1.empty());
  const View view{{0, 1, 6}, {0, 1, 0}, 40};
  const std::vector<std::uint8_t> a = render(*four, view, nullptr), b = render(*eight, view, nullptr);
  std::size_t covered = 0;
  for (std::uint8_t m : a) covered += m;
  EXPECT_GT(covered, 1000u);
  EXPECT_GE(iou(a, b), kMinIou);
}

}  // namespace
}  // namespace flythrough::test
