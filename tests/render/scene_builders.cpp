#include "scene_builders.h"

#include "image/png_io.h"
#include "render/render_target.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cstdio>
#include <cstdlib>
#include <utility>

namespace flythrough::test {

namespace {

void finish(Primitive& p) {
  p.bounds = {};
  for (const glm::vec3& v : p.positions) p.bounds.add(v);
}

}  // namespace

Primitive make_quad(glm::vec2 half) {
  Primitive p;
  p.name = "quad";
  p.positions = {{-half.x, half.y, 0}, {half.x, half.y, 0}, {half.x, -half.y, 0}, {-half.x, -half.y, 0}};
  p.normals.assign(4, {0, 0, 1});
  p.texcoords0 = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  p.indices = {0, 2, 1, 0, 3, 2};  // top-left, bottom-right, top-right: counter-clockwise from +Z
  finish(p);
  return p;
}

Primitive make_cube(float half) {
  Primitive p;
  p.name = "cube";
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int axis = 0; axis < 3; ++axis) {
    for (float sign : {1.0f, -1.0f}) {
      const glm::vec3 n = axes[axis] * sign;
      const glm::vec3 u = axes[(axis + 1) % 3] * sign;  // u x v = n for both signs
      const glm::vec3 v = axes[(axis + 2) % 3];
      const auto base = static_cast<std::uint32_t>(p.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        p.positions.push_back(half * (n + c[0] * u + c[1] * v));
        p.normals.push_back(n);
        p.texcoords0.push_back({0.5f + 0.5f * c[0], 0.5f - 0.5f * c[1]});
      }
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) p.indices.push_back(base + i);
    }
  }
  finish(p);
  return p;
}

Material emissive_material(glm::vec3 emissive) {
  Material m;
  m.name = "emissive";
  m.base_color_factor = {0, 0, 0, 1};
  m.metallic_factor = 0.0f;
  m.emissive_factor = emissive;
  return m;
}

Material matte_material(glm::vec3 base_color, float roughness) {
  Material m;
  m.name = "matte";
  m.base_color_factor = glm::vec4(base_color, 1.0f);
  m.metallic_factor = 0.0f;
  m.roughness_factor = roughness;
  return m;
}

int add_material(Scene& scene, const Material& material) {
  scene.materials.push_back(material);
  return static_cast<int>(scene.materials.size()) - 1;
}

int add_primitive(Scene& scene, Primitive primitive, int material) {
  primitive.material = material;
  scene.primitives.push_back(std::move(primitive));
  return static_cast<int>(scene.primitives.size()) - 1;
}

void add_draw(Scene& scene, int primitive, const glm::mat4& world) {
  DrawInstance d;
  d.primitive = primitive;
  d.world = world;
  d.flips_winding = glm::determinant(glm::mat3(world)) < 0.0f;
  scene.draws.push_back(d);
  const Aabb& b = scene.primitives[primitive].bounds;
  for (int c = 0; c < 8; ++c) {
    const glm::vec3 corner((c & 1) ? b.max.x : b.min.x, (c & 2) ? b.max.y : b.min.y, (c & 4) ? b.max.z : b.min.z);
    scene.bounds.add(glm::vec3(world * glm::vec4(corner, 1.0f)));
  }
}

int add_texture(Scene& scene, int width, int height, std::vector<std::uint8_t> rgba8, const Sampler& sampler) {
  SceneImage image;
  image.name = "test image";
  image.width = width;
  image.height = height;
  image.rgba8 = std::move(rgba8);
  scene.images.push_back(std::move(image));
  Texture t;
  t.image = static_cast<int>(scene.images.size()) - 1;
  t.sampler = sampler;
  scene.textures.push_back(t);
  return static_cast<int>(scene.textures.size()) - 1;
}

void maybe_save(const Frame& frame, const std::string& name) {
  const char* dir = std::getenv("FLYTHROUGH_TEST_IMAGE_DIR");
  if (dir == nullptr || *dir == '\0' || name.empty() || frame.rgba.empty()) return;
  Image image{frame.width, frame.height, 4, frame.rgba};
  const std::string path = std::string(dir) + "/" + name + ".png";
  const Status status = write_png(path, image);
  if (!status) std::fprintf(stderr, "%s\n", status.error().message().c_str());
}

Frame render_scene(GlContext& context, const Scene& scene, const RendererOptions& options, const ViewCamera& camera,
                   int width, int height, int samples, const std::string& name) {
  Frame frame;
  frame.width = width;
  frame.height = height;
  auto renderer = SceneRenderer::create(context, scene, options);
  if (!renderer) {
    frame.error = "create: " + renderer.error().message();
    return frame;
  }
  RenderTargetDesc desc;
  desc.width = width;
  desc.height = height;
  desc.samples = samples;
  auto target = RenderTarget::create(context, desc);
  if (!target) {
    frame.error = "target: " + target.error().message();
    return frame;
  }
  if (Status drawn = renderer->draw(*target, camera); !drawn) {
    frame.error = "draw: " + drawn.error().message();
    return frame;
  }
  frame.stats = renderer->last_stats();
  auto pixels = target->read_rgba8();
  if (!pixels) {
    frame.error = "readback: " + pixels.error().message();
    return frame;
  }
  frame.rgba = std::move(*pixels);
  maybe_save(frame, name);
  return frame;
}

}  // namespace flythrough::test
