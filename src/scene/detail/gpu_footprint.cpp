#include "scene/detail/gpu_footprint.h"

#include "scene/deform.h"

#include <glm/vec4.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace flythrough::detail {
namespace {

template <typename T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

// A float RGBA texel of the renderer's deform textures (render/deform.cpp).
constexpr std::size_t kTexel = sizeof(glm::vec4);
// The texture and the host vector it is uploaded from are alive together.
constexpr std::size_t kWithStaging = 2;

// a * b * c, saturated: the budget refuses a saturated count (it exceeds any max_bytes).
std::size_t product(std::size_t a, std::size_t b, std::size_t c = 1) {
  std::size_t ab = 0, abc = 0;
  if (__builtin_mul_overflow(a, b, &ab) || __builtin_mul_overflow(ab, c, &abc)) return SIZE_MAX;
  return abc;
}

Status charge_skins(LoadContext& ctx, const Scene& scene) {
  std::vector<bool> used(scene.skins.size(), false);
  for (const DrawInstance& d : scene.draws) {
    if (d.skin >= 0 && static_cast<std::size_t>(d.skin) < used.size()) used[static_cast<std::size_t>(d.skin)] = true;
  }
  for (std::size_t s = 0; s < scene.skins.size(); ++s) {
    const Skin& skin = scene.skins[s];
    const std::size_t copy = bytes_of(skin.joints) + bytes_of(skin.inverse_bind);  // GpuDeform::shapes
    const std::size_t texture = used[s] ? product(usable_joints(skin), 4 * kTexel, kWithStaging) : 0;
    const std::size_t total = copy > SIZE_MAX - texture ? SIZE_MAX : copy + texture;
    if (Status c = ctx.charge(total, indexed("skins", s),
                              "the GPU copy of " + std::to_string(usable_joints(skin)) + " joint matrices");
        !c) {
      return c;
    }
  }
  return ctx.charge(bytes_of(scene.node_world), "", "the renderer's copy of the node matrices");
}

Status charge_instances(LoadContext& ctx, const Scene& scene) {
  for (const DrawInstance& d : scene.draws) {
    if (d.instances.empty()) continue;
    // The GPU buffer, and GpuDeform's copy of the draw (its culling bounds read the matrices).
    if (Status c = ctx.charge(product(bytes_of(d.instances), 2), indexed("nodes", static_cast<std::size_t>(d.node)),
                              "the GPU copy of " + std::to_string(d.instances.size()) + " instance matrices");
        !c) {
      return c;
    }
  }
  return {};
}

// The delta texture of `p`'s targets (one slot per attribute any target has) and its skin attributes.
std::size_t deform_attribute_bytes(const Primitive& p) {
  bool has[3] = {false, false, false};
  for (const MorphTarget& t : p.targets) {
    has[0] = has[0] || !t.positions.empty();
    has[1] = has[1] || !t.normals.empty();
    has[2] = has[2] || !t.tangents.empty();
  }
  const std::size_t slots = std::size_t(has[0]) + std::size_t(has[1]) + std::size_t(has[2]);
  const std::size_t morph = product(product(p.targets.size(), slots, p.positions.size()), kTexel, kWithStaging);
  const std::size_t sets = p.joints0.empty() ? 0 : p.joints1.empty() ? 2 : 4;  // JOINTS_n and WEIGHTS_n
  const std::size_t skin = product(p.positions.size(), sets * kTexel, kWithStaging);
  return morph > SIZE_MAX - skin ? SIZE_MAX : morph + skin;
}

}  // namespace

// The renderer copies every vertex array and image to the GPU (with llvmpipe, to more host memory),
// images with a mip chain of 1/3 more: counted now, before anything is uploaded.
Status charge_gpu_upload(LoadContext& ctx, const Scene& scene) {
  // The deformers first, so that the meshes and images stay the last charge of a load.
  for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
    const std::size_t bytes = deform_attribute_bytes(scene.primitives[i]);
    if (bytes == 0) continue;
    if (Status s = ctx.charge(bytes, scene.primitives[i].name, "the GPU copy of the morph targets and skin weights");
        !s) {
      return s;
    }
  }
  if (Status s = charge_skins(ctx, scene); !s) return s;
  if (Status s = charge_instances(ctx, scene); !s) return s;
  std::size_t vertices = 0, images = 0;
  for (const Primitive& p : scene.primitives) {
    vertices += bytes_of(p.positions) + bytes_of(p.normals) + bytes_of(p.tangents) + bytes_of(p.texcoords0) +
                bytes_of(p.texcoords1) + bytes_of(p.colors0) + bytes_of(p.indices);
  }
  for (const SceneImage& image : scene.images) images += bytes_of(image.rgba8) / 3 * 4;
  if (Status s = ctx.charge(vertices, "", "the GPU copy of the meshes"); !s) return s;
  return ctx.charge(images, "", "the GPU copy of the images");
}

}  // namespace flythrough::detail
